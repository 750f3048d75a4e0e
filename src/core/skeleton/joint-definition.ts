import { DEFAULT_BONE_LENGTH, REST_DIRECTION } from './rest.js';
import { J, JOINT_COUNT, PARENT } from './joints.js';

/**
 * The one joint definition every source is brought to (docs/architecture.md, "Joint definition").
 *
 * Sensors and rigs disagree about the trunk: Kinect v1's "Spine" is a lumbar point behind the hip
 * centre, a mocap spine chain curves, Azure Kinect's SPINE_CHEST sits below Kinect v2's SpineShoulder, a
 * mocap or webcam neck point sits half way up the neck so head tilt lands in the Neck slot. Passed
 * through, each of those is a constant rotation the autoencoder never saw, and the trunk and head of a
 * polite person get replaced. So the four trunk points are not taken from any source; they are placed
 * by one rule from the points every source does measure (the hips and the shoulders):
 *
 * - SpineBase: the hips' midpoint, raised along the trunk by HIP_DROP x half the hip width, where the rest
 *   skeleton hangs the hips below it. Kinect v2 measures its own a few centimetres in front of the hips
 *   and a webcam has none: taken as measured, the hip and knee slots of the same standing pose differed
 *   by 0.7 rad between a Kinect recording and its webcam view.
 * - SpineShoulder: the shoulders' midpoint, raised along the trunk by SHOULDER_DROP x half the shoulder
 *   width ("along the trunk" = SpineBase -> shoulders' midpoint made perpendicular to the shoulder line),
 *   which is where the rest skeleton hangs the shoulders below it: the base of the neck.
 * - SpineMid: on the line SpineBase -> SpineShoulder at SPINE_MID_AT (the rest bone lengths), so the
 *   trunk bends in one place (the root's tilt) and the SpineShoulder slot only says how the shoulder
 *   line sits on it.
 * - Neck: on the trunk line above SpineShoulder, at the rest neck length scaled by the trunk, so every
 *   head tilt shows in the Head slot (Neck -> Head), whichever source saw it.
 * Head keeps the source's centre of the head (the readers make sure it is one, see bvh.ts).
 *
 * Each placed point is as certain as the hips' and the shoulders' mean confidences (below), so it is
 * measured when the trunk is. The rule is idempotent: applying it twice changes nothing.
 */
const L = DEFAULT_BONE_LENGTH;
export const SPINE_MID_AT = L[J.SpineMid]! / (L[J.SpineMid]! + L[J.SpineShoulder]!);
/** Neck length over the SpineBase -> SpineShoulder distance, at rest. */
export const NECK_PER_TRUNK = L[J.Neck]! / (L[J.SpineMid]! + L[J.SpineShoulder]!);
/** Rise of SpineShoulder over the shoulder line, per half shoulder width (the rest shoulder bones). */
export const SHOULDER_DROP = -REST_DIRECTION[J.ShoulderLeft]![1] / REST_DIRECTION[J.ShoulderLeft]![0];
/** Rise of SpineBase over the hip line, per half hip width (the rest hip bones). */
export const HIP_DROP = -REST_DIRECTION[J.HipLeft]![1] / REST_DIRECTION[J.HipLeft]![0];

/** The joints the definition places on every source. */
export const DEFINED_JOINTS: readonly number[] = [J.SpineBase, J.SpineShoulder, J.SpineMid, J.Neck];

/**
 * Confidence at or above which a joint counts as measured. Readers give 1 for a tracked joint, 0.5 for
 * one the sensor only inferred (Kinect TrackingState Inferred, Azure LOW) or that the reader placed
 * from its neighbours (a BVH rig without hands), 0 for none; the webcam gives landmark visibility.
 */
export const MEASURED_CONFIDENCE = 0.75;
/** Confidence a reader gives a joint it placed from its neighbours (not measured). */
export const PLACED_CONFIDENCE = 0.5;

export const isMeasured = (c: number): boolean => c >= MEASURED_CONFIDENCE;

