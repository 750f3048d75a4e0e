import type { ModelInfo } from '../../models/index.js';
import type { Recording } from '../../core/index.js';
import type { Settings } from '../scoring/app-settings.js';
import type { OutputView, TrackChunk } from '../../scoring/index.js';

/**
 * Messages between the page and the scoring worker. The worker owns the models and the pipeline; the
 * page owns playback. Every scoring job has an id; chunks of an older job are dropped by the page.
 */
export type ToWorker =
  /** Where the model files are (an absolute URL on the app's origin); loads them once. */
  | { type: 'init'; modelsUrl: string }
  /**
   * Read a file, or fetch a sample from the app's origin, in the worker (big files never block the
   * page), then score it as job `job`. On failure the current recording and its job carry on.
   */
  | {
      type: 'open';
      request: number;
      name: string;
      data: File | { url: string };
      sampleId: string | null;
      settings: Settings;
      job: number;
      from: number;
    }
  /** Score a recording the page already holds (e.g. from a replay link). */
  | { type: 'score'; recording: Recording; settings: Settings; job: number; from: number }
  /**
   * Settings changed: re-score the current recording (model scores are cached, so this is quick).
   * `from` (the playhead) gets a provisional preview first when it is far in.
   */
  | { type: 'rescore'; settings: Settings; job: number; from: number };

export type { ModelInfo };

export type FromWorker =
  | { type: 'models'; info: ModelInfo }
  | { type: 'models-error'; message: string }
  | { type: 'opened'; request: number; recording: Recording; sampleId: string | null; name: string }
  | { type: 'open-error'; request: number; name: string; message: string }
  /** The file was read, but a newer open or score came meanwhile: it is dropped, the newer one stays. */
  | { type: 'open-superseded'; request: number }
  /** provisional: from the preview around the playhead; the job's full pass overwrites it. */
  | { type: 'chunk'; job: number; chunk: TrackChunk; provisional: boolean }
  | { type: 'done'; job: number }
  /** The job's output, judged (src/eval/output-quality); comes after 'done', or never if a newer job came. */
  | { type: 'output'; job: number; view: OutputView }
  | { type: 'error'; job: number; message: string };
