import { DecorumError, JOINT_COUNT, PART_COUNT } from '../core/index.js';
import { frameMask, type LabelFile } from '../labels/index.js';
import type { Models } from '../models/index.js';
import { type PipelineSettings, type ScoreOptions, scoreRecording } from '../pipeline/index.js';
import { evaluateScores, type EvalSummary } from './evaluate.js';
import { frameScores } from './frame-score.js';
import { baseThresholds, operatingThreshold, type EvalMethod } from './operating-point.js';
import type { Roc } from './roc.js';

/**
 * Evaluation of a recording against labels, shared by the CLI's `eval` and the app's evaluation view so
 * both give the same numbers: the pipeline scores the recording once (both methods' joint scores come
 * out of every frame), then each method's frame scores are compared with the labels.
 */
export interface RecordingScores {
  frameCount: number;
  /** 1 where a body was tracked (the pipeline's `present`); other frames are left out of the metrics. */
  present: Uint8Array;
  /** frameCount * 25 joint scores per method; NaN where nobody was tracked. */
  proposed: Float32Array;
  baseline: Float32Array;
  /** frameCount * 6: the parts the pipeline replaced (after hysteresis and dwell) with settings.method. */
  partFlags: Uint8Array;
  /** The model card's calibrated per-joint thresholds. */
  modelThresholds: Float32Array;
}

export async function scoreForEvaluation(
  recording: Parameters<typeof scoreRecording>[0],
  models: Models,
  settings: PipelineSettings,
  options: ScoreOptions = {},
): Promise<RecordingScores> {
  const n = recording.frameCount;
  const out: RecordingScores = {
    frameCount: n,
    present: new Uint8Array(n),
    proposed: new Float32Array(n * JOINT_COUNT).fill(NaN),
    baseline: new Float32Array(n * JOINT_COUNT).fill(NaN),
    partFlags: new Uint8Array(n * PART_COUNT),
    modelThresholds: Float32Array.from(models.thresholds.joint),
  };
  await scoreRecording(
    recording,
    models,
    settings,
    (f) => {
      out.partFlags.set(f.partFlags, f.i * PART_COUNT);
      if (!f.present) return;
      out.present[f.i] = 1;
      out.proposed.set(f.scores, f.i * JOINT_COUNT);
      out.baseline.set(f.baselineScores, f.i * JOINT_COUNT);
    },
    options,
  );
  return out;
}

export interface MethodEvaluation {
  method: EvalMethod;
  summary: EvalSummary;
  roc: Roc;
  /** Per-frame scores (frame-score.ts), NaN where not scored. */
  frameScores: Float32Array;
}

/**
 * One method against the labels (a frame is inappropriate when any segment, any part, covers it).
 * `threshold` defaults to the operating threshold the settings give (operating-point.ts).
 */
export function evaluateMethod(
  scores: RecordingScores,
  labels: LabelFile,
  method: EvalMethod,
  settings: PipelineSettings,
  threshold = operatingThreshold(method, settings),
  labelsName = 'labels',
): MethodEvaluation {
  if (labels.frameCount !== scores.frameCount) {
    throw new DecorumError(
      `the labels are for ${labels.frameCount} frames but the recording has ${scores.frameCount}`,
      { file: labelsName, field: 'frameCount' },
    );
  }
  const joint = method === 'proposed' ? scores.proposed : scores.baseline;
  const fs = frameScores(joint, baseThresholds(method, settings, scores.modelThresholds));
  const { summary, roc } = evaluateScores(fs, frameMask(labels), threshold);
  return { method, summary, roc, frameScores: fs };
}

/** Frames where the pipeline replaced any part, as a 0/1 mask (the avatar's actual behaviour). */
export function replacedMask(scores: RecordingScores): Uint8Array {
  const m = new Uint8Array(scores.frameCount);
  for (let f = 0; f < scores.frameCount; f++) {
    for (let q = 0; q < PART_COUNT; q++) if (scores.partFlags[f * PART_COUNT + q]) m[f] = 1;
  }
  return m;
}
