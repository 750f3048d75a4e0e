// The public surface of src/pipeline: what the rest of the tree imports from it.
export {
  ADDRESSING_GESTURES,
  addressingGesture,
  carriesGesture,
  GESTURE_FROM_REST,
  makesGesture,
  partDistance,
  restPose,
  SAME_GESTURE,
} from './addressing.js';
export { BASELINE_RULES, BaselineScorer } from './baseline.js';
export { firstTrackedRoot, scoreRecording } from './batch-scoring.js';
export type { ScoreOptions } from './batch-scoring.js';
export { FrameChunkBuilder } from './chunk.js';
export type { FrameChunk } from './chunk.js';
export { BLEND_MIN_SPEED, LIMB_ROOTS, segmentStepAsShown } from './compose.js';
export { composeRecording } from './composed.js';
export { FLAG_BASELINE, FLAG_GUESS, FLAG_METHODS, FLAG_PROPOSED, flagsItsPart, methodsOf } from './flags.js';
export { PLANTED_STEP } from './foot-lock.js';
export { FOOT_LEGS } from './leg-ik.js';
export { LIVE_BLEND } from './live-blend.js';
export { createPipeline } from './live-pipeline.js';
export { calibrateThresholds, DEFAULT_CALIBRATION_RATE, MIN_CALIBRATION_FRAMES } from './operator-calibration.js';
export type { CalibrationResult } from './operator-calibration.js';
export type { FrameOutput, Pipeline, PipelineInput, StepResult } from './pipeline-types.js';
export {
  DEFAULT_SETTINGS,
  effectiveThresholds,
  METHODS,
  parseSettings,
  serializeSettings,
  validateSettings,
} from './settings.js';
export type { Method, PipelineSettings } from './settings.js';
