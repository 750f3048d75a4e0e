// The public surface of src/training: the dataset plan and the features the Python side trains on. Its
// entry points are the Node scripts in node/ (export-dataset.ts, evaluate-models.ts).
export {
  APPROPRIATE_SCENARIOS,
  BEHAVIOUR_KINDS,
  IDLE_SCENARIOS,
  INAPPROPRIATE_SCENARIOS,
  loadItem,
  mirrorRecording,
  mirrorResult,
  planDataset,
  REAL_VIEWS,
  SPLITS,
} from './dataset-plan.js';
export type { DatasetItem, LoadedItem } from './dataset-plan.js';
export { LABANOTATION_SPLIT } from './labanotation.js';
export type { ReadRealRecording, Split } from './labanotation.js';
export { renderModelCard } from './model-card-md.js';
export { featuresOfPositions, recordingFeatures } from './recording-features.js';
export type { FeatureRows } from './recording-features.js';
export { scoreRows } from './score-recording.js';
export { liftHips } from './skeleton-variety.js';
