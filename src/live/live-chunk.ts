import { FEATURE_SIZE, JOINT_COUNT } from '../core/index.js';
import { type FrameChunk, FrameChunkBuilder, type FrameOutput } from '../pipeline/index.js';
import { STAMP_COUNT } from './frame-stamps.js';
import type { LiveTick } from './resampler.js';

/**
 * Frames of the live view, worker -> page: the pipeline's outputs as the pure core's FrameChunk (the
 * layout the scoring worker posts, so they land in the same ScoreTrack the panel reads for recordings)
 * plus the input skeleton the pipeline saw (the ghost, the live recording) and when its camera frame
 * was taken (latency). Never any image data.
 */
export interface LiveChunk extends FrameChunk {
  /** Input positions, count * 75 (zeros without a body). */
  inputPositions: Float32Array;
  /** Input confidence, count * 25. */
  inputConfidence: Float32Array;
  /** 1 where the input had a body. */
  inputPresent: Uint8Array;
  /** Page-clock time (ms) of the newest camera frame behind each frame; NaN for frames without a camera. */
  sourceTime: Float64Array;
  /** Page-clock time (ms) of each 30 fps tick: where the frame sits on the live timeline. */
  tickTime: Float64Array;
  /** count * STAMP_COUNT: when each frame passed each stage (frame-stamps.ts), page ms; NaN unknown. */
  stamps: Float64Array;
}

export class LiveChunkBuilder {
  private readonly frames: FrameChunkBuilder;
  private readonly inputPositions: Float32Array;
  private readonly inputConfidence: Float32Array;
  private readonly inputPresent: Uint8Array;
  private readonly sourceTime: Float64Array;
  private readonly tickTime: Float64Array;
  private readonly stamps: Float64Array;

  constructor(readonly capacity: number) {
    this.frames = new FrameChunkBuilder(capacity);
    this.inputPositions = new Float32Array(capacity * FEATURE_SIZE);
    this.inputConfidence = new Float32Array(capacity * JOINT_COUNT);
    this.inputPresent = new Uint8Array(capacity);
    this.sourceTime = new Float64Array(capacity);
    this.tickTime = new Float64Array(capacity);
    this.stamps = new Float64Array(capacity * STAMP_COUNT);
  }

  get count(): number {
    return this.frames.count;
  }

  get full(): boolean {
    return this.frames.full;
  }

  /**
   * One resampled tick (its times in seconds on the page clock) and its pipeline output; `camera` false
   * for ticks made without a camera frame (no source time); `stamps` its row of frame-stamps.ts (none:
   * all unknown).
   */
  add(tick: LiveTick, o: FrameOutput, camera = true, stamps?: ArrayLike<number>): void {
    const k = this.frames.count;
    this.frames.add(o);
    if (tick.positions) {
      this.inputPositions.set(tick.positions, k * FEATURE_SIZE);
      if (tick.confidence) this.inputConfidence.set(tick.confidence, k * JOINT_COUNT);
      else this.inputConfidence.fill(1, k * JOINT_COUNT, (k + 1) * JOINT_COUNT);
      this.inputPresent[k] = 1;
    } else {
      this.inputPositions.fill(0, k * FEATURE_SIZE, (k + 1) * FEATURE_SIZE);
      this.inputConfidence.fill(0, k * JOINT_COUNT, (k + 1) * JOINT_COUNT);
      this.inputPresent[k] = 0;
    }
    this.sourceTime[k] = camera ? tick.sourceTime * 1000 : Number.NaN;
    this.tickTime[k] = tick.time * 1000;
    for (let j = 0; j < STAMP_COUNT; j++) this.stamps[k * STAMP_COUNT + j] = stamps?.[j] ?? Number.NaN;
  }

  /** The frames added so far (trimmed copies, safe to transfer) and their buffers; starts a new chunk. */
  take(): { chunk: LiveChunk; transfer: ArrayBuffer[] } {
    const { chunk: frames, transfer } = this.frames.take();
    const n = frames.count;
    const chunk: LiveChunk = {
      ...frames,
      inputPositions: this.inputPositions.slice(0, n * FEATURE_SIZE),
      inputConfidence: this.inputConfidence.slice(0, n * JOINT_COUNT),
      inputPresent: this.inputPresent.slice(0, n),
      sourceTime: this.sourceTime.slice(0, n),
      tickTime: this.tickTime.slice(0, n),
      stamps: this.stamps.slice(0, n * STAMP_COUNT),
    };
    for (const a of [
      chunk.inputPositions,
      chunk.inputConfidence,
      chunk.inputPresent,
      chunk.sourceTime,
      chunk.tickTime,
      chunk.stamps,
    ])
      transfer.push(a.buffer as ArrayBuffer);
    return { chunk, transfer };
  }
}
