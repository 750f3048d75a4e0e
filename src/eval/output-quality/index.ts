/*
 * The corrected motion, judged: what the customer sees of every replacement, per frame and over a
 * recording. Pure core (no DOM, no Node). Feed the pipeline's output frames to an OutputRecorder, make an
 * InputTrack of the recording, and judgeOutput (or judgeMotion without the models) gives the report;
 * its `summary` is what `decorum score` prints as "output".
 */
export { inputTrack, OutputRecorder, FROM_INPUT, FROM_SEGMENT } from './tracks.js';
export type { InputTrack, OutputTrack, JudgedFrame } from './tracks.js';
export { jointSteps, jointAccelerations, accelerationAt, percentile } from './steps.js';
export { atSeam, inputMotionQuantiles, seamMeasure } from './seam.js';
export type { SeamMeasure } from './seam.js';
export {
  armPenetration,
  footSlide,
  interpenetration,
  jointLimitFrames,
  partFromSegment,
  segmentDistance,
  FOREARM_RADIUS,
  HAND_RADIUS,
  HEAD_RADIUS,
  PLANTED_STEP,
  TORSO_RADIUS,
} from './body.js';
export type { FootSlide } from './body.js';
export { calmEpisodes, handMotion, CALM_BEFORE_S, CALM_MIN_SPEED } from './calm.js';
export type { CalmEpisode } from './calm.js';
export {
  addedGestureFrames,
  addressingGesture,
  partDistance,
  restPose,
  ADDRESSING_GESTURES,
  GESTURE_FROM_REST,
  SAME_GESTURE,
} from './gesture.js';
export { judgedRecording, outputFlags } from './still-polite.js';
export { judgeMotion, judgeOutput, OUTPUT_MEASURES } from './judge.js';
export type { OutputMeasure, OutputReport, OutputSummary } from './judge.js';
export { outputQualityMarkdown, outputQualityRow } from './card-rows.js';
export type { JudgedRecording, OutputQualityRow } from './card-rows.js';
