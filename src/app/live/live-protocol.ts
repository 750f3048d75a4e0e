import type { ModelInfo as LiveModelInfo } from '../../models/index.js';
import type { PipelineSettings } from '../../pipeline/index.js';
import type { LiveChunk } from '../../live/index.js';

/**
 * Messages between the page and the live worker. The worker owns pose estimation (MediaPipe), the
 * 30 fps resampler and the pipeline; the page owns the camera and the display. Camera frames reach the
 * worker one of two ways, and in both a frame that comes while the last one is still being estimated
 * is dropped, never queued:
 * - 'stream' (Chromium): the track's frames as a ReadableStream of VideoFrames (MediaStreamTrackProcessor
 *   with a one-frame buffer), read in the worker, so the page's render loop is not involved at all;
 * - 'frame' (elsewhere): the page copies a frame into an ImageBitmap from a hidden video element and
 *   sends the next only after the worker answered for the last.
 * Without camera frames the worker keeps ticking by itself (nobody tracked: idle motion) while visible.
 */
export type Delegate = 'GPU' | 'CPU';

export interface LiveInit {
  type: 'init';
  /** Absolute URLs on the app's own origin. */
  modelsUrl: string;
  wasmUrl: string;
  poseModelUrl: string;
  delegate: Delegate;
  settings: PipelineSettings;
  /** Frames the scores look ahead (the display delay), at most the model's; absent: the model's. */
  lookahead?: number;
  /** The page's performance.timeOrigin: every time the worker posts is on the page's clock. */
  pageTimeOrigin: number;
}

export type ToLive =
  | LiveInit
  /** A camera frame: the image (transferred, closed by the worker) and its capture time on the page clock, ms. */
  | { type: 'frame'; image: ImageBitmap; time: number }
  /** A new camera track's frames (transferred); `fps` is what the track says it delivers. */
  | { type: 'stream'; readable: ReadableStream<VideoFrame>; session: number; fps: number }
  /** The track of that session is gone (unplugged, stopped). */
  | { type: 'stream-end'; session: number }
  /** The page is hidden: no idle ticks (nothing is shown), until visible again. */
  | { type: 'visible'; visible: boolean }
  | { type: 'settings'; settings: PipelineSettings }
  /** Start over: a new camera session (the pipeline forgets the performer, the resampler its clock). */
  | { type: 'reset' };

export type { LiveModelInfo };

export type FromLive =
  | { type: 'models'; info: LiveModelInfo }
  | { type: 'pose-ready'; delegate: Delegate }
  /** `part`: what failed. 'pose' and 'models' are fatal for the live view; 'frame' is one bad frame. */
  | { type: 'error'; part: 'pose' | 'models' | 'frame' | 'pipeline'; message: string }
  /**
   * The 30 fps frames one camera frame or idle tick released (maybe none). For a camera frame `camera`
   * is true, detectMs is how long pose estimation took and `person` whether it found one; stepMs is the
   * pipeline's time per 30 fps frame in this batch; delayFrames is how many frames its lookahead holds
   * each frame back (a fixed delay, not lateness). Counters
   * since the start: camera frames read and dropped by the worker, requests it refused (same-origin).
   */
  | {
      type: 'frames';
      chunk: LiveChunk;
      camera: boolean;
      detectMs: number;
      stepMs: number;
      person: boolean;
      delayFrames: number;
      cameraFrames: number;
      droppedFrames: number;
      blocked: number;
    };
