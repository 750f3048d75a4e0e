import { confusion, metrics, type Confusion } from './confusion.js';
import { rocCurve, type Roc } from './roc.js';

/**
 * One evaluation of frame scores against frame labels, as `eval` prints it and the app's evaluation view
 * shows it: both call this, so their numbers cannot drift apart.
 */
export interface EvalSummary extends Confusion {
  recall: number | null;
  precision: number | null;
  accuracy: number | null;
  auc: number | null;
  /** Operating threshold on the frame score (see frame-score.ts): flagged when score >= threshold. */
  threshold: number;
  /** Frames counted (scored ones). */
  frames: number;
  /** Frames left out because the method gave no score (nobody tracked, or before the first window). */
  skipped: number;
}

export function evaluateScores(
  scores: ArrayLike<number>,
  truth: ArrayLike<number>,
  threshold: number,
): { summary: EvalSummary; roc: Roc } {
  if (scores.length !== truth.length)
    throw new Error(`evaluateScores: ${scores.length} scores but ${truth.length} labels`);
  const predicted = new Uint8Array(scores.length);
  const scored = new Uint8Array(scores.length);
  for (let i = 0; i < scores.length; i++) {
    scored[i] = Number.isNaN(scores[i]!) ? 0 : 1;
    predicted[i] = scores[i]! >= threshold ? 1 : 0;
  }
  const c = confusion(predicted, truth, scored);
  const m = metrics(c);
  const roc = rocCurve(scores, truth);
  const frames = c.tp + c.fp + c.tn + c.fn;
  return {
    summary: {
      tp: c.tp,
      fp: c.fp,
      tn: c.tn,
      fn: c.fn,
      recall: m.recall,
      precision: m.precision,
      accuracy: m.accuracy,
      auc: roc.auc,
      threshold,
      frames,
      skipped: scores.length - frames,
    },
    roc,
  };
}
