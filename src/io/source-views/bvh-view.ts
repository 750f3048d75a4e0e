import {
  add,
  conjugate,
  cross,
  DecorumError,
  dot,
  FEATURE_SIZE,
  fromBasis,
  fromUnitVectors,
  J,
  length,
  multiply,
  normalize,
  type Quat,
  type Recording,
  rotate,
  scale,
  sub,
  type Vec3,
} from '../../core/index.js';
import { quatToEulerZXY, unwrapDegrees } from '../euler.js';
import { lerp, nearestTracked, Pose, readBack, restoreAbsence, spineMidAt } from './common.js';

export interface BvhViewOptions {
  /** 'top' (default): the Head joint's End Site at the top of the head, as mocap rigs have it. 'none': a
   * zero-length End Site (some exporters write one), so the head bone has no length: a failure case. */
  headEnd?: 'top' | 'none';
}

/**
 * Where an optical mocap rig puts its joints, made from our Kinect v2 skeleton (metres; fractions of
 * SpineBase -> SpineShoulder along the trunk curve, Pose.trunk; "forward" = where the body faces).
 */
export const BVH_PLACEMENT = {
  /** Spine: lower lumbar, a quarter up the trunk, 2 cm forward of the straight line (lumbar lordosis). */
  spine: { at: 0.25, forward: 0.02 },
  /** Spine1: thoracolumbar junction, a little over half way, 1 cm behind (where the kyphosis starts). */
  spine1: { at: 0.55, forward: -0.01 },
  /** Spine2: upper thorax, four fifths up, 2.5 cm behind (the thoracic kyphosis' apex). */
  spine2: { at: 0.8, forward: -0.025 },
  /** Head joint at the skull base (atlanto-occipital joint): 35% of the way from Kinect's Neck to its Head
   * (the centre of the skull), about 12 cm above the base of the neck. */
  skullBaseAt: 0.35,
  /** Neck joint half way up the neck, between the base of the neck (SpineShoulder) and the skull base. */
  neckAt: 0.5,
  /** Head End Site: the top of the head, 10 cm above the skull's centre along Neck -> Head. */
  headTop: 0.1,
  /** LeftShoulder / RightShoulder (the clavicle chain's start): beside the top of the sternum, 15% of the
   * way from the base of the neck to the shoulder and 2 cm in front of it. */
  clavicleAt: 0.15,
  clavicleForward: 0.02,
  /** Toe End Site: 5 cm past the ball of the foot (Foot -> ToeBase), along Ankle -> Foot. */
  toeTip: 0.05,
} as const;

/** How a rig joint's world rotation is found each frame. */
enum Frame {
  /** Shortest arc from the parent's frame turning the rest direction onto the bone: twist comes down
   * the chain, as the pose features do it (pose-features.ts). */
  Arc,
  /** A full frame: up the bone (exact), x along a cross line (hips or shoulders) made perpendicular. */
  Cross,
}

interface RigJoint {
  name: string;
  parent: number;
  /** Direction of the bone leaving it (to its first child or End Site) in its own frame at rest. */
  rest: Vec3;
  frame: Frame;
  /** For Frame.Cross: the cross line (left minus right) in a pose. */
  across?: (p: Pose) => Vec3;
  /** Where the joint is in a pose. */
  at: (p: Pose, o: BvhViewOptions) => Vec3;
  /** Leaves: where the End Site is in a pose. */
  end?: (p: Pose, o: BvhViewOptions) => Vec3;
}

const P = BVH_PLACEMENT;
const along = (p: Pose, t: number, fwd: number): Vec3 => add(p.trunk(t, spineMidAt(p)), scale(p.forward(), fwd));
const skullBase = (p: Pose): Vec3 => lerp(p.at(J.Neck), p.at(J.Head), P.skullBaseAt);

/** The rig: Hips root, curved spine, neck half way up, head at the skull base, clavicle chains, no
 * finger joints, UpLeg/Leg/Foot/ToeBase legs. Names are what mocap BVH files (CMU/Mixamo style) use. */
