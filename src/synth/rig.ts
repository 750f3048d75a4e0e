import {
  add,
  conjugate,
  cross,
  decodePose,
  dot,
  FEATURE_SIZE,
  fromUnitVectors,
  identity,
  J,
  JOINT_COUNT,
  length,
  multiply,
  normalize,
  type Quat,
  readVec3,
  REST_DIRECTION,
  rotate,
  rotationY,
  scale,
  slerp,
  sub,
  toRotationVector,
  type Vec3,
} from '../core/index.js';
import { clamp } from './curves.js';
import type { Performer } from './performer.js';

/**
 * The generator's body model. Motion is authored as joint rotations (a BodyState: root, spine, neck and
 * head angles, arm rotations, where the feet stand) and turned into positions by the core's decodePose
 * with the performer's bone lengths, so bone lengths are exactly constant. Arms reaching for a point
 * (the nose, a hip, a phone) and planted legs use a small analytic two-bone solve, and every solved
 * direction is stored as the shortest-arc local rotation the pose features use.
 *
 * Coordinates are the performer frame: metres, floor y = 0, x to the performer's left at the start,
 * z forward. generate() places that frame in the room.
 */
export interface Euler {
  /** About x: forward bend / nod down is positive. */
  pitch: number;
  /** About y: turning to the performer's left is positive. */
  yaw: number;
  /** About z: positive lifts the left side (tilts the top towards the performer's right). */
  roll: number;
}

export interface FootState {
  /** Ankle joint position, performer frame. */
  pos: Vec3;
  /** Heading of the foot (radians about y, 0 = forward, positive towards the left). */
  yaw: number;
  /** Extra pitch of the foot, toes down positive (0 = flat on the floor). */
  pitch: number;
}

/** Local rotations of one arm's six slots: Shoulder (clavicle), Elbow (upper arm), Wrist (forearm), Hand, HandTip, Thumb. */
export type ArmPose = Quat[];

export interface BodyState {
  /** SpineBase, performer frame. */
  root: Vec3;
  /** Body heading relative to the performer frame, radians. */
  heading: number;
  pelvis: Euler;
  spineLow: Euler;
  spineHigh: Euler;
  neck: Euler;
  head: Euler;
  /** Extra clavicle elevation per side (0 left, 1 right), radians. */
  shrug: [number, number];
  feet: [FootState, FootState];
  arms: [ArmPose, ArmPose];
}

export type Side = 0 | 1;
/** +1 for the left side (+x), -1 for the right. */
export const sideSign = (side: Side): number => (side === 0 ? 1 : -1);
export const SIDE_NAME = ['left', 'right'] as const;

export const ARM_SLOTS: readonly (readonly number[])[] = [
  [J.ShoulderLeft, J.ElbowLeft, J.WristLeft, J.HandLeft, J.HandTipLeft, J.ThumbLeft],
  [J.ShoulderRight, J.ElbowRight, J.WristRight, J.HandRight, J.HandTipRight, J.ThumbRight],
];
export const LEG_SLOTS: readonly (readonly number[])[] = [
  [J.HipLeft, J.KneeLeft, J.AnkleLeft, J.FootLeft],
  [J.HipRight, J.KneeRight, J.AnkleRight, J.FootRight],
];

/** The T-pose rotations (identity) for an arm, replaced by the idle layer every frame. */
export const restArm = (): ArmPose => [identity(), identity(), identity(), identity(), identity(), identity()];

export const euler = (pitch = 0, yaw = 0, roll = 0): Euler => ({ pitch, yaw, roll });
const qx = (a: number): Quat => [Math.sin(a / 2), 0, 0, Math.cos(a / 2)];
const qz = (a: number): Quat => [0, 0, Math.sin(a / 2), Math.cos(a / 2)];
/** Yaw, then pitch, then roll (intrinsic). */
export function eulerQuat(e: Euler): Quat {
  return multiply(multiply(rotationY(e.yaw), qx(e.pitch)), qz(e.roll));
}

