import { FEATURE_SIZE, JOINT_COUNT, longestMeasuredGap, MEASURED_GAP_SECONDS, PoseBridge } from '../core/index.js';

/**
 * Camera rate -> the pipeline's 30 fps. Cameras run at 15, 24, 30 or 60 fps and pose estimation drops
 * frames when it falls behind, so detections arrive at irregular times. Each new detection releases
 * every 30 fps tick up to its own time. A tick between two tracked detections at the pose rate's own pace
 * (a 15 fps camera's every other tick, a slow PC's 5 estimates a second) is their linear blend, still
 * measured, as a reader reads a 15 or 5 fps file. Across a held miss (an estimate that found nobody, held
 * by the presence rule: `miss`) or a gap longer than the pace (a stall in pose estimation) nothing was
 * measured: the ticks are the same bridge as a file's short dropout (PoseBridge: rotations slerped, bones
 * kept, joints placed, so the detector never scores them as measured). A tick next to an untracked
 * detection takes the nearer one (a body does not fade in). Ticks never wait for a future detection, so
 * resampling adds at most one tick (33 ms) of delay.
 *
 * After a long silence (tab hidden, camera lost) the clock jumps to the present instead of replaying
 * the gap, so the pipeline never runs a backlog. Pure and deterministic: times come from the caller.
 */
export interface LiveTick {
  /** Tick number since the resampler started (or restarted), 30 per second. */
  index: number;
  /** Tick time, seconds, on the caller's clock. */
  time: number;
  /** 75 world positions, or null: nobody tracked. */
  positions: Float32Array | null;
  /** 25 confidences (null with positions). */
  confidence: Float32Array | null;
  /** Time of the newest detection behind this tick (seconds): latency is measured from it. */
  sourceTime: number;
}

export interface ResamplerOptions {
  fps?: number;
  /**
   * Two tracked detections further apart than this (s) are not blended: nearest wins. Default 1 s (the
   * backlog limit): a stall in pose estimation (a busy machine gives 2 poses a second) plays as motion
   * between the estimates either side, not a held pose and then a jump.
   */
  maxBlendGap?: number;
  /** More than this many seconds of ticks owed at once: jump to the present. Default 1. */
  maxBacklog?: number;
}

/** Steps between estimates the pose rate is read from (half a second at 30 fps, 3 s at 5). */
const PACE_HISTORY = 15;

interface Sample {
  time: number;
  positions: Float32Array | null;
  confidence: Float32Array | null;
}

export class LiveResampler {
  readonly fps: number;
  private readonly maxBlendGap: number;
  private readonly maxBacklog: number;
  private start = 0;
  /** Next tick to emit. */
  private next = 0;
  private prev: Sample | null = null;
  /** The last PACE_HISTORY steps between estimates (found or missed), s: their median is the pose rate's. */
  private readonly steps = new Float64Array(PACE_HISTORY);
  private stepCount = 0;
  private lastEstimate = Number.NaN;
  /** An estimate that found nobody was held since the last sample. */
  private missed = false;
  /** Ticks skipped by jumps (for the overlay). */
  skipped = 0;

  constructor(opts: ResamplerOptions = {}) {
    this.fps = opts.fps ?? 30;
    this.maxBlendGap = opts.maxBlendGap ?? 1;
    this.maxBacklog = opts.maxBacklog ?? 1;
  }

  /** Forget everything; the next sample starts tick 0. */
  reset(): void {
    this.prev = null;
    this.stepCount = 0;
    this.lastEstimate = Number.NaN;
    this.missed = false;
    this.next = 0;
    this.skipped = 0;
  }

