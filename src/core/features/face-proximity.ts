import { FEATURE_SIZE, J } from '../skeleton/joints.js';
import { DEFAULT_BONE_LENGTH } from '../skeleton/rest.js';
import { decodePose, type RootTransform } from './pose-features.js';

/**
 * Face proximity: how close each hand is to the head, from the 75 pose features alone. These are the
 * first two contact channels, the reliability model's second input (contact-channels.ts; MODEL_CARD.md,
 * "Inputs"): the autoencoder also reconstructs them, and a hand at the face, which no appropriate
 * behaviour brings there, is what it cannot reproduce. Rotation features spread a face touch over shoulder, elbow and wrist angles that polite
 * gestures use too; the distance says it in one number.
 *
 * For each hand: d = the smallest distance from the Head joint to the Hand, HandTip or Thumb joint of the
 * pose decoded on the canonical skeleton (DEFAULT_BONE_LENGTH, so every body is the same size), and
 * of those only the ones the sensor measured when a measured mask is given (see MeasuredJoints: a tip or
 * thumb that a reader placed along the limb is a guess, and a straight guessed finger reaches 4 cm nearer
 * the face than the curled real one of a beckoning hand; the Hand always counts), and
 *   proximity = exp(-(d / FACE_PROXIMITY_SCALE)^2)
 * which is about 0.6 at a nose scratch (d ~ 0.1 m), 0.05 for a wave beside the head (0.26 m) and 0 for
 * hands at rest. Channel 0 is the left hand, 1 the right.
 */
export const FACE_PROXIMITY_CHANNELS = 2;
export const FACE_PROXIMITY_SCALE = 0.15;

const ORIGIN: RootTransform = { position: [0, 0, 0], heading: 0 };
const HANDS: readonly (readonly number[])[] = [
  [J.HandLeft, J.HandTipLeft, J.ThumbLeft],
  [J.HandRight, J.HandTipRight, J.ThumbRight],
];

/** Writes the 2 channels of one pose (75 features at `offset`) to out[outOffset..]. `scratch`: 75 values. */
export function faceProximity(
  features: ArrayLike<number>,
  offset: number,
  out: { [i: number]: number },
  outOffset: number,
  scratch: Float64Array = new Float64Array(FEATURE_SIZE),
  measured?: MeasuredJoints,
): void {
  faceProximityOf(canonicalPose(features, offset, scratch), out, outOffset, measured);
}

/**
 * Which joints of one frame the sensor measured: `flags[offset + j]` is 1 for a measured joint j, 0 for
 * one it inferred or a reader placed (joint-definition.ts isMeasured). Absent: every joint counts.
 */
export interface MeasuredJoints {
  flags: ArrayLike<number>;
  offset: number;
}

/** Whether joint j counts as measured under `m` (every joint does without a mask). */
export const counts = (m: MeasuredJoints | undefined, j: number): boolean => !m || m.flags[m.offset + j] === 1;

/** The pose at `offset` decoded on the canonical skeleton, heading removed (x: the performer's left). */
export function canonicalPose(features: ArrayLike<number>, offset: number, scratch: Float64Array): Float64Array {
  const pose = offset === 0 && features.length === FEATURE_SIZE ? features : sliceOf(features, offset);
  return decodePose(pose, ORIGIN, DEFAULT_BONE_LENGTH, scratch) as Float64Array;
}

/** faceProximity of a pose already decoded by canonicalPose. */
export function faceProximityOf(
  p: ArrayLike<number>,
  out: { [i: number]: number },
  outOffset: number,
  measured?: MeasuredJoints,
): void {
  const hx = p[J.Head * 3]!,
    hy = p[J.Head * 3 + 1]!,
    hz = p[J.Head * 3 + 2]!;
  for (let side = 0; side < 2; side++) {
    let best = Infinity;
    for (const j of HANDS[side]!) {
      // The Hand (first) always counts: the wrist's own evidence decides whether the score is used.
      if (j !== HANDS[side]![0] && !counts(measured, j)) continue;
      const d = Math.hypot(p[j * 3]! - hx, p[j * 3 + 1]! - hy, p[j * 3 + 2]! - hz);
      if (d < best) best = d;
    }
    const u = best / FACE_PROXIMITY_SCALE;
    out[outOffset + side] = Math.exp(-u * u);
  }
}

/** The channels of every pose in `rows` (frames * 75) -> frames * 2. */
export function faceProximityRows(rows: ArrayLike<number>, frames: number): Float32Array {
  const out = new Float32Array(frames * FACE_PROXIMITY_CHANNELS);
  const scratch = new Float64Array(FEATURE_SIZE);
  for (let f = 0; f < frames; f++) faceProximity(rows, f * FEATURE_SIZE, out, f * FACE_PROXIMITY_CHANNELS, scratch);
  return out;
}

function sliceOf(a: ArrayLike<number>, offset: number): ArrayLike<number> {
  if (ArrayBuffer.isView(a)) return (a as unknown as Float32Array).subarray(offset, offset + FEATURE_SIZE);
  return Array.prototype.slice.call(a, offset, offset + FEATURE_SIZE) as number[];
}
