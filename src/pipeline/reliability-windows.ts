import { DecorumError, FEATURE_SIZE, JOINT_COUNT, JOINT_NAMES } from '../core/index.js';
import { checkModelOutput, contactHintsOf, ModelOutputError, type Models } from '../models/index.js';
import type { PreparedFrame } from './input-check.js';
import { MeasuredEvidence } from './measured-evidence.js';
import { ScoreHold } from './score-hold.js';
import { SIDE_SCORED } from './window-masks.js';

/**
 * The autoencoder's side of the pipeline, shared by the live step and batch scoring so both give the
 * same bits: running windows through the model, masking scores to measured joints, and the score hold.
 */

/** A batch's scores: the detector's (raw, before the evidence mask) and the pose as shown, per window. */
export interface WindowScores {
  /** count * 25: the model on the measured flags. */
  scores: Float32Array;
  /** count * 25: the model on the shown flags where a hand's guess moves its channels, else the same. */
  shown: Float32Array;
  /** Per window, the hands (bit 0 left, bit 1 right) whose guess was counted in `shown` (WindowMasks). */
  sides: Uint8Array;
}

/** The shown side of a batch (WindowMasks.window): count * window * 25 flags and each window's sides. */
export interface ShownWindows {
  masks: Uint8Array;
  sides: Uint8Array;
}

/**
 * Runs the autoencoder on the `count` windows at the start of `buf`, and once more on those whose shown
 * flags count a hand's guess (WindowMasks: the pose as the avatar shows it, for ShownGuard). onnxruntime's
 * kernels round a batch of one window differently (by an ulp, now and then) from a batch of two or more,
 * which agree with each other exactly; so a lone window runs as a pair with itself, and live frames,
 * recordings and every batch size give the same bits. buf must have room for two windows.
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
  shownWindows: ShownWindows | null = null,
): Promise<WindowScores> {
  const scores = await runModel(models, buf, mask, count, frameOf);
  const sides = new Uint8Array(count);
  if (shownWindows) sides.set(shownWindows.sides.subarray(0, count));
  const again: number[] = [];
  for (let k = 0; k < count; k++) if (sides[k]) again.push(k);
  if (!again.length) return { scores, shown: scores, sides };
  const per = models.reliability.window * FEATURE_SIZE;
  const perMask = models.reliability.window * JOINT_COUNT;
  const n = again.length;
  const rows = new Float32Array(Math.max(2, n) * per);
  const flags = new Uint8Array(Math.max(2, n) * perMask);
  again.forEach((k, i) => {
    rows.set(buf.subarray(k * per, (k + 1) * per), i * per);
    flags.set(shownWindows!.masks.subarray(k * perMask, (k + 1) * perMask), i * perMask);
  });
  const redone = await runModel(models, rows, flags, n, (i) => frameOf(again[i]!));
  const shown = scores.slice();
  again.forEach((k, i) => shown.set(redone.subarray(i * JOINT_COUNT, (i + 1) * JOINT_COUNT), k * JOINT_COUNT));
  return { scores, shown, sides };
}

async function runModel(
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
 * Masks window k's raw scores to what measured joints support, and marks the frame's parts. Returns what
 * the score hold carries (HELD_WIDTH): the masked scores, then the shown ones, which rate the pose as it
 * would be shown, guesses and all (ShownGuard). A hand's guess counted in the shown scores marks the
 * scores resting on it as the sensor's guess, as a masked score is.
 */
export function useMeasured(
  evidence: MeasuredEvidence,
  p: PreparedFrame,
  batch: WindowScores,
  k: number,
): Float32Array {
  const held = new Float32Array(HELD_WIDTH);
  const scores = batch.scores.slice(k * JOINT_COUNT, (k + 1) * JOINT_COUNT);
  held.set(batch.shown.subarray(k * JOINT_COUNT, (k + 1) * JOINT_COUNT), JOINT_COUNT);
  evidence.push(p.confidence, p.features);
  evidence.mask(scores);
  held.set(scores, 0);
  p.untracked = evidence.untracked.slice();
  p.guessed = evidence.guessed.slice();
  const sides = batch.sides[k]!;
  for (let s = 0; s < 2; s++) if (sides & (1 << s)) for (const j of SIDE_SCORED[s]!) p.guessed[j] = 1;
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
