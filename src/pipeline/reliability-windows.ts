import { DecorumError, FEATURE_SIZE, JOINT_COUNT, JOINT_NAMES } from '../core/index.js';
import { checkModelOutput, contactHintsOf, ModelOutputError, type Models } from '../models/index.js';
import type { PreparedFrame } from './input-check.js';
import { MeasuredEvidence } from './measured-evidence.js';
import { ScoreHold } from './score-hold.js';

/**
 * The autoencoder's side of the pipeline, shared by the live step and batch scoring so both give the
 * same bits: running windows through the model, masking scores to measured joints, and the score hold.
 */

/**
 * Runs the autoencoder on the `count` windows at the start of `buf`. onnxruntime's kernels round a batch
 * of one window differently (by an ulp, now and then) from a batch of two or more, which agree with each
 * other exactly; so a lone window runs as a pair with itself, and live frames, recordings and every batch
 * size give the same bits. buf must have room for two windows.
 *
 * Every score must be a finite number, whatever model gave it: a NaN or infinite score (or the wrong
 * number of them) throws DecorumError naming the frame of its window (`frameOf(window)`), never a score.
 */
export async function scoreWindows(
  models: Models,
  buf: Float32Array,
  mask: Uint8Array,
  count: number,
  frameOf: (window: number) => number,
): Promise<Float32Array> {
  const per = models.reliability.window * FEATURE_SIZE;
  const perMask = models.reliability.window * JOINT_COUNT;
  try {
    let scores: Float32Array;
    if (count === 1) {
      buf.copyWithin(per, 0, per);
      mask.copyWithin(perMask, 0, perMask);
      const pair = await models.reliability.score(buf.subarray(0, 2 * per), 2, mask.subarray(0, 2 * perMask));
      checkModelOutput(pair, 2, JOINT_COUNT, 'reliability', 'scores', 0, (j) => `joint ${JOINT_NAMES[j]}`);
      scores = pair.subarray(0, JOINT_COUNT);
    } else {
      scores = await models.reliability.score(buf.subarray(0, count * per), count, mask.subarray(0, count * perMask));
      checkModelOutput(scores, count, JOINT_COUNT, 'reliability', 'scores', 0, (j) => `joint ${JOINT_NAMES[j]}`);
    }
    return scores;
  } catch (e) {
    if (!(e instanceof ModelOutputError)) throw e;
    throw new DecorumError(`${e.detail}, so the frame cannot be scored`, {
      frame: frameOf(Math.min(e.window, count - 1)),
      field: e.output,
    });
  }
}

/** The measured-evidence mask of the model card (its contact channels and score windows). */
export function evidenceFor(models: Models): MeasuredEvidence {
  const rel = (models.card.reliability ?? {}) as { scoreFrames?: unknown; proximityFrames?: unknown };
  const frames = (v: unknown, d: number): number => (typeof v === 'number' && Number.isInteger(v) && v >= 1 ? v : d);
  const e = new MeasuredEvidence(
    contactHintsOf(models.card),
    frames(rel.scoreFrames, 10),
    frames(rel.proximityFrames, 5),
  );
  e.reset();
  return e;
}

/** Scores per frame in the hold: the detector's (masked), then the pose as shown (raw). */
export const HELD_WIDTH = 2 * JOINT_COUNT;

/**
 * Masks a tracked frame's raw scores (in place) to what measured joints support, and marks its parts.
 * Returns what the score hold carries (HELD_WIDTH): the masked scores, then the raw ones, which rate the
 * pose as it would be shown, guesses and all (ShownGuard).
 */
export function useMeasured(evidence: MeasuredEvidence, p: PreparedFrame, scores: Float32Array): Float32Array {
  const held = new Float32Array(HELD_WIDTH);
  held.set(scores, JOINT_COUNT);
  evidence.push(p.confidence, p.features);
  evidence.mask(scores);
  held.set(scores, 0);
  p.untracked = evidence.untracked.slice();
  p.guessed = evidence.guessed.slice();
  return held;
}

/** The score hold of the model card, looking `lookahead` frames ahead (default: as calibrated). */
export function scoreHoldFor(models: Models, lookahead: number | undefined): ScoreHold<PreparedFrame> {
  const calibrated = models.thresholds.lookaheadFrames ?? 0;
  const ahead = lookahead ?? calibrated;
  if (!Number.isInteger(ahead) || ahead < 0 || ahead > calibrated) {
    throw new DecorumError(
      `must be a whole number of frames from 0 to ${calibrated} (the model's calibrated lookahead)`,
      { field: 'lookahead' },
    );
  }
  return new ScoreHold<PreparedFrame>(models.thresholds.holdFrames ?? 1, ahead, HELD_WIDTH);
}
