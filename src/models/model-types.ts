/**
 * The run-time face of the trained models, as the pipeline sees them. src/models implements these with
 * onnxruntime-web sessions over the files in models/; the pipeline depends only on these types.
 * All features are the raw 75-value pose features of src/core/features (normalisation happens inside).
 */
export interface ReliabilityModel {
  /** Frames per window (30 at 30 fps). */
  readonly window: number;
  /**
   * windows: batch * window * 75 raw features, oldest frame first. Returns batch * 25 per-joint scores,
   * higher = less suitable, on the same scale as the calibrated thresholds. measured: batch * window * 25,
   * 1 where the row's joint was measured (the contact channels leave the others out); absent: all measured.
   */
  score(windows: Float32Array, batch: number, measured?: Uint8Array): Promise<Float32Array>;
  /**
   * Calls it can run at once (a pool of workers, src/models/reliability-pool.ts); absent: one. Batch
   * scoring keeps that many in flight; the scores do not depend on it.
   */
  readonly parallelism?: number;
}

export interface SelectorModel {
  /** Number of recent output poses it reads (1 = the paper's R(t-1)). */
  readonly window: number;
  readonly segmentCount: number;
  /** poses: window * 75 raw features of the most recent output poses, oldest first -> K probabilities. */
  probabilities(poses: Float32Array): Promise<Float32Array>;
}

export interface MotionSegment {
  index: number;
  /** e.g. "bow-30-a", "idle-b". */
  name: string;
  /** length * 75 raw features. */
  frames: Float32Array;
  length: number;
  /** Suitable as idle motion when nobody is tracked. */
  idle: boolean;
}

export interface SegmentLibrary {
  segments: MotionSegment[];
  /** Per-channel scale (75) that normalises the L1 distance of eq. 2. */
  channelScale: Float32Array;
}

export interface Thresholds {
  /** Per joint (25), on the ReliabilityModel score scale. */
  joint: Float32Array;
  /**
   * The thresholds apply to each joint's highest score over the last `holdFrames` frames (1 = the score
   * itself; src/pipeline/score-hold.ts). Calibrated together with `joint`.
   */
  holdFrames?: number;
  /**
   * ... and the `lookaheadFrames` frames after it (0 when absent): the pipeline shows a frame that many
   * frames after it came in. Calibrated together with `joint`.
   */
  lookaheadFrames?: number;
}

export interface Models {
  reliability: ReliabilityModel;
  selector: SelectorModel;
  library: SegmentLibrary;
  thresholds: Thresholds;
  /** The parsed models/model-card.json. */
  card: Record<string, unknown>;
}
