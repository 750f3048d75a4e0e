import { CANONICAL_FPS, emptyRecording, FEATURE_SIZE, JOINT_COUNT, PART_COUNT, type Recording } from '../core/index.js';
import { ScoreTrack } from '../scoring/index.js';
import { STAMP, STAMP_COUNT } from './frame-stamps.js';
import type { LiveChunk } from './live-chunk.js';

/**
 * The live view as the shell sees it: a Recording and its ScoreTrack of fixed capacity that fill from
 * the left as frames arrive (the playhead follows the newest), and once full drop their oldest `shift`
 * frames at once, so memory stays flat for a display that runs all day while the timeline keeps the
 * last minute or so in order. Frames not yet written have job 0, so the shell's playback never plays
 * into them. The last `headroom` frames are never filled: the shell loops a playhead that reaches the
 * recording's last frame back to 0. Camera images never get here: only skeletons and scores.
 */
export const LIVE_FORMAT = 'live';
/** The track's job id: far above the scoring worker's counter, so its messages never match. */
export const LIVE_JOB = 0x7fffffff;

export class LiveWindow {
  readonly recording: Recording;
  readonly track: ScoreTrack;
  /** Page-clock time (ms) of the camera frame behind each frame (NaN: none). */
  readonly sourceTime: Float64Array;
  /** Page-clock time (ms) of each frame's tick (NaN: not written). */
  readonly tickTime: Float64Array;
  /** capacity * STAMP_COUNT: when each frame passed each stage (frame-stamps.ts), page ms. */
  readonly stamps: Float64Array;
  /** Frames that may be filled: capacity - headroom. */
  readonly usable: number;
  /** Frames written so far (<= capacity). */
  length = 0;
  /** Frames dropped from the front since the start. */
  dropped = 0;

  constructor(
    readonly capacity = 60 * CANONICAL_FPS,
    readonly shift = 10 * CANONICAL_FPS,
    readonly headroom = CANONICAL_FPS,
  ) {
    this.usable = capacity - headroom;
    if (!(headroom >= 2 && this.usable >= 1)) throw new RangeError('headroom must be in [2, capacity)');
    if (!(shift > 0 && shift <= this.usable)) throw new RangeError('shift must be in (0, capacity - headroom]');
    this.recording = emptyRecording(capacity, {
      format: LIVE_FORMAT,
      source: 'camera',
      bodiesSeen: [],
      bodyChosen: null,
      sourceFps: CANONICAL_FPS,
      resampled: true,
      warnings: [],
    });
    this.track = new ScoreTrack(capacity);
    this.track.currentJob = LIVE_JOB;
    this.sourceTime = new Float64Array(capacity).fill(Number.NaN);
    this.tickTime = new Float64Array(capacity).fill(Number.NaN);
    this.stamps = new Float64Array(capacity * STAMP_COUNT).fill(Number.NaN);
  }

  /**
   * Writes a chunk after the frames so far, received at `receivedAt` (page ms; its frames' `received`
   * stamp); returns how many old frames were dropped to make room.
   */
  append(c: LiveChunk, receivedAt = Number.NaN): number {
    let shifted = 0;
    for (let k = 0; k < c.count; k++) {
      if (this.length === this.usable) {
        this.dropFront(this.shift);
        shifted += this.shift;
      }
      this.writeFrame(this.length++, c, k, receivedAt);
    }
    return shifted;
  }

  /** Newest frame written, or -1. */
  get newest(): number {
    return this.length - 1;
  }