function buildRig(): RigJoint[] {
  const rig: RigJoint[] = [];
  const add1 = (j: RigJoint): number => rig.push(j) - 1;
  const hips = add1({
    name: 'Hips',
    parent: -1,
    rest: [0, 1, 0],
    frame: Frame.Cross,
    across: (p) => sub(p.at(J.HipLeft), p.at(J.HipRight)),
    at: (p) => p.at(J.SpineBase),
  });
  const spine = add1({
    name: 'Spine',
    parent: hips,
    rest: [0, 1, 0],
    frame: Frame.Arc,
    at: (p) => along(p, P.spine.at, P.spine.forward),
  });
  const spine1 = add1({
    name: 'Spine1',
    parent: spine,
    rest: [0, 1, 0],
    frame: Frame.Arc,
    at: (p) => along(p, P.spine1.at, P.spine1.forward),
  });
  const spine2 = add1({
    name: 'Spine2',
    parent: spine1,
    rest: [0, 1, 0],
    frame: Frame.Cross,
    across: (p) => sub(p.at(J.ShoulderLeft), p.at(J.ShoulderRight)),
    at: (p) => along(p, P.spine2.at, P.spine2.forward),
  });
  const neck = add1({
    name: 'Neck',
    parent: spine2,
    rest: [0, 1, 0],
    frame: Frame.Arc,
    at: (p) => lerp(p.at(J.SpineShoulder), skullBase(p), P.neckAt),
  });
  add1({
    name: 'Head',
    parent: neck,
    rest: [0, 1, 0],
    frame: Frame.Arc,
    at: skullBase,
    end: (p) => add(p.at(J.Head), scale(p.headAxes().up, P.headTop)),
  });
  for (const [side, s] of [
    ['Left', 1],
    ['Right', -1],
  ] as const) {
    const clav = add1({
      name: `${side}Shoulder`,
      parent: spine2,
      rest: [s, 0, 0],
      frame: Frame.Arc,
      at: (p) =>
        add(
          lerp(p.at(J.SpineShoulder), p.at(J[`Shoulder${side}`]), P.clavicleAt),
          scale(p.forward(), P.clavicleForward),
        ),
    });
    const arm = add1({
      name: `${side}Arm`,
      parent: clav,
      rest: [s, 0, 0],
      frame: Frame.Arc,
      at: (p) => p.at(J[`Shoulder${side}`]),
    });
    const fore = add1({
      name: `${side}ForeArm`,
      parent: arm,
      rest: [s, 0, 0],
      frame: Frame.Arc,
      at: (p) => p.at(J[`Elbow${side}`]),
    });
    // LeftHand is the wrist in mocap rigs; its End Site stands for the fingers (no finger joints).
    add1({
      name: `${side}Hand`,
      parent: fore,
      rest: [s, 0, 0],
      frame: Frame.Arc,
      at: (p) => p.at(J[`Wrist${side}`]),
      end: (p) => p.at(J[`HandTip${side}`]),
    });
  }
  for (const side of ['Left', 'Right'] as const) {
    const up = add1({
      name: `${side}UpLeg`,
      parent: hips,
      rest: [0, -1, 0],
      frame: Frame.Arc,
      at: (p) => p.at(J[`Hip${side}`]),
    });
    const leg = add1({
      name: `${side}Leg`,
      parent: up,
      rest: [0, -1, 0],
      frame: Frame.Arc,
      at: (p) => p.at(J[`Knee${side}`]),
    });
    const foot = add1({
      name: `${side}Foot`,
      parent: leg,
      rest: normalize([0, -0.3, 1]),
      frame: Frame.Arc,
      at: (p) => p.at(J[`Ankle${side}`]),
    });
    add1({
      name: `${side}ToeBase`,
      parent: foot,
      rest: [0, 0, 1],
      frame: Frame.Arc,
      at: (p) => p.at(J[`Foot${side}`]),
      end: (p) =>
        add(p.at(J[`Foot${side}`]), scale(normalize(sub(p.at(J[`Foot${side}`]), p.at(J[`Ankle${side}`]))), P.toeTip)),
    });
  }
  return rig;
}

export const BVH_RIG: readonly RigJoint[] = buildRig();
const UNIT = 0.01; // centimetres

/**
 * A recording as an optical mocap rig's BVH (BVH_RIG, BVH_PLACEMENT): joint positions from our skeleton,
 * then a rigid skeleton as mocap solvers give (each bone at its median length over the recording, the
 * branches at their median offsets) driven by rotations only (the root also by position), computed per
 * frame from the positions. Text, centimetres, Zrotation Xrotation Yrotation; frames without a body
 * hold the nearest tracked pose (a BVH has no "nobody there").
 */
