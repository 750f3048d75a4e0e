import { angleBetween, conjugate, FEATURE_SIZE, JOINT_COUNT, jointRotation, multiply } from '../../core/index.js';

/**
 * Per-frame joint motion as geodesic angles between consecutive local rotations. A difference of
 * rotation vectors is not an angle: near pi the same rotation has two vectors 2 pi apart, and a turn of
 * the axis reads as motion; the angle between the two rotations is the turn the avatar shows.
 */

/**
 * Per frame and joint (frames * 25), the angle (rad) joint j turned from frame t - 1 to t; NaN at frame 0
 * and wherever either frame is not valid (valid[t] === 0, e.g. nobody tracked).
 */
export function jointSteps(features: ArrayLike<number>, frames: number, valid?: ArrayLike<number>): Float32Array {
  checkRows(features, frames);
  const out = new Float32Array(frames * JOINT_COUNT).fill(NaN);
  for (let t = 1; t < frames; t++) {
    if (valid && (!valid[t] || !valid[t - 1])) continue;
    for (let j = 0; j < JOINT_COUNT; j++) {
      out[t * JOINT_COUNT + j] = angleBetween(
        jointRotation(features, t * FEATURE_SIZE, j),
        jointRotation(features, (t - 1) * FEATURE_SIZE, j),
      );
    }
  }
  return out;
}

/**
 * Per frame and joint, the angle (rad) between the turn t-2 -> t-1 and the turn t-1 -> t: how much the
 * joint's per-frame rotation changed (a geodesic acceleration, rad per frame squared). NaN where any of
 * the three frames is missing.
 */
export function jointAccelerations(
  features: ArrayLike<number>,
  frames: number,
  valid?: ArrayLike<number>,
): Float32Array {
  checkRows(features, frames);
  const out = new Float32Array(frames * JOINT_COUNT).fill(NaN);
  for (let t = 2; t < frames; t++) {
    if (valid && (!valid[t] || !valid[t - 1] || !valid[t - 2])) continue;
    for (let j = 0; j < JOINT_COUNT; j++) out[t * JOINT_COUNT + j] = accelerationAt(features, t, j);
  }
  return out;
}

/** The geodesic acceleration of joint j at frame t (t >= 2) of a feature array. */
export function accelerationAt(features: ArrayLike<number>, t: number, j: number): number {
  const q0 = jointRotation(features, (t - 2) * FEATURE_SIZE, j);
  const q1 = jointRotation(features, (t - 1) * FEATURE_SIZE, j);
  const q2 = jointRotation(features, t * FEATURE_SIZE, j);
  return angleBetween(multiply(q2, conjugate(q1)), multiply(q1, conjugate(q0)));
}

/** The p-quantile (0..1, nearest rank) of the finite values; NaN when there are none. */
export function percentile(values: ArrayLike<number>, p: number): number {
  if (!(p >= 0 && p <= 1)) throw new RangeError(`percentile ${p} is not in [0, 1]`);
  const v: number[] = [];
  for (let i = 0; i < values.length; i++) if (Number.isFinite(values[i]!)) v.push(values[i]!);
  if (!v.length) return NaN;
  v.sort((a, b) => a - b);
  return v[Math.min(v.length - 1, Math.max(0, Math.ceil(p * v.length) - 1))]!;
}

function checkRows(features: ArrayLike<number>, frames: number): void {
  if (!Number.isInteger(frames) || frames < 0) throw new RangeError(`frame count ${frames} is not a whole number`);
  if (features.length < frames * FEATURE_SIZE)
    throw new RangeError(`${features.length} feature values for ${frames} frames of ${FEATURE_SIZE}`);
}
