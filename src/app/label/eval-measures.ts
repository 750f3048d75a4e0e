import { JOINT_COUNT, type PartName } from '../../core/index.js';
import {
  cohensKappa,
  type Disagreement,
  disagreements,
  EVAL_METHODS,
  type EvalMethod,
  evaluateMethod,
  type Kappa,
  type MethodEvaluation,
  operatingThreshold,
  partKappas,
  pickThreshold,
  type RecordingScores,
  type Roc,
} from '../../eval/index.js';
import { frameMask, type LabelFile, partMask } from '../../labels/index.js';
import type { PipelineSettings } from '../../pipeline/index.js';
import type { ScoreTrack } from '../../scoring/index.js';

/**
 * What the evaluation view measures (eval-view.ts shows it): both methods' frame scores against the
 * labels, as `eval` computes them (src/eval/recording-eval.ts, the same code), the threshold a target
 * picks on a ROC curve, and two annotators' agreement. No DOM, so it is unit-tested in Node.
 */
export type PickMode = 'recall' | 'precision' | 'youden';

export type EvalResults = Partial<Record<EvalMethod, MethodEvaluation>>;

/** A threshold picked on the curve per method; null: the settings' operating threshold. */
export type PickedThresholds = Record<EvalMethod, number | null>;

/** The track's scores as `eval` reads them: the pipeline's outputs (scoreRecording), NaN where nobody was tracked. */
export function trackScores(
  track: Pick<ScoreTrack, 'frameCount' | 'present' | 'scores' | 'baselineScores' | 'partFlags'>,
  modelThresholds: Float32Array,
): RecordingScores {
  const n = track.frameCount;
  const scores: RecordingScores = {
    frameCount: n,
    present: track.present.slice(),
    proposed: track.scores.slice(),
    baseline: track.baselineScores.slice(),
    partFlags: track.partFlags.slice(),
    modelThresholds,
  };
  for (let f = 0; f < n; f++) {
    if (scores.present[f]) continue;
    scores.proposed.fill(NaN, f * JOINT_COUNT, (f + 1) * JOINT_COUNT);
    scores.baseline.fill(NaN, f * JOINT_COUNT, (f + 1) * JOINT_COUNT);
  }
  return scores;
}

/** Both methods, each at the threshold picked for it, else at the settings' operating threshold. */
export function evaluateBoth(
  scores: RecordingScores,
  labels: LabelFile,
  settings: PipelineSettings,
  picked: PickedThresholds,
): EvalResults {
  const out: EvalResults = {};
  for (const m of EVAL_METHODS)
    out[m] = evaluateMethod(scores, labels, m, settings, picked[m] ?? operatingThreshold(m, settings));
  return out;
}

/**
 * The threshold a target picks on a method's curve: the first reaching the recall, the most recall at the
 * precision, or Youden's J. 'range' when a recall or precision target is outside [0, 1] (or not a number),
 * 'none' when no point reaches it.
 */
export function thresholdFor(
  roc: Roc,
  mode: PickMode,
  target: number,
): { threshold: number } | { error: 'range' | 'none' } {
  if (mode !== 'youden' && !(target >= 0 && target <= 1)) return { error: 'range' };
  const p = pickThreshold(
    roc,
    mode === 'recall' ? { recall: target } : mode === 'precision' ? { precision: target } : { youden: true },
  );
  return p ? { threshold: p.threshold } : { error: 'none' };
}

export interface Agreement {
  /** Over all frames, and per part. */
  all: Kappa;
  parts: Record<PartName, Kappa>;
  /** Where only one of the two marked the frames ('a' = mine). */
  ranges: Disagreement[];
  /** The frames in those ranges. */
  frames: number;
}

/** Your labels against another annotator's; null when there is nothing to compare (or they are of another length). */
export function agreementOf(mine: LabelFile | null, other: LabelFile | null): Agreement | null {
  if (!mine || !other || other.frameCount !== mine.frameCount) return null;
  const a = frameMask(mine);
  const b = frameMask(other);
  const ranges = disagreements(a, b);
  return {
    all: cohensKappa(a, b),
    parts: partKappas(partMask(mine), partMask(other)),
    ranges,
    frames: ranges.reduce((s, r) => s + r.end - r.start, 0),
  };
}
