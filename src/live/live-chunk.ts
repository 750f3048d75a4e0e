import { FEATURE_SIZE, JOINT_COUNT, PART_COUNT } from '../core/skeleton/joints.js';
import type { FrameOutput } from '../pipeline/pipeline.js';
import type { TrackChunk } from '../app/scoring/score-track.js';
import type { LiveTick } from './resampler.js';

/**
 * Frames of the live view, worker -> page: the pipeline's outputs in ScoreTrack's flat layout (so they
 * land in the same track the panel reads for recordings) plus the input skeleton the pipeline saw (the
 * ghost, the live recording) and when its camera frame was taken (latency). Never any image data.
 */
export interface LiveChunk extends TrackChunk {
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
}

export class LiveChunkBuilder {
  private c: LiveChunk;
  count = 0;

  constructor(private readonly capacity: number) {
    this.c = alloc(capacity);
  }

  get full(): boolean {
    return this.count >= this.capacity;
  }

  /**
   * One resampled tick (its times in seconds on the page clock) and its pipeline output; `camera` false
   * for ticks made without a camera frame (no source time).
   */
  add(tick: LiveTick, o: FrameOutput, camera = true): void {
    if (this.full) throw new RangeError('chunk is full');
    const k = this.count++;
    const c = this.c;
    if (k === 0) c.start = o.i;
    c.scores.set(o.scores, k * JOINT_COUNT);
    c.baselineScores.set(o.baselineScores, k * JOINT_COUNT);
    c.jointFlags.set(o.jointFlags, k * JOINT_COUNT);
    c.partFlags.set(o.partFlags, k * PART_COUNT);
    c.present[k] = o.present ? 1 : 0;
    c.idle[k] = o.idle ? 1 : 0;
    c.segment[k] = o.segment ? o.segment.index : -1;
    c.tau[k] = o.segment ? o.segment.tau : 0;
    c.features.set(o.features, k * FEATURE_SIZE);
    c.rootPos[k * 3] = o.root.position[0];
    c.rootPos[k * 3 + 1] = o.root.position[1];
    c.rootPos[k * 3 + 2] = o.root.position[2];
    c.heading[k] = o.root.heading;
    if (tick.positions) {
      c.inputPositions.set(tick.positions, k * FEATURE_SIZE);
      c.inputConfidence.set(tick.confidence ?? new Float32Array(JOINT_COUNT).fill(1), k * JOINT_COUNT);
      c.inputPresent[k] = 1;
    } else {
      c.inputPositions.fill(0, k * FEATURE_SIZE, (k + 1) * FEATURE_SIZE);
      c.inputConfidence.fill(0, k * JOINT_COUNT, (k + 1) * JOINT_COUNT);
      c.inputPresent[k] = 0;
    }
    c.sourceTime[k] = camera ? tick.sourceTime * 1000 : Number.NaN;
    c.tickTime[k] = tick.time * 1000;
  }

  /** The frames added so far (trimmed copies, safe to transfer) and their buffers; starts a new chunk. */
  take(): { chunk: LiveChunk; transfer: ArrayBuffer[] } {
    const n = this.count;
    const c = this.c;
    const chunk: LiveChunk = {
      start: c.start, count: n,
      scores: c.scores.slice(0, n * JOINT_COUNT), baselineScores: c.baselineScores.slice(0, n * JOINT_COUNT),
      present: c.present.slice(0, n), jointFlags: c.jointFlags.slice(0, n * JOINT_COUNT),
      partFlags: c.partFlags.slice(0, n * PART_COUNT), segment: c.segment.slice(0, n), tau: c.tau.slice(0, n),
      idle: c.idle.slice(0, n), features: c.features.slice(0, n * FEATURE_SIZE), rootPos: c.rootPos.slice(0, n * 3),
      heading: c.heading.slice(0, n),
      inputPositions: c.inputPositions.slice(0, n * FEATURE_SIZE), inputConfidence: c.inputConfidence.slice(0, n * JOINT_COUNT),
      inputPresent: c.inputPresent.slice(0, n), sourceTime: c.sourceTime.slice(0, n), tickTime: c.tickTime.slice(0, n),
    };
    this.count = 0;
    const transfer = [
      chunk.scores, chunk.baselineScores, chunk.present, chunk.jointFlags, chunk.partFlags, chunk.segment, chunk.tau,
      chunk.idle, chunk.features, chunk.rootPos, chunk.heading, chunk.inputPositions, chunk.inputConfidence,
      chunk.inputPresent, chunk.sourceTime, chunk.tickTime,
    ].map((a) => a.buffer as ArrayBuffer);
    return { chunk, transfer };
  }
}

function alloc(n: number): LiveChunk {
  return {
    start: 0, count: 0,
    scores: new Float32Array(n * JOINT_COUNT), baselineScores: new Float32Array(n * JOINT_COUNT),
    present: new Uint8Array(n), jointFlags: new Uint8Array(n * JOINT_COUNT), partFlags: new Uint8Array(n * PART_COUNT),
    segment: new Int16Array(n), tau: new Int32Array(n), idle: new Uint8Array(n),
    features: new Float32Array(n * FEATURE_SIZE), rootPos: new Float32Array(n * 3), heading: new Float32Array(n),
    inputPositions: new Float32Array(n * FEATURE_SIZE), inputConfidence: new Float32Array(n * JOINT_COUNT),
    inputPresent: new Uint8Array(n), sourceTime: new Float64Array(n), tickTime: new Float64Array(n),
  };
}
