import { FEATURE_SIZE, JOINT_COUNT, PART_COUNT } from '../core/index.js';

/*
 * The pipeline's per-frame outputs for a whole recording, on the main thread, as flat typed arrays (a
 * 10-minute recording is 18,000 frames; objects per frame would be megabytes of garbage). The worker
 * streams chunks in this same layout (see src/app/worker/scoring-protocol.ts) and they are copied in place.
 *
 * Flags carry which method raised them: bit 1 = proposed (autoencoder), bit 2 = baseline (rules); a part's
 * bit 4 = legs replaced for the sensor's guess (pipeline/legs-guard.ts).
 */
export { FLAG_BASELINE, FLAG_GUESS, FLAG_PROPOSED } from '../pipeline/index.js';
import type { FrameChunk, Method } from '../pipeline/index.js';
import { methodsOf } from '../pipeline/index.js';
import type { OutputView } from './judge-output.js';

/** A worker's chunk of frames: the pure core's FrameChunk (src/pipeline/chunk.ts). */
export type TrackChunk = FrameChunk;

export class ScoreTrack {
  readonly scores: Float32Array;
  readonly baselineScores: Float32Array;
  readonly present: Uint8Array;
  readonly jointFlags: Uint8Array;
  readonly partFlags: Uint8Array;
  /** frames * 6: 1 where the part was untracked (only inferred or placed joints). */
  readonly untracked: Uint8Array;
  readonly segment: Int16Array;
  readonly tau: Int32Array;
  readonly idle: Uint8Array;
  readonly features: Float32Array;
  readonly rootPos: Float32Array;
  readonly heading: Float32Array;
  /** Job that wrote each frame (0 = never scored). Frames from an older job are stale but still shown. */
  readonly job: Uint32Array;
  /** Current scoring job; frames written by it are fresh. */
  currentJob = 0;
  /** What the current job flags against: its method, the proposed thresholds (25) and the baseline's. */
  method: Method = 'proposed';
  thresholds = new Float32Array(JOINT_COUNT).fill(1);
  baselineThreshold = 1;
  /** The current job's output, judged (null until the worker has judged it; a new job clears it). */
  output: OutputView | null = null;

  constructor(readonly frameCount: number) {
    this.scores = new Float32Array(frameCount * JOINT_COUNT);
    this.baselineScores = new Float32Array(frameCount * JOINT_COUNT);
    this.present = new Uint8Array(frameCount);
    this.jointFlags = new Uint8Array(frameCount * JOINT_COUNT);
    this.partFlags = new Uint8Array(frameCount * PART_COUNT);
    this.untracked = new Uint8Array(frameCount * PART_COUNT);
    this.segment = new Int16Array(frameCount).fill(-1);
    this.tau = new Int32Array(frameCount);
    this.idle = new Uint8Array(frameCount);
    this.features = new Float32Array(frameCount * FEATURE_SIZE);
    this.rootPos = new Float32Array(frameCount * 3);
    this.heading = new Float32Array(frameCount);
    this.job = new Uint32Array(frameCount);
  }

  /** Copies a chunk in; returns false (and writes nothing) when it belongs to an older job or is out of range. */
  write(job: number, c: TrackChunk): boolean {
    if (job !== this.currentJob) return false;
    if (c.start < 0 || c.start + c.count > this.frameCount) return false;
    const s = c.start;
    this.scores.set(c.scores, s * JOINT_COUNT);
    this.baselineScores.set(c.baselineScores, s * JOINT_COUNT);
    this.present.set(c.present, s);
    this.jointFlags.set(c.jointFlags, s * JOINT_COUNT);
    this.partFlags.set(c.partFlags, s * PART_COUNT);
    this.untracked.set(c.untracked, s * PART_COUNT);
    this.segment.set(c.segment, s);
    this.tau.set(c.tau, s);
    this.idle.set(c.idle, s);
    this.features.set(c.features, s * FEATURE_SIZE);
    this.rootPos.set(c.rootPos, s * 3);
    this.heading.set(c.heading, s);
    this.job.fill(job, s, s + c.count);
    return true;
  }

