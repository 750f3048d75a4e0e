import type { Recording } from '../../core/recording/recording.js';
import type { Settings } from '../scoring/settings.js';
import type { TrackChunk } from '../scoring/score-track.js';

/**
 * Messages between the page and the scoring worker. The worker owns the models and the pipeline; the
 * page owns playback. Every scoring job has an id; chunks of an older job are dropped by the page.
 */
export type ToWorker =
  /** Read a file or a fetched sample in the worker (big files never block the page), then score it. */
  | { type: 'open'; request: number; name: string; data: File | Uint8Array; sampleId: string | null; settings: Settings; job: number; from: number }
  /** Score a recording the page already holds (e.g. from a replay link). */
  | { type: 'score'; recording: Recording; settings: Settings; job: number; from: number }
  /** Settings changed: re-score the current recording, the frames from `from` first. */
  | { type: 'rescore'; settings: Settings; job: number; from: number };

export interface ModelInfo {
  segmentNames: string[];
  /** The model card's calibrated per-joint thresholds. */
  thresholds: number[];
}

export type FromWorker =
  | { type: 'models'; info: ModelInfo }
  | { type: 'models-error'; message: string }
  | { type: 'opened'; request: number; recording: Recording; sampleId: string | null; name: string }
  | { type: 'open-error'; request: number; name: string; message: string }
  /** thresholds: what the job's scores are shown against (per joint). */
  | { type: 'job'; job: number; thresholds: Float32Array }
  | { type: 'chunk'; job: number; chunk: TrackChunk }
  | { type: 'done'; job: number }
  | { type: 'error'; job: number; message: string };