/** Applies the definition in place to frame `frame` of positions (frames x 75) and confidence (frames x 25). */
export function applyJointDefinition(
  positions: { [i: number]: number; length: number },
  confidence: { [i: number]: number; length: number } | null = null,
  frame = 0,
): void {
  const o = frame * JOINT_COUNT * 3;
  const at = (j: number, k: number): number => positions[o + j * 3 + k]!;
  const p = (j: number): number[] => [at(j, 0), at(j, 1), at(j, 2)];
  const hips = [p(J.HipLeft), p(J.HipRight)] as const;
  const shoulders = [p(J.ShoulderLeft), p(J.ShoulderRight)] as const;
  // SpineBase: the hips' midpoint raised towards the shoulders (Kinect v2 puts its own a few cm in front
  // of the hips, a webcam has none); SpineShoulder: the shoulders' midpoint raised away from SpineBase.
  const base = raisedMidpoint(hips[0], hips[1], midpoint(shoulders[0], shoulders[1]), HIP_DROP);
  if (!base) return; // a degenerate pose keeps what the source gave
  const ss = raisedMidpoint(shoulders[0], shoulders[1], base, -SHOULDER_DROP);
  if (!ss) return;
  const trunk = [ss[0]! - base[0]!, ss[1]! - base[1]!, ss[2]! - base[2]!];
  const trunkLength = Math.hypot(trunk[0]!, trunk[1]!, trunk[2]!);
  for (let k = 0; k < 3; k++) {
    positions[o + J.SpineBase * 3 + k] = base[k]!;
    positions[o + J.SpineShoulder * 3 + k] = ss[k]!;
    positions[o + J.SpineMid * 3 + k] = base[k]! + SPINE_MID_AT * trunk[k]!;
    positions[o + J.Neck * 3 + k] = ss[k]! + (trunkLength > 1e-9 ? NECK_PER_TRUNK * trunk[k]! : 0);
  }
  if (confidence) {
    const c = frame * JOINT_COUNT;
    // A midpoint is as certain as its two ends on average: one shoulder the sensor inferred while it
    // tracks the other leaves the base of the neck measured (Kinect v2 itself tracks it then).
    const shoulders = 0.5 * (confidence[c + J.ShoulderLeft]! + confidence[c + J.ShoulderRight]!);
    const baseC = 0.5 * (confidence[c + J.HipLeft]! + confidence[c + J.HipRight]!);
    const ssC = Math.min(shoulders, baseC);
    confidence[c + J.SpineBase] = baseC;
    confidence[c + J.SpineShoulder] = ssC;
    confidence[c + J.SpineMid] = ssC;
    confidence[c + J.Neck] = ssC;
  }
}

const midpoint = (a: readonly number[], b: readonly number[]): number[] => [
  0.5 * (a[0]! + b[0]!),
  0.5 * (a[1]! + b[1]!),
  0.5 * (a[2]! + b[2]!),
];

/**
 * The midpoint of a and b moved by `drop` x half their distance along the line from the midpoint to
 * `towards`, made perpendicular to a-b (a negative drop moves away from `towards`): where the rest skeleton
 * hangs a pair of joints below (or above) the point between them. null for a degenerate pose.
 */
function raisedMidpoint(
  a: readonly number[],
  b: readonly number[],
  towards: readonly number[],
  drop: number,
): number[] | null {
  const mid = midpoint(a, b);
  const across = [a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!];
  const width = Math.hypot(across[0]!, across[1]!, across[2]!);
  let up = [towards[0]! - mid[0]!, towards[1]! - mid[1]!, towards[2]! - mid[2]!];
  if (width > 1e-9) {
    const d = (up[0]! * across[0]! + up[1]! * across[1]! + up[2]! * across[2]!) / (width * width);
    up = [up[0]! - d * across[0]!, up[1]! - d * across[1]!, up[2]! - d * across[2]!];
  }
  const n = Math.hypot(up[0]!, up[1]!, up[2]!);
  if (!(n > 1e-9) || !Number.isFinite(n)) return null;
  const rise = (drop * width) / 2 / n;
  return [mid[0]! + rise * up[0]!, mid[1]! + rise * up[1]!, mid[2]! + rise * up[2]!];
}

/** The definition applied to every present frame of a recording's arrays. */
export function applyJointDefinitionToFrames(
  positions: Float32Array | Float64Array,
  confidence: Float32Array | Float64Array | null,
  present: ArrayLike<number> | null,
  frames: number,
): void {
  for (let f = 0; f < frames; f++) if (!present || present[f]) applyJointDefinition(positions, confidence, f);
}

/**
 * Whether the bone ending at each joint (the pose-feature slot) was measured: the joint and its parent
 * both measured (the root slot: the hips and SpineBase). Writes 25 values (1 / 0) to out.
 */
export function measuredSlots(confidence: ArrayLike<number>, out: Uint8Array, offset = 0): Uint8Array {
  for (let j = 0; j < JOINT_COUNT; j++) {
    const p = PARENT[j]!;
    const c = confidence[offset + j]!;
    if (p < 0) {
      out[j] =
        isMeasured(c) && isMeasured(confidence[offset + J.HipLeft]!) && isMeasured(confidence[offset + J.HipRight]!)
          ? 1
          : 0;
    } else out[j] = isMeasured(c) && isMeasured(confidence[offset + p]!) ? 1 : 0;
  }
  return out;
}
