// The public surface of src/io: what the rest of the tree imports from it.
export { writeAzureJson } from './azure-json-writer.js';
export type { AzureWriteOptions } from './azure-json-writer.js';
export { applyReaderDefinition } from './build-recording.js';
export { GrowableFloat32 } from './growable.js';
export { readKinectReaderCsvText } from './kinectreader-csv.js';
export { mapPoseLandmarks } from './mediapipe-landmarks.js';
export type { MappedPose } from './mediapipe-landmarks.js';
export { readRecording } from './read-recording.js';
export { asSource, isSourceView, SOURCE_VIEWS } from './source-views/index.js';
export type { SourceView, SourceViewOptions } from './source-views/index.js';
export { summarizeRecording } from './summary.js';
export { writerFor, WRITERS } from './write-recording.js';
