import { JOINT_COUNT, PARENT } from '../skeleton/joints.js';
import { DEFAULT_BONE_LENGTH } from '../skeleton/rest.js';

/** Length of each bone (indexed by child joint; 0 for the root) in one pose. */
export function boneLengthsOf(positions: ArrayLike<number>): Float64Array {
  const L = new Float64Array(JOINT_COUNT);
  for (let j = 0; j < JOINT_COUNT; j++) {
    const p = PARENT[j]!;
    if (p < 0) continue;
    L[j] = Math.hypot(
      positions[j * 3]! - positions[p * 3]!,
      positions[j * 3 + 1]! - positions[p * 3 + 1]!,
      positions[j * 3 + 2]! - positions[p * 3 + 2]!,
    );
  }
  return L;
}

/**
 * A performer's bone lengths: the per-bone median over the frames that have a body, which shrugs off
 * the tracking glitches that stretch a bone for a few frames. Falls back to adult defaults.
 */
export function medianBoneLengths(
  positions: Float32Array | Float64Array,
  present: ArrayLike<number>,
  frameCount: number,
): Float64Array {
  const per: number[][] = Array.from({ length: JOINT_COUNT }, () => []);
  const stride = Math.max(1, Math.floor(frameCount / 2000)); // a sample is plenty for a median
  for (let f = 0; f < frameCount; f += stride) {
    if (!present[f]) continue;
    const L = boneLengthsOf(positions.subarray(f * JOINT_COUNT * 3, (f + 1) * JOINT_COUNT * 3));
    for (let j = 0; j < JOINT_COUNT; j++) per[j]!.push(L[j]!);
  }
  const out = new Float64Array(JOINT_COUNT);
  for (let j = 0; j < JOINT_COUNT; j++) {
    const v = per[j]!.sort((a, b) => a - b);
    out[j] = v.length ? v[v.length >> 1]! : DEFAULT_BONE_LENGTH[j]!;
  }
  return out;
}