  private writeFrame(f: number, c: LiveChunk, k: number, receivedAt: number): void {
    const r = this.recording;
    const t = this.track;
    r.positions.set(c.inputPositions.subarray(k * FEATURE_SIZE, (k + 1) * FEATURE_SIZE), f * FEATURE_SIZE);
    r.confidence.set(c.inputConfidence.subarray(k * JOINT_COUNT, (k + 1) * JOINT_COUNT), f * JOINT_COUNT);
    r.present[f] = c.inputPresent[k]!;
    if (c.inputPresent[k] && !r.info.bodiesSeen.length) {
      r.info.bodiesSeen.push('1');
      r.info.bodyChosen = '1';
    }
    t.scores.set(c.scores.subarray(k * JOINT_COUNT, (k + 1) * JOINT_COUNT), f * JOINT_COUNT);
    t.baselineScores.set(c.baselineScores.subarray(k * JOINT_COUNT, (k + 1) * JOINT_COUNT), f * JOINT_COUNT);
    t.jointFlags.set(c.jointFlags.subarray(k * JOINT_COUNT, (k + 1) * JOINT_COUNT), f * JOINT_COUNT);
    t.partFlags.set(c.partFlags.subarray(k * PART_COUNT, (k + 1) * PART_COUNT), f * PART_COUNT);
    t.untracked.set(c.untracked.subarray(k * PART_COUNT, (k + 1) * PART_COUNT), f * PART_COUNT);
    t.present[f] = c.present[k]!;
    t.idle[f] = c.idle[k]!;
    t.segment[f] = c.segment[k]!;
    t.tau[f] = c.tau[k]!;
    t.features.set(c.features.subarray(k * FEATURE_SIZE, (k + 1) * FEATURE_SIZE), f * FEATURE_SIZE);
    t.rootPos.set(c.rootPos.subarray(k * 3, (k + 1) * 3), f * 3);
    t.heading[f] = c.heading[k]!;
    t.job[f] = LIVE_JOB;
    this.sourceTime[f] = c.sourceTime[k]!;
    this.tickTime[f] = c.tickTime[k]!;
    const row = f * STAMP_COUNT;
    this.stamps.set(c.stamps.subarray(k * STAMP_COUNT, (k + 1) * STAMP_COUNT), row);
    this.stamps[row + STAMP.received] = receivedAt;
  }

  /**
   * Fractional frame whose tick time is `ms` (page clock), clamped to the written frames; null before
   * any frame. Ticks are 1/30 s apart except across a jump, where the later side wins.
   */
  frameAtTime(ms: number): number | null {
    const n = this.length;
    if (!n) return null;
    const T = this.tickTime;
    if (ms <= T[0]!) return 0;
    if (ms >= T[n - 1]!) return n - 1;
    let lo = 0;
    let hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (T[mid]! <= ms) lo = mid;
      else hi = mid;
    }
    const span = T[hi]! - T[lo]!;
    return span > 0 && span < 100 ? lo + (ms - T[lo]!) / span : hi;
  }

  /** Moves frames [n, length) to the front and clears the freed tail. */
  private dropFront(n: number): void {
    const r = this.recording;
    const t = this.track;
    const len = this.length;
    const move = (
      a: {
        copyWithin(target: number, start: number, end: number): unknown;
        fill(v: number, s: number, e: number): unknown;
      },
      per: number,
      empty = 0,
    ): void => {
      a.copyWithin(0, n * per, len * per);
      a.fill(empty, (len - n) * per, len * per);
    };
    move(r.positions, FEATURE_SIZE);
    move(r.confidence, JOINT_COUNT);
    move(r.present, 1);
    move(t.scores, JOINT_COUNT);
    move(t.baselineScores, JOINT_COUNT);
    move(t.jointFlags, JOINT_COUNT);
    move(t.partFlags, PART_COUNT);
    move(t.untracked, PART_COUNT);
    move(t.present, 1);
    move(t.idle, 1);
    move(t.segment, 1, -1);
    move(t.tau, 1);
    move(t.features, FEATURE_SIZE);
    move(t.rootPos, 3);
    move(t.heading, 1);
    move(t.job, 1);
    move(this.sourceTime, 1, Number.NaN);
    move(this.tickTime, 1, Number.NaN);
    move(this.stamps, STAMP_COUNT, Number.NaN);
    this.length = len - n;
    this.dropped += n;
  }
}