/** v rotated towards w (in their common plane) by angle. */
export function towards(v: Vec3, w: Vec3, angle: number): Vec3 {
  const p = sub(w, scale(v, dot(w, v)));
  const l = length(p);
  if (l < 1e-9) return v;
  return add(scale(v, Math.cos(angle)), scale(p, Math.sin(angle) / l));
}

/** Component of v perpendicular to unit a, normalised (fallback when v is parallel to a). */
export function perpendicular(v: Vec3, a: Vec3, fallback: Vec3): Vec3 {
  let p = sub(v, scale(a, dot(v, a)));
  if (length(p) < 1e-6) p = sub(fallback, scale(a, dot(fallback, a)));
  return normalize(p);
}

export const angleOf = (a: Vec3, b: Vec3): number => Math.acos(clamp(dot(normalize(a), normalize(b)), -1, 1));

/**
 * Analytic two-bone solve: from `base`, bones of length l1 then l2 reaching for `target`, the middle
 * joint bending towards `pole`. Out-of-reach targets are approached along the line (the chain stretches
 * straight); too-near targets fold the chain.
 */
export function twoBone(base: Vec3, target: Vec3, l1: number, l2: number, pole: Vec3): { first: Vec3; second: Vec3 } {
  const d = sub(target, base);
  let dist = length(d);
  const dir = dist > 1e-9 ? scale(d, 1 / dist) : normalize(pole);
  dist = clamp(dist, Math.abs(l1 - l2) + 1e-4, (l1 + l2) * (1 - 1e-5));
  const cosA = clamp((l1 * l1 + dist * dist - l2 * l2) / (2 * l1 * dist), -1, 1);
  const sinA = Math.sqrt(1 - cosA * cosA);
  const p = perpendicular(pole, dir, Math.abs(dir[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0]);
  const mid = add(base, scale(add(scale(dir, cosA), scale(p, sinA)), l1));
  const end = add(base, scale(dir, dist));
  return { first: normalize(sub(mid, base)), second: normalize(sub(end, mid)) };
}

/** Arm bone directions in world coordinates. */
export interface ArmDirections {
  clavicle: Vec3;
  upper: Vec3;
  fore: Vec3;
  hand: Vec3;
  tip: Vec3;
  thumb: Vec3;
}

/** What an arm reaches for, already in world (performer-frame) coordinates. */
export interface Reach {
  point: Vec3;
  /** Which joint goes to the point. */
  effector: 'tip' | 'hand' | 'wrist';
  /** Wrist -> hand direction wanted. */
  hand: Vec3;
  /** Palm normal wanted (the side the palm faces). */
  palm: Vec3;
  /** Direction the elbow should bend towards. */
  pole: Vec3;
  /** Finger curl towards the palm, radians (default 0.25). */
  curl?: number;
  /** Extra clavicle elevation, radians. */
  shrug?: number;
}

/** The most the wrist bends away from the forearm line before the solve pulls the hand back in line. */
const WRIST_LIMIT = 1.35;

export function blendArm(a: ArmPose, b: ArmPose, w: number): ArmPose {
  if (w <= 0) return a;
  if (w >= 1) return b;
  return a.map((q, i) => slerp(q, b[i]!, w));
}

/** A place on the head, in the head's frame (metres for an average head; scaled by headScale). */
export const FACE = {
  nose: [0, -0.025, 0.1],
  mouth: [0, -0.066, 0.088],
  chin: [0, -0.108, 0.062],
  cheek: [0.052, -0.038, 0.072],
  temple: [0.068, 0.03, 0.045],
  ear: [0.078, -0.01, 0.0],
  crown: [0, 0.105, -0.01],
  back: [0.035, 0.06, -0.085],
  forehead: [0, 0.05, 0.088],
} as const satisfies Record<string, readonly [number, number, number]>;
export type Landmark = keyof typeof FACE;

export class Rig {
  readonly L: Float64Array;
  /** Body scale relative to a 1.78 m adult (for distances authored on an average body). */
  readonly s: number;
  readonly features = new Float64Array(FEATURE_SIZE);
  readonly positions = new Float64Array(FEATURE_SIZE);
  readonly frames: Quat[] = new Array<Quat>(JOINT_COUNT).fill(identity());
  private rootPos: Vec3 = [0, 0, 0];
  private rootHeading = 0;

  constructor(readonly performer: Performer) {
    this.L = performer.boneLength;
    this.s = performer.height / 1.78;
  }

  point(j: number): Vec3 {
    return readVec3(this.positions, j);
  }
  frame(j: number): Quat {
    return this.frames[j]!;
  }
  /** A point given in joint j's frame (offset authored for a 1.78 m body, scaled). */
  at(j: number, offset: Vec3, scaleBy = this.s): Vec3 {
    return add(this.point(j), rotate(this.frame(j), scale(offset, scaleBy)));
  }
  /** A direction given in joint j's frame. */
  dir(j: number, v: Vec3): Vec3 {
    return rotate(this.frame(j), normalize(v));
  }
  /** A face landmark in world coordinates; side mirrors lateral landmarks (0 left, 1 right). */
  landmark(name: Landmark, side: Side = 0, extra: Vec3 = [0, 0, 0]): Vec3 {
    const o = FACE[name];
    const m = sideSign(side);
    return this.at(J.Head, [o[0] * m + extra[0], o[1] + extra[1], o[2] + extra[2]], this.performer.headScale);
  }
  /** The heading-only frame of the body (gravity-aligned). */
  headingFrame(): Quat {
    return rotationY(this.rootHeading);
  }

  private setSlot(j: number, q: Quat): void {
    const v = toRotationVector(q);
    this.features[j * 3] = v[0];
    this.features[j * 3 + 1] = v[1];
    this.features[j * 3 + 2] = v[2];
  }

  /**
   * Lowers the root just enough that every foot can still be reached with a hair of knee bend (weight
   * shifts and bows would otherwise pull a straight leg off the floor). Returns the drop in metres.
   */
  reachDrop(st: BodyState): number {
    const F = multiply(
      rotationY(st.heading + st.pelvis.yaw),
      eulerQuat({ pitch: st.pelvis.pitch, yaw: 0, roll: st.pelvis.roll }),
    );
    let drop = 0;
    for (const side of [0, 1] as const) {
      const [jH, jK, jA] = LEG_SLOTS[side]!;
      const hip = add(st.root, scale(rotate(F, REST_DIRECTION[jH!]!), this.L[jH!]!));
      const A = st.feet[side].pos;
      const reach = (this.L[jK!]! + this.L[jA!]!) * 0.996;
      const h2 = (hip[0] - A[0]) ** 2 + (hip[2] - A[2]) ** 2;
      if (h2 >= reach * reach) continue;
      const need = hip[1] - A[1] - Math.sqrt(reach * reach - h2);
      drop = Math.max(drop, need);
    }
    return drop;
  }

  /** Trunk, head and hips from the state (arms at rest rotations, legs straight): anchors for the limbs. */
  torso(st: BodyState): void {
    this.features.fill(0);
    this.setSlot(J.SpineBase, eulerQuat({ pitch: st.pelvis.pitch, yaw: 0, roll: st.pelvis.roll }));
    this.setSlot(J.SpineMid, eulerQuat(st.spineLow));
    this.setSlot(J.SpineShoulder, eulerQuat(st.spineHigh));
    this.setSlot(J.Neck, eulerQuat(st.neck));
    this.setSlot(J.Head, eulerQuat(st.head));
    this.rootPos = st.root;
    this.rootHeading = st.heading + st.pelvis.yaw;
    decodePose(
      this.features,
      { position: this.rootPos, heading: this.rootHeading },
      this.L,
      this.positions,
      this.frames,
    );
  }

  /** Clavicle direction for an upper arm direction (scapula rhythm: it rises and comes forward with the arm). */
  private clavicle(side: Side, upper: Vec3 | null, shrug: number): Vec3 {
    const jS = ARM_SLOTS[side]![0]!;
    const chest = this.frame(J.SpineShoulder);
    const m = sideSign(side);
    let elev = shrug;
    let prot = 0;
    if (upper) {
      const u = rotate(conjugate(chest), upper);
      elev += 0.32 * clamp((u[1] + 0.25) / 1.25, 0, 1) ** 1.6;
      prot = 0.2 * clamp(u[2], 0, 1) + 0.12 * clamp(-m * u[0], 0, 1);
    }
    const rest = REST_DIRECTION[jS]!;
    let d = towards(rest, [0, 1, 0], elev);
    d = towards(d, [0, 0, 1], prot);
    return rotate(chest, d);
  }

  /** Shoulder joint position for a clavicle direction. */
  private shoulderAt(side: Side, clavicle: Vec3): Vec3 {
    return add(this.point(J.SpineShoulder), scale(clavicle, this.L[ARM_SLOTS[side]![0]!]!));
  }

  /** Local rotations for the six arm slots from world bone directions (shortest arcs, as encodePose). */
  armFromDirections(side: Side, d: ArmDirections): ArmPose {
    const [jS, jE, jW, jH, jT, jTh] = ARM_SLOTS[side]! as [number, number, number, number, number, number];
    const local = (j: number, parent: Quat, dir: Vec3): Quat =>
      fromUnitVectors(REST_DIRECTION[j]!, normalize(rotate(conjugate(parent), dir)));
    const chest = this.frame(J.SpineShoulder);
    const lc = local(jS, chest, d.clavicle);
    const Fc = multiply(chest, lc);
    const lu = local(jE, Fc, d.upper);
    const Fu = multiply(Fc, lu);
    const lf = local(jW, Fu, d.fore);
    const Ff = multiply(Fu, lf);
    const lh = local(jH, Ff, d.hand);
    const Fh = multiply(Ff, lh);
    const lt = local(jT, Fh, d.tip);
    const lth = local(jTh, Ff, d.thumb);
    return [lc, lu, lf, lh, lt, lth];
  }

  /** Hand, fingertip and thumb directions from the forearm, a wanted hand direction, palm normal and curl. */
  handDirections(side: Side, fore: Vec3, hand: Vec3, palm: Vec3, curl: number): { hand: Vec3; tip: Vec3; thumb: Vec3 } {
    let h = normalize(hand);
    const bend = angleOf(fore, h);
    if (bend > WRIST_LIMIT) h = towards(fore, h, WRIST_LIMIT);
    const nf = perpendicular(palm, fore, [0, -1, 0]);
    const nh = perpendicular(palm, h, nf);
    const tip = towards(h, nh, curl);
    // Thumb: 45 degrees from the forearm towards the thumb side, which the palm normal fixes.
    const t = scale(cross(fore, nf), -sideSign(side));
    return { hand: h, tip: normalize(tip), thumb: normalize(add(fore, t)) };
  }

  /** Solves an arm reaching for a point; returns its local rotations. */
  solveArm(side: Side, reach: Reach, baseShrug = 0): ArmPose {
    const [, jE, jW, jH, jT] = ARM_SLOTS[side]! as [number, number, number, number, number, number];
    const L = this.L;
    const curl = reach.curl ?? 0.25;
    let hand = normalize(reach.hand);
    let upper: Vec3 | null = null;
    let dirs: ArmDirections | null = null;
    for (let iter = 0; iter < 3; iter++) {
      const clav = this.clavicle(side, upper, baseShrug + (reach.shrug ?? 0));
      const S = this.shoulderAt(side, clav);
      const nh = perpendicular(reach.palm, hand, [0, -1, 0]);
      const tipDir = towards(hand, nh, curl);
      let W = reach.point;
      if (reach.effector !== 'wrist') W = sub(W, scale(hand, L[jH]!));
      if (reach.effector === 'tip') W = sub(W, scale(tipDir, L[jT]!));
      const { first, second } = twoBone(S, W, L[jE]!, L[jW]!, reach.pole);
      upper = first;
      const hd = this.handDirections(side, second, reach.hand, reach.palm, curl);
      hand = hd.hand;
      dirs = { clavicle: clav, upper: first, fore: second, ...hd };
    }
    return this.armFromDirections(side, dirs!);
  }

  /**
   * A relaxed hanging arm: mostly hanging with gravity (so it stays down when the trunk bows), partly
   * carried by the chest. Angles in radians; `swing` moves the arm forward (+) or back.
   */
  hangingArm(side: Side, abduct: number, elbowFlex: number, swing: number, shrug: number, wristFlex = 0.12): ArmPose {
    const m = sideSign(side);
    const B = slerp(this.headingFrame(), this.frame(J.SpineShoulder), 0.3);
    const upperB = normalize([m * Math.sin(abduct), -Math.cos(abduct), Math.sin(swing)]);
    const upper = rotate(B, upperB);
    const fwd = rotate(B, [-m * 0.18, 0, 1]);
    const fore = towards(upper, fwd, elbowFlex);
    const palm = rotate(B, [-m, 0, 0.15]);
    const hand = towards(fore, rotate(B, [-m * 0.5, 0, 1]), wristFlex);
    const clav = this.clavicle(side, upper, shrug);
    return this.armFromDirections(side, {
      clavicle: clav,
      upper,
      fore,
      ...this.handDirections(side, fore, hand, palm, 0.35),
    });
  }

  /** Sets the leg rotations so the ankles stand where the state says, knees bending towards the toes. */
  legs(st: BodyState): void {
    const L = this.L;
    for (const side of [0, 1] as const) {
      const [jH, jK, jA, jF] = LEG_SLOTS[side]! as [number, number, number, number];
      const foot = st.feet[side];
      const hip = this.point(jH);
      const Fh = this.frame(jH);
      const m = sideSign(side);
      const toe: Vec3 = [Math.sin(foot.yaw), 0, Math.cos(foot.yaw)];
      const body = rotate(this.headingFrame(), [m * 0.08, 0, 1]);
      const pole = normalize(add(toe, body));
      const { first, second } = twoBone(hip, foot.pos, L[jK]!, L[jA]!, pole);
      const phi = Math.atan2(-REST_DIRECTION[jF]![1], REST_DIRECTION[jF]![2]) + foot.pitch;
      const footDir: Vec3 = [Math.sin(foot.yaw) * Math.cos(phi), -Math.sin(phi), Math.cos(foot.yaw) * Math.cos(phi)];
      const lk = fromUnitVectors(REST_DIRECTION[jK]!, normalize(rotate(conjugate(Fh), first)));
      const Fk = multiply(Fh, lk);
      const la = fromUnitVectors(REST_DIRECTION[jA]!, normalize(rotate(conjugate(Fk), second)));
      const Fa = multiply(Fk, la);
      const lf = fromUnitVectors(REST_DIRECTION[jF]!, normalize(rotate(conjugate(Fa), footDir)));
      this.setSlot(jK, lk);
      this.setSlot(jA, la);
      this.setSlot(jF, lf);
    }
  }

  /** Writes the arms and decodes the final pose into `positions` (and `frames`). */
  finish(st: BodyState): Float64Array {
    for (const side of [0, 1] as const) {
      ARM_SLOTS[side]!.forEach((j, i) => this.setSlot(j, st.arms[side][i]!));
    }
    decodePose(
      this.features,
      { position: this.rootPos, heading: this.rootHeading },
      this.L,
      this.positions,
      this.frames,
    );
    return this.positions;
  }
}
