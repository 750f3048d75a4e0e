import {
  type BoneFrames,
  boneLengthsOf,
  CHILDREN,
  conjugate,
  DecorumError,
  encodePose,
  FEATURE_SIZE,
  J,
  JOINT_COUNT,
  JOINT_NAMES,
  medianBoneLengths,
  multiply,
  PARENT,
  type Quat,
  type Recording,
  REST_DIRECTION,
  rotate,
} from '../core/index.js';
import { quatToEulerZXY, unwrapDegrees } from './euler.js';
import { PRIMARY_CHILD } from './skeleton-chains.js';

export interface BvhWriteOptions {
  /** Metres per BVH unit; default 0.01 (centimetres, what Maya and most tools expect). */
  unitScale?: number;
}

/** A bone counts as rigid when its length varies less than this over the recording. */
const RIGID_TOLERANCE_M = 1e-4;
const END_SITE_M = 0.05;

/**
 * A Recording as BVH for Blender, Maya or MotionBuilder: our 25-joint skeleton under our joint names,
 * rest pose = the T-pose of src/core/skeleton/rest.ts with the recording's median bone lengths.
 *
 * Rotations come from our pose features (encodePose's bone frames): a joint's rotation is the frame of
 * the bone leaving it along its chain (a leaf: the bone ending at it), relative to its parent joint's,
 * written as Zrotation Xrotation Yrotation. A joint whose position that rotation fixes (the chain's next
 * joint, with a bone of constant length) has 3 channels; every other joint also carries position
 * channels, so branch points (hips, shoulders, thumbs) and the stretching bones of real sensor data come
 * back exactly. A BVH has no "nobody there": frames without a body hold the nearest tracked pose.
 */
export function* writeBvh(rec: Recording, options: BvhWriteOptions = {}): Generator<string> {
  const unit = options.unitScale ?? 0.01;
  const tracked: number[] = [];
  for (let i = 0; i < rec.frameCount; i++) if (rec.present[i]) tracked.push(i);
  if (!tracked.length) throw new DecorumError('nothing to write: no frame has a body', { file: rec.info.source });

  const L = medianBoneLengths(rec.positions, rec.present, rec.frameCount);
  const rigid = rigidBones(rec, tracked);
  const order: number[] = [];
  const fmt = (v: number): string => {
    const s = v.toFixed(4);
    return s === '-0.0000' ? '0.0000' : s;
  };

  const lines: string[] = ['HIERARCHY'];
  const joint = (j: number, depth: number): void => {
    const pad = '  '.repeat(depth);
    order.push(j);
    const p = PARENT[j]!;
    const offset = p < 0 ? [0, 0, 0] : REST_DIRECTION[j]!.map((d) => (d * L[j]!) / unit);
    lines.push(`${pad}${p < 0 ? 'ROOT' : 'JOINT'} ${JOINT_NAMES[j]}`, `${pad}{`);
    lines.push(`${pad}  OFFSET ${offset.map(fmt).join(' ')}`);
    lines.push(`${pad}  CHANNELS ${rigid[j] ? '3' : '6 Xposition Yposition Zposition'} Zrotation Xrotation Yrotation`);
    const kids = CHILDREN[j]!;
    if (!kids.length) {
      const end = REST_DIRECTION[j]!.map((d) => fmt((d * END_SITE_M) / unit)).join(' ');
      lines.push(`${pad}  End Site`, `${pad}  {`, `${pad}    OFFSET ${end}`, `${pad}  }`);
    }
    for (const c of kids) joint(c, depth + 1);
    lines.push(`${pad}}`);
  };
  joint(J.SpineBase, 0);
  lines.push('MOTION', `Frames: ${rec.frameCount}`, `Frame Time: ${(1 / rec.fps).toFixed(7)}`);
  yield lines.join('\n') + '\n';

  const features = new Float64Array(FEATURE_SIZE);
  const F: BoneFrames = new Array<Quat>(JOINT_COUNT);
  const W: Quat[] = new Array<Quat>(JOINT_COUNT);
  let prev: number[] | null = null;
  let k = 0;
  for (let i = 0; i < rec.frameCount; i++) {
    // The nearest tracked frame (itself when tracked).
    while (k + 1 < tracked.length && Math.abs(tracked[k + 1]! - i) <= Math.abs(tracked[k]! - i)) k++;
    const f = tracked[k]!;
    const pos = rec.positions.subarray(f * JOINT_COUNT * 3, (f + 1) * JOINT_COUNT * 3);
    encodePose(pos, features, F);
    for (let j = 0; j < JOINT_COUNT; j++) W[j] = F[PRIMARY_CHILD[j]! >= 0 ? PRIMARY_CHILD[j]! : j]!;
    const values: number[] = [];
    for (const j of order) {
      const p = PARENT[j]!;
      if (p < 0) {
        values.push(pos[j * 3]! / unit, pos[j * 3 + 1]! / unit, pos[j * 3 + 2]! / unit, ...quatToEulerZXY(W[j]!));
        continue;
      }
      const inv = conjugate(W[p]!);
      if (!rigid[j]) {
        const t = rotate(inv, [
          pos[j * 3]! - pos[p * 3]!,
          pos[j * 3 + 1]! - pos[p * 3 + 1]!,
          pos[j * 3 + 2]! - pos[p * 3 + 2]!,
        ]);
        values.push(t[0] / unit, t[1] / unit, t[2] / unit);
      }
      values.push(...quatToEulerZXY(multiply(inv, W[j]!)));
    }
    if (prev) {
      // Keep each angle curve continuous instead of jumping by 360 (position channels are skipped).
      let c = 0;
      for (const j of order) {
        if (!rigid[j]) c += 3;
        for (let r = 0; r < 3; r++, c++) values[c] = unwrapDegrees(values[c]!, prev[c]!);
      }
    }
    prev = values;
    yield values.map(fmt).join(' ') + '\n';
  }
}

/** Bones whose position the parent's rotation fixes: the chain's next joint, at a constant length. */
function rigidBones(rec: Recording, tracked: number[]): boolean[] {
  const lo = new Float64Array(JOINT_COUNT).fill(Infinity);
  const hi = new Float64Array(JOINT_COUNT).fill(-Infinity);
  for (const f of tracked) {
    const L = boneLengthsOf(rec.positions.subarray(f * JOINT_COUNT * 3, (f + 1) * JOINT_COUNT * 3));
    for (let j = 0; j < JOINT_COUNT; j++) {
      lo[j] = Math.min(lo[j]!, L[j]!);
      hi[j] = Math.max(hi[j]!, L[j]!);
    }
  }
  return JOINT_NAMES.map((_, j) => {
    const p = PARENT[j]!;
    return p >= 0 && PRIMARY_CHILD[p] === j && hi[j]! - lo[j]! < RIGID_TOLERANCE_M;
  });
}
