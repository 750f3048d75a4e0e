import { FEATURE_SIZE, JOINT_COUNT, PART_COUNT, PART_NAMES } from '../core/index.js';
import type { FrameOutput } from './pipeline-types.js';

/**
 * Consecutive pipeline outputs as flat typed arrays: what a worker posts to the page, and what the
 * page's ScoreTrack copies in place (objects per frame would be megabytes of garbage for a 10-minute
 * recording). Frame k of a chunk is frame start + k. Used by the scoring worker (recordings) and the
 * live worker (which adds its input skeleton, src/live/live-chunk.ts).
 */
export interface FrameChunk {
  start: number;
  count: number;
  /** count * 25, proposed (autoencoder). */
  scores: Float32Array;
  /** count * 25, baseline (rules). */
  baselineScores: Float32Array;
  /** count. */
  present: Uint8Array;
  /** count * 25, FLAG_PROPOSED | FLAG_BASELINE. */
  jointFlags: Uint8Array;
  /** count * 6. */
  partFlags: Uint8Array;
  /** count * 6, 1 where the part was untracked (only inferred or placed joints; FrameOutput.untrackedParts). */
  untracked: Uint8Array;
  /** count, segment index or -1 for none. */
  segment: Int16Array;
  /** count. */
  tau: Int32Array;
  /** count. */
  idle: Uint8Array;
  /** count * 75, the output pose. */
  features: Float32Array;
  /** count * 3. */
  rootPos: Float32Array;
  /** count. */
  heading: Float32Array;
}

/** The buffers of a chunk's arrays, for postMessage's transfer list. */
export function chunkBuffers(c: FrameChunk): ArrayBuffer[] {
  return [
    c.scores,
    c.baselineScores,
    c.present,
    c.jointFlags,
    c.partFlags,
    c.untracked,
    c.segment,
    c.tau,
    c.idle,
    c.features,
    c.rootPos,
    c.heading,
  ].map((a) => a.buffer as ArrayBuffer);
}

function allocChunk(n: number): FrameChunk {
  return {
    start: 0,
    count: 0,
    scores: new Float32Array(n * JOINT_COUNT),
    baselineScores: new Float32Array(n * JOINT_COUNT),
    present: new Uint8Array(n),
    jointFlags: new Uint8Array(n * JOINT_COUNT),
    partFlags: new Uint8Array(n * PART_COUNT),
    untracked: new Uint8Array(n * PART_COUNT),
    segment: new Int16Array(n).fill(-1),
    tau: new Int32Array(n),
    idle: new Uint8Array(n),
    features: new Float32Array(n * FEATURE_SIZE),
    rootPos: new Float32Array(n * 3),
    heading: new Float32Array(n),
  };
}

/**
 * Packs FrameOutputs into FrameChunks of at most `capacity` frames. The frames of one chunk must be
 * consecutive: the first one added sets its start. take() hands out trimmed copies (safe to transfer)
 * and starts the next chunk in the same scratch arrays.
 */
export class FrameChunkBuilder {
  private readonly c: FrameChunk;
  count = 0;

  constructor(readonly capacity: number) {
    if (!(Number.isInteger(capacity) && capacity >= 1)) throw new RangeError('capacity must be a positive integer');
    this.c = allocChunk(capacity);
  }

  get full(): boolean {
    return this.count >= this.capacity;
  }

  /** One output; `frame` is where it goes (default: its pipeline frame index). */
  add(o: FrameOutput, frame = o.i): void {
    if (this.full) throw new RangeError('chunk is full');
    const k = this.count++;
    const c = this.c;
    if (k === 0) c.start = frame;
    c.scores.set(o.scores, k * JOINT_COUNT);
    c.baselineScores.set(o.baselineScores, k * JOINT_COUNT);
    c.jointFlags.set(o.jointFlags, k * JOINT_COUNT);
    c.partFlags.set(o.partFlags, k * PART_COUNT);
    c.untracked.fill(0, k * PART_COUNT, (k + 1) * PART_COUNT);
    for (const part of o.untrackedParts) c.untracked[k * PART_COUNT + PART_NAMES.indexOf(part)] = 1;
    c.present[k] = o.present ? 1 : 0;
    c.idle[k] = o.idle ? 1 : 0;
    c.segment[k] = o.segment ? o.segment.index : -1;
    c.tau[k] = o.segment ? o.segment.tau : 0;
    c.features.set(o.features, k * FEATURE_SIZE);
    c.rootPos[k * 3] = o.root.position[0];
    c.rootPos[k * 3 + 1] = o.root.position[1];
    c.rootPos[k * 3 + 2] = o.root.position[2];
    c.heading[k] = o.root.heading;
  }

  /** The frames added so far (trimmed copies) and their buffers; the builder starts a new chunk. */
  take(): { chunk: FrameChunk; transfer: ArrayBuffer[] } {
    const n = this.count;
    const c = this.c;
    const chunk: FrameChunk = {
      start: n ? c.start : 0,
      count: n,
      scores: c.scores.slice(0, n * JOINT_COUNT),
      baselineScores: c.baselineScores.slice(0, n * JOINT_COUNT),
      present: c.present.slice(0, n),
      jointFlags: c.jointFlags.slice(0, n * JOINT_COUNT),
      partFlags: c.partFlags.slice(0, n * PART_COUNT),
      untracked: c.untracked.slice(0, n * PART_COUNT),
      segment: c.segment.slice(0, n),
      tau: c.tau.slice(0, n),
      idle: c.idle.slice(0, n),
      features: c.features.slice(0, n * FEATURE_SIZE),
      rootPos: c.rootPos.slice(0, n * 3),
      heading: c.heading.slice(0, n),
    };
    this.count = 0;
    return { chunk, transfer: chunkBuffers(chunk) };
  }
}