export function* writeRigBvh(rec: Recording, options: BvhViewOptions = {}): Generator<string> {
  const rig = BVH_RIG;
  const n = rig.length;
  const nearest = nearestTracked(rec);
  if (!rec.frameCount || nearest[0]! < 0)
    throw new DecorumError('nothing to write: no frame has a body', { file: rec.info.source });
  const first = (j: number): number => rig.findIndex((r) => r.parent === j);
  const primary = rig.map((_, j) => first(j));

  // Pass 1: each tracked frame's joint positions, End Sites and world rotations.
  const frames = [...new Set(nearest)];
  const pos = new Map<number, Vec3[]>();
  const ends = new Map<number, (Vec3 | null)[]>();
  const rot = new Map<number, Quat[]>();
  for (const f of frames) {
    const pose = new Pose(rec.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE));
    const p = rig.map((r) => r.at(pose, options));
    const e = rig.map((r) => (r.end ? r.end(pose, options) : null));
    const W: Quat[] = new Array<Quat>(n);
    for (let j = 0; j < n; j++) {
      const r = rig[j]!;
      const target = primary[j]! >= 0 ? p[primary[j]!]! : e[j]!;
      const d = normalize(sub(target, p[j]!));
      const Wp: Quat = r.parent >= 0 ? W[r.parent]! : [0, 0, 0, 1];
      if (r.frame === Frame.Cross) {
        const y = d[0] || d[1] || d[2] ? d : rotate(Wp, [0, 1, 0]);
        const a = r.across!(pose);
        let x = normalize(sub(a, scale(y, dot(a, y))));
        if (!x[0] && !x[1] && !x[2]) x = rotate(Wp, [1, 0, 0]);
        W[j] = fromBasis(x, y, normalize(cross(x, y)));
      } else {
        W[j] = d[0] || d[1] || d[2] ? multiply(Wp, fromUnitVectors(r.rest, normalize(rotate(conjugate(Wp), d)))) : Wp;
      }
    }
    pos.set(f, p);
    ends.set(f, e);
    rot.set(f, W);
  }

  // The rigid skeleton: the primary child along its parent's rest direction at the median length; other
  // children at their median offset in the parent's frame; End Sites like primary children.
  const median = (v: number[]): number => {
    const s = [...v].sort((a, b) => a - b);
    const m = s.length >> 1;
    return s.length % 2 ? s[m]! : 0.5 * (s[m - 1]! + s[m]!);
  };
  const offsets: Vec3[] = rig.map((r, j) => {
    if (r.parent < 0) return [0, 0, 0];
    if (primary[r.parent] === j)
      return scale(
        rig[r.parent]!.rest,
        median(frames.map((f) => length(sub(pos.get(f)![j]!, pos.get(f)![r.parent]!)))),
      );
    const local = frames.map((f) =>
      rotate(conjugate(rot.get(f)![r.parent]!), sub(pos.get(f)![j]!, pos.get(f)![r.parent]!)),
    );
    return [0, 1, 2].map((k) => median(local.map((v) => v[k]!))) as Vec3;
  });
  const endOffsets: (Vec3 | null)[] = rig.map((r, j) => {
    if (!r.end) return null;
    if (r.name === 'Head' && options.headEnd === 'none') return [0, 0, 0];
    return scale(r.rest, median(frames.map((f) => length(sub(ends.get(f)![j]!, pos.get(f)![j]!)))));
  });

  const fmt = (v: number): string => {
    const s = v.toFixed(4);
    return s === '-0.0000' ? '0.0000' : s;
  };
  const vec = (v: Vec3): string => v.map((x) => fmt(x / UNIT)).join(' ');
  const lines = ['HIERARCHY'];
  const write = (j: number, depth: number): void => {
    const pad = '  '.repeat(depth);
    const r = rig[j]!;
    lines.push(`${pad}${r.parent < 0 ? 'ROOT' : 'JOINT'} ${r.name}`, `${pad}{`, `${pad}  OFFSET ${vec(offsets[j]!)}`);
    lines.push(
      `${pad}  CHANNELS ${r.parent < 0 ? '6 Xposition Yposition Zposition' : '3'} Zrotation Xrotation Yrotation`,
    );
    const e = endOffsets[j];
    if (e) lines.push(`${pad}  End Site`, `${pad}  {`, `${pad}    OFFSET ${vec(e)}`, `${pad}  }`);
    rig.forEach((c, k) => {
      if (c.parent === j) write(k, depth + 1);
    });
    lines.push(`${pad}}`);
  };
  write(0, 0);
  lines.push('MOTION', `Frames: ${rec.frameCount}`, `Frame Time: ${(1 / rec.fps).toFixed(7)}`);
  yield lines.join('\n') + '\n';

  // The DFS order of the hierarchy is the channel order.
  const order: number[] = [];
  const visit = (j: number): void => {
    order.push(j);
    rig.forEach((c, k) => {
      if (c.parent === j) visit(k);
    });
  };
  visit(0);
  let prev: number[] | null = null;
  for (let i = 0; i < rec.frameCount; i++) {
    const f = nearest[i]!;
    const W = rot.get(f)!;
    const root = pos.get(f)![0]!;
    const values: number[] = [root[0] / UNIT, root[1] / UNIT, root[2] / UNIT];
    for (const j of order) {
      const p = rig[j]!.parent;
      values.push(...quatToEulerZXY(p < 0 ? W[j]! : multiply(conjugate(W[p]!), W[j]!)));
    }
    if (prev) for (let c = 3; c < values.length; c++) values[c] = unwrapDegrees(values[c]!, prev[c]!);
    prev = values;
    yield values.map(fmt).join(' ') + '\n';
  }
}

/**
 * The recording as an optical mocap system's BVH would give it (writeRigBvh), read back through
 * readRecording: the BVH reader maps the rig's names (bvh-names.ts) and places the joints the rig has not
 * (Hand, HandTip, Thumb) from their neighbours at confidence 0.5. Frames without a body in the input
 * are "no body" again.
 */
export async function asBvh(rec: Recording, options: BvhViewOptions = {}): Promise<Recording> {
  const out = await readBack(rec, options.headEnd === 'none' ? 'bvh, no head end' : 'bvh', writeRigBvh(rec, options));
  restoreAbsence(rec, out);
  return out;
}