  has(frame: number): boolean {
    return frame >= 0 && frame < this.frameCount && this.job[frame] !== 0;
  }

  isFresh(frame: number): boolean {
    return this.has(frame) && this.job[frame] === this.currentJob;
  }

  /** Frames scored by the current job. */
  freshCount(): number {
    let n = 0;
    for (let i = 0; i < this.frameCount; i++) if (this.job[i] === this.currentJob) n++;
    return n;
  }

  /** Frames with any result at all. */
  scoredCount(): number {
    let n = 0;
    for (let i = 0; i < this.frameCount; i++) if (this.job[i] !== 0) n++;
    return n;
  }

  /**
   * The score that matters for joint j at a frame, against its threshold: the method in use, or under
   * 'both' whichever of the two is further towards its threshold.
   */
  explain(
    frame: number,
    j: number,
  ): { method: 'proposed' | 'baseline'; score: number; threshold: number; ratio: number } {
    const o = frame * JOINT_COUNT + j;
    const p = this.scores[o]!;
    const b = this.baselineScores[o]!;
    const rp = p / this.thresholds[j]!;
    const rb = b / this.baselineThreshold;
    const useB = this.method === 'baseline' || (this.method === 'both' && rb > rp);
    return useB
      ? { method: 'baseline', score: b, threshold: this.baselineThreshold, ratio: rb }
      : { method: 'proposed', score: p, threshold: this.thresholds[j]!, ratio: rp };
  }

  /** Score / threshold of joint j (see explain), for colour. */
  ratio(frame: number, j: number): number {
    const o = frame * JOINT_COUNT + j;
    const rp = this.scores[o]! / this.thresholds[j]!;
    if (this.method === 'proposed') return rp;
    const rb = this.baselineScores[o]! / this.baselineThreshold;
    return this.method === 'baseline' ? rb : Math.max(rp, rb);
  }

  jointFlagsAt(frame: number): Uint8Array {
    return this.jointFlags.subarray(frame * JOINT_COUNT, (frame + 1) * JOINT_COUNT);
  }

  partFlagsAt(frame: number): Uint8Array {
    return this.partFlags.subarray(frame * PART_COUNT, (frame + 1) * PART_COUNT);
  }

  /** Per part, 1 where it was untracked at this frame. */
  untrackedAt(frame: number): Uint8Array {
    return this.untracked.subarray(frame * PART_COUNT, (frame + 1) * PART_COUNT);
  }

  featuresAt(frame: number): Float32Array {
    return this.features.subarray(frame * FEATURE_SIZE, (frame + 1) * FEATURE_SIZE);
  }

  /**
   * Contiguous runs [start, end) where a part is flagged, with the union of their bits, for the timeline.
   * A run held by the sensor's guess alone (FLAG_GUESS, no method) is its own run, so the lane shows where
   * the guess, not a score, replaced the part.
   */
  flaggedRuns(part: number): { start: number; end: number; flags: number }[] {
    const runs: { start: number; end: number; flags: number }[] = [];
    const guessOnly = (f: number): boolean => methodsOf(f) === 'guess';
    let start = -1;
    let flags = 0;
    for (let i = 0; i <= this.frameCount; i++) {
      const f = i < this.frameCount ? this.partFlags[i * PART_COUNT + part]! : 0;
      if (start >= 0 && (!f || guessOnly(f) !== guessOnly(flags))) {
        runs.push({ start, end: i, flags });
        start = -1;
        flags = 0;
      }
      if (!f) continue;
      if (start < 0) start = i;
      flags |= f;
    }
    return runs;
  }

  /** Frames where the playing segment (or its absence) changes. */
  segmentChanges(): { frame: number; segment: number }[] {
    const out: { frame: number; segment: number }[] = [];
    let prev = -1;
    for (let i = 0; i < this.frameCount; i++) {
      if (!this.has(i)) continue;
      const s = this.segment[i]!;
      if (s !== prev) out.push({ frame: i, segment: s });
      prev = s;
    }
    return out;
  }
}
