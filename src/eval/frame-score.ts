import { JOINT_COUNT, JOINT_PART, PART_COUNT } from '../core/index.js';
import { flagsItsPart } from '../pipeline/index.js';

/**
 * THE frame score of every evaluation (CLI `eval`, the app's evaluation view, the model card): the
 * largest joint score relative to that joint's calibrated threshold,
 *
 *   frameScore(t) = max_j score_j(t) / threshold_j,
 *
 * so a frame is flagged at operating threshold k when some joint reaches k times its own threshold
 * (k = 1: the thresholds as calibrated). A frame is inappropriate when any body part is, hence the max.
 * The max runs over the joints that can flag their part (flagsItsPart: not the limb roots, which a
 * replacement keeps as the operator's), so an evaluation counts what the pipeline would replace.
 * Frames whose scores are NaN (nobody tracked, or no scores yet) stay NaN and are left out of the metrics.
 */
export function frameScores(jointScores: ArrayLike<number>, thresholds: ArrayLike<number>): Float32Array {
  checkShapes(jointScores, thresholds);
  const n = jointScores.length / JOINT_COUNT;
  const out = new Float32Array(n);
  for (let f = 0; f < n; f++) {
    let best = -Infinity;
    for (let j = 0; j < JOINT_COUNT; j++) {
      if (!flagsItsPart(j)) continue;
      const v = jointScores[f * JOINT_COUNT + j]! / thresholds[j]!;
      if (Number.isNaN(v)) {
        best = NaN;
        break;
      }
      if (v > best) best = v;
    }
    out[f] = best;
  }
  return out;
}

/** The same per body part: frameCount * 6 (PART_NAMES order), max over the part's joints. */
export function partScores(jointScores: ArrayLike<number>, thresholds: ArrayLike<number>): Float32Array {
  checkShapes(jointScores, thresholds);
  const n = jointScores.length / JOINT_COUNT;
  const out = new Float32Array(n * PART_COUNT).fill(-Infinity);
  for (let f = 0; f < n; f++) {
    for (let j = 0; j < JOINT_COUNT; j++) {
      if (!flagsItsPart(j)) continue;
      const k = f * PART_COUNT + JOINT_PART[j]!;
      const v = jointScores[f * JOINT_COUNT + j]! / thresholds[j]!;
      if (Number.isNaN(v) || Number.isNaN(out[k]!)) out[k] = NaN;
      else if (v > out[k]!) out[k] = v;
    }
  }
  return out;
}

function checkShapes(jointScores: ArrayLike<number>, thresholds: ArrayLike<number>): void {
  if (jointScores.length % JOINT_COUNT)
    throw new Error(`frame scores: ${jointScores.length} joint scores is not a multiple of ${JOINT_COUNT}`);
  if (thresholds.length !== JOINT_COUNT)
    throw new Error(`frame scores: ${thresholds.length} thresholds, expected ${JOINT_COUNT}`);
  for (let j = 0; j < JOINT_COUNT; j++) {
    if (!(thresholds[j]! > 0))
      throw new Error(`frame scores: threshold of joint ${j} is ${thresholds[j]}, must be > 0`);
  }
}
