import { JOINT_COUNT } from '../core/index.js';
import { type PipelineSettings, validateSettings } from '../pipeline/index.js';

/**
 * How the evaluation's frame-score threshold maps onto the pipeline's settings, in one place.
 * The frame score (frame-score.ts) divides each joint's score by its base threshold:
 * - proposed: the calibrated per-joint thresholds (settings.thresholds, else the model card's);
 * - baseline: 1 (its rules reach 1 at their limits).
 * The pipeline flags a joint when score / (base * scale) >= hysteresisEnter, so the operating threshold
 * on the frame score is hysteresisEnter * thresholdScale (proposed) or hysteresisEnter * baselineThreshold
 * (baseline). This is the raw per-frame decision: the pipeline then adds hysteresis and dwell.
 */
export type EvalMethod = 'proposed' | 'baseline';
export const EVAL_METHODS: readonly EvalMethod[] = ['proposed', 'baseline'];

export function baseThresholds(
  method: EvalMethod,
  settings: PipelineSettings,
  modelThresholds: ArrayLike<number>,
): Float32Array {
  if (method === 'baseline') return new Float32Array(JOINT_COUNT).fill(1);
  return Float32Array.from(settings.thresholds ?? Array.from(modelThresholds));
}

export function operatingThreshold(method: EvalMethod, settings: PipelineSettings): number {
  return settings.hysteresisEnter * (method === 'proposed' ? settings.thresholdScale : settings.baselineThreshold);
}

/**
 * The settings that make `threshold` the method's operating threshold (the ROC pick becoming the
 * pipeline setting). Throws DecorumError when it falls outside the setting's allowed range.
 */
export function withOperatingThreshold(
  method: EvalMethod,
  settings: PipelineSettings,
  threshold: number,
): PipelineSettings {
  const value = threshold / settings.hysteresisEnter;
  return validateSettings(
    { ...settings, [method === 'proposed' ? 'thresholdScale' : 'baselineThreshold']: value },
    'operating threshold',
  );
}
