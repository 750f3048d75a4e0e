// The public surface of src/scoring: what the rest of the tree imports from it.
export { FLAG_BASELINE, FLAG_GUESS, FLAG_PROPOSED } from './../pipeline/index.js';
export { judgeForPage } from './judge-output.js';
export type { OutputView } from './judge-output.js';
export { ScoreTrack } from './score-track.js';
export type { TrackChunk } from './score-track.js';