  /**
   * A detection at `time` (seconds): positions and confidence (copied), or null when nobody is in view
   * (or there is no camera). Returns the ticks it releases, oldest first; none for a time not after the
   * previous sample's.
   */
  push(time: number, positions: ArrayLike<number> | null, confidence: ArrayLike<number> | null): LiveTick[] {
    if (!Number.isFinite(time)) return [];
    const cur: Sample = {
      time,
      positions: positions ? Float32Array.from(positions as ArrayLike<number>) : null,
      confidence: positions
        ? confidence
          ? Float32Array.from(confidence as ArrayLike<number>)
          : new Float32Array(JOINT_COUNT).fill(1)
        : null,
    };
    if (cur.positions && cur.positions.length !== FEATURE_SIZE)
      throw new RangeError(`positions need ${FEATURE_SIZE} values`);
    const prev = this.prev;
    if (!prev) {
      this.noteEstimate(time);
      this.prev = cur;
      this.start = time;
      this.next = 1;
      return [this.tick(0, time, cur, cur, 1)];
    }
    if (time <= prev.time) return [];
    // Whether the ticks between prev and this sample are measured, by the pace known before this step.
    const measured = !this.missed && time - prev.time <= this.measuredLimit();
    this.missed = false;
    this.noteEstimate(time);
    const out: LiveTick[] = [];
    const owed = time - this.tickTime(this.next);
    if (owed > this.maxBacklog) {
      // Jump: the newest tick at or before `time`, from this sample alone.
      const k = Math.floor((time - this.start) * this.fps + 1e-9);
      this.skipped += Math.max(0, k - this.next);
      this.next = k + 1;
      this.prev = cur;
      return [this.tick(k, this.tickTime(k), cur, cur, 1)];
    }
    let bridge: PoseBridge | null = null; // one per gap, built on its first tick
    while (this.tickTime(this.next) <= time + 1e-9) {
      const t = this.tickTime(this.next);
      const u = (t - prev.time) / (time - prev.time);
      if (!measured && this.blendable(prev, cur) && u > 0 && u < 1) {
        bridge ??= new PoseBridge(prev.positions!, prev.confidence!, cur.positions!, cur.confidence!);
        const p = new Float32Array(FEATURE_SIZE);
        const c = new Float32Array(JOINT_COUNT);
        bridge.at(u, p, c);
        out.push({ index: this.next, time: t, sourceTime: cur.time, positions: p, confidence: c });
      } else out.push(this.tick(this.next, t, prev, cur, u));
      this.next++;
    }
    this.prev = cur;
    return out;
  }

  /**
   * An estimate of the frame at `time` (s) found nobody and the presence rule holds the person: nothing
   * goes to the pipeline, but the pose rate counts it, and the ticks across it will be bridged, placed.
   */
  miss(time: number): void {
    if (!Number.isFinite(time) || !(time > this.lastEstimate)) return;
    this.noteEstimate(time);
    this.missed = true;
  }

  private noteEstimate(time: number): void {
    if (this.lastEstimate < time) {
      this.steps[this.stepCount % PACE_HISTORY] = time - this.lastEstimate;
      this.stepCount++;
    }
    this.lastEstimate = time;
  }

  /**
   * The longest gap whose ticks count as measured, as a reader's (longestMeasuredGap) for the estimates'
   * median step; MEASURED_GAP_SECONDS before any step is known.
   */
  private measuredLimit(): number {
    const n = Math.min(this.stepCount, PACE_HISTORY);
    if (!n) return MEASURED_GAP_SECONDS;
    const sorted = this.steps.slice(0, n).sort();
    return longestMeasuredGap(sorted[n >> 1]!);
  }

  /** Two tracked detections close enough to blend (maxBlendGap). */
  private blendable(a: Sample, b: Sample): boolean {
    return !!a.positions && !!b.positions && b.time - a.time <= this.maxBlendGap;
  }

  private tickTime(k: number): number {
    return this.start + k / this.fps;
  }

  private tick(index: number, time: number, a: Sample, b: Sample, u: number): LiveTick {
    const sourceTime = b.time;
    const blend = a !== b && this.blendable(a, b);
    if (!blend) {
      const s = u < 0.5 ? a : b;
      return {
        index,
        time,
        sourceTime,
        positions: s.positions ? s.positions.slice() : null,
        confidence: s.confidence ? s.confidence.slice() : null,
      };
    }
    const p = new Float32Array(FEATURE_SIZE);
    const c = new Float32Array(JOINT_COUNT);
    const ap = a.positions!;
    const bp = b.positions!;
    for (let i = 0; i < FEATURE_SIZE; i++) p[i] = ap[i]! + u * (bp[i]! - ap[i]!);
    const ac = a.confidence!;
    const bc = b.confidence!;
    for (let j = 0; j < JOINT_COUNT; j++) c[j] = ac[j]! + u * (bc[j]! - ac[j]!);
    return { index, time, sourceTime, positions: p, confidence: c };
  }
}
