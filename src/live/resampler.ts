import { FEATURE_SIZE, JOINT_COUNT, MEASURED_GAP_SECONDS, PoseBridge } from '../core/index.js';

/**
 * Camera rate -> the pipeline's 30 fps. Cameras run at 15, 24, 30 or 60 fps and pose estimation drops
 * frames when it falls behind, so detections arrive at irregular times. Each new detection releases
 * every 30 fps tick up to its own time. A tick between two tracked detections close together (a 15 fps
 * camera's every other tick) is their linear blend, still measured. Across a longer gap (estimates that
 * found nobody held by the presence rule, a stall in pose estimation) nothing was measured: the ticks are
 * the same bridge as a file's short dropout (PoseBridge: rotations slerped, bones kept, joints placed, so
 * the detector never scores them as measured). A tick next to an untracked detection takes the nearer
 * one (a body does not fade in). Ticks never wait for a future detection, so resampling adds at most one
 * tick (33 ms) of delay.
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
  /**
   * The longest gap between two tracked detections whose ticks still count as measured (s). Default
   * MEASURED_GAP_SECONDS (0.1), as a file's: longer gaps are bridged, placed.
   */
  measuredGap?: number;
  /** More than this many seconds of ticks owed at once: jump to the present. Default 1. */
  maxBacklog?: number;
}

interface Sample {
  time: number;
  positions: Float32Array | null;
  confidence: Float32Array | null;
}

export class LiveResampler {
  readonly fps: number;
  private readonly maxBlendGap: number;
  private readonly measuredGap: number;
  private readonly maxBacklog: number;
  private start = 0;
  /** Next tick to emit. */
  private next = 0;
  private prev: Sample | null = null;
  /** Ticks skipped by jumps (for the overlay). */
  skipped = 0;

  constructor(opts: ResamplerOptions = {}) {
    this.fps = opts.fps ?? 30;
    this.maxBlendGap = opts.maxBlendGap ?? 1;
    this.measuredGap = opts.measuredGap ?? MEASURED_GAP_SECONDS;
    this.maxBacklog = opts.maxBacklog ?? 1;
  }

  /** Forget everything; the next sample starts tick 0. */
  reset(): void {
    this.prev = null;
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
      this.prev = cur;
      this.start = time;
      this.next = 1;
      return [this.tick(0, time, cur, cur, 1)];
    }
    if (time <= prev.time) return [];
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
      if (this.bridged(prev, cur) && u > 0 && u < 1) {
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

  /** Two tracked detections too far apart to count the ticks between them as measured, close enough to blend. */
  private bridged(a: Sample, b: Sample): boolean {
    const gap = b.time - a.time;
    return !!a.positions && !!b.positions && gap > this.measuredGap && gap <= this.maxBlendGap;
  }

  private tickTime(k: number): number {
    return this.start + k / this.fps;
  }

  private tick(index: number, time: number, a: Sample, b: Sample, u: number): LiveTick {
    const sourceTime = b.time;
    const blend = a.positions && b.positions && b.time - a.time <= this.maxBlendGap && a !== b;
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
