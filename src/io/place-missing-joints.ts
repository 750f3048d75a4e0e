import {
  add,
  bodyFrame,
  DEFAULT_BONE_LENGTH,
  distance,
  J,
  JOINT_COUNT,
  type JointName,
  normalize,
  PARENT,
  readVec3,
  rotate,
  scale,
  sub,
  type Vec3,
  writeVec3,
} from '../core/index.js';

/**
 * Joints a source without them (most BVH rigs have no hand tip or thumb point, some no mid spine) can
 * have placed from their neighbours. Everything else must come from the source.
 */
export const PLACEABLE: readonly JointName[] = [
  'SpineShoulder',
  'SpineMid',
  'Neck',
  'HandLeft',
  'HandRight',
  'HandTipLeft',
  'HandTipRight',
  'ThumbLeft',
  'ThumbRight',
  'FootLeft',
  'FootRight',
];

/**
 * Fills the joints in `missing` (all in PLACEABLE) of one pose, in world metres, in an order where each
 * placement only uses joints already there: spine points halfway between their neighbours; hand, tip
 * and thumb continue the forearm with Kinect-like proportions (thumb turned towards the body's front);
 * the foot points forward and a little down from the ankle, scaled by the shin.
 */
export function placeMissingJoints(pos: Float64Array | Float32Array, missing: ReadonlySet<number>): void {
  const at = (j: number): Vec3 => readVec3(pos, j);
  const mid = (a: number, b: number): Vec3 => scale(add(at(a), at(b)), 0.5);
  const set = (j: number, v: Vec3): void => writeVec3(pos, j, v);
  if (missing.has(J.SpineShoulder)) set(J.SpineShoulder, mid(J.ShoulderLeft, J.ShoulderRight));
  if (missing.has(J.SpineMid)) set(J.SpineMid, mid(J.SpineBase, J.SpineShoulder));
  if (missing.has(J.Neck)) set(J.Neck, mid(J.SpineShoulder, J.Head));
  const forward = rotate(bodyFrame(pos), [0, 0, 1]);
  const L = DEFAULT_BONE_LENGTH;
  for (const s of ['Left', 'Right'] as const) {
    const elbow = at(J[`Elbow${s}`]);
    const wrist = at(J[`Wrist${s}`]);
    const forearm = distance(elbow, wrist);
    const dir = normalize(sub(wrist, elbow));
    const k = forearm / L[J[`Wrist${s}`]]!;
    if (missing.has(J[`Hand${s}`])) set(J[`Hand${s}`], add(wrist, scale(dir, L[J[`Hand${s}`]]! * k)));
    if (missing.has(J[`HandTip${s}`])) {
      const hand = at(J[`Hand${s}`]);
      const d = normalize(sub(hand, wrist));
      set(J[`HandTip${s}`], add(hand, scale(d[0] || d[1] || d[2] ? d : dir, L[J[`HandTip${s}`]]! * k)));
    }
    if (missing.has(J[`Thumb${s}`]))
      set(J[`Thumb${s}`], add(wrist, scale(normalize(add(dir, forward)), L[J[`Thumb${s}`]]! * k)));
    if (missing.has(J[`Foot${s}`])) {
      const ankle = at(J[`Ankle${s}`]);
      const shin = distance(at(J[`Knee${s}`]), ankle) / L[J[`Ankle${s}`]]!;
      set(J[`Foot${s}`], add(ankle, scale(normalize(add(forward, [0, -0.3, 0])), L[J[`Foot${s}`]]! * shin)));
    }
  }
}

/** Hand, tip, thumb and foot points a source may collapse onto their parent joint. */
const COLLAPSIBLE: readonly number[] = [
  J.HandLeft,
  J.HandRight,
  J.HandTipLeft,
  J.HandTipRight,
  J.ThumbLeft,
  J.ThumbRight,
  J.FootLeft,
  J.FootRight,
];
/** A bone this short says nothing about where its end is. */
const COLLAPSED_M = 0.005;

/**
 * Re-places, in every present frame, the extremities that sit on their parent joint (or a thumb on its
 * hand): a converter that fills joints its source lacks by copying a neighbour (Kinect v1 data as Azure
 * JSON: hand tip = thumb = hand),
 * a sensor whose hand tip collapses onto the hand. Left there, a zero-length bone encodes as a rotation
 * nobody makes; placed like a rig's missing joints and marked placed (confidence `placed`), it is
 * neither a strange pose nor evidence. Returns how many joints were re-placed.
 */
export function placeCollapsedJoints(
  positions: Float32Array,
  confidence: Float32Array,
  present: ArrayLike<number>,
  frames: number,
  placed: number,
): number {
  const pose = new Float64Array(JOINT_COUNT * 3);
  const missing = new Set<number>();
  let count = 0;
  for (let f = 0; f < frames; f++) {
    if (!present[f]) continue;
    const o = f * JOINT_COUNT * 3;
    missing.clear();
    const apart = (a: number, b: number): number =>
      Math.hypot(
        positions[o + a * 3]! - positions[o + b * 3]!,
        positions[o + a * 3 + 1]! - positions[o + b * 3 + 1]!,
        positions[o + a * 3 + 2]! - positions[o + b * 3 + 2]!,
      );
    for (const j of COLLAPSIBLE) if (apart(j, PARENT[j]!) < COLLAPSED_M) missing.add(j);
    // A thumb hangs off the wrist, but a converter copies the hand into it.
    if (apart(J.ThumbLeft, J.HandLeft) < COLLAPSED_M) missing.add(J.ThumbLeft);
    if (apart(J.ThumbRight, J.HandRight) < COLLAPSED_M) missing.add(J.ThumbRight);
    if (!missing.size) continue;
    // A collapsed hand takes its tip and thumb with it: they are placed from the placed hand.
    for (const s of ['Left', 'Right'] as const) {
      if (missing.has(J[`Hand${s}`])) {
        missing.add(J[`HandTip${s}`]);
        missing.add(J[`Thumb${s}`]);
      }
    }
    for (let i = 0; i < pose.length; i++) pose[i] = positions[o + i]!;
    placeMissingJoints(pose, missing);
    for (const j of missing) {
      for (let k = 0; k < 3; k++) positions[o + j * 3 + k] = pose[j * 3 + k]!;
      confidence[f * JOINT_COUNT + j] = Math.min(confidence[f * JOINT_COUNT + j]!, placed);
      count++;
    }
  }
  return count;
}
