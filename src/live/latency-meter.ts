import { CANONICAL_FPS } from '../core/index.js';
import { HOPS, type HopTimes, hopsOf } from './frame-stamps.js';
import { RecentSamples } from './stats.js';

/** What the meter reads of the live window (src/live/live-window.ts). */
export interface ShownFrames {
  /** Frames written. */
  readonly length: number;
  /** Page time (ms) of the camera frame behind each frame; NaN where none was (held, idle). */
  readonly sourceTime: ArrayLike<number>;
  /** Page time (ms) of each frame's tick. */
  readonly tickTime: ArrayLike<number>;
  /** length * STAMP_COUNT stage times of each frame (frame-stamps.ts); absent: no hops measured. */
  readonly stamps?: ArrayLike<number>;
}

/** Frames shown since the last stage draw that still wait for their draw time; more are not kept. */
const MAX_UNDRAWN = 8;
/** Frames kept for the breakdown of the median frames (two seconds at 30 fps). */
const KEPT = 60;
/** The hops a frame's latency is the sum of (draw is on top). */
const SUMMED = HOPS.filter((h) => h !== 'draw');

/**
 * Camera-to-avatar latency: for each frame of the live window, the first time the display shows it,
 * how long ago its tick was (the playhead is fractional: the part of a frame it is past counts). Only
 * frames with a camera frame behind them count; a frame shown again (the playhead held) does not.
 * The same frames split it into hops from the stamps they carry (frame-stamps.ts), and the next stage
 * draw after a frame was first shown gives its draw hop (on top: the latency stops at the display
 * choosing the frame). Medians of the last two seconds are what the stats show; medians of hops do not
 * add up to the median latency (each hop's median comes from other frames), so hopsAtMedian also
 * gives the mean hops of the frames around the median latency, which do. Pure: times (page ms) come
 * from the caller.
 */
export class LatencyMeter {
  private readonly samples = new RecentSamples(60, 2000);
  private readonly hops = new Map(HOPS.map((h) => [h, new RecentSamples(60, 2000)]));
  /** When frames were first shown since the last draw. */
  private readonly undrawn: number[] = [];
  /** The newest frame measured, in the window's current numbering; -1: none. */
  private last = -1;
  /** Ring of the last KEPT frames measured with stamps: their time, latency and summed hops. */
  private readonly keptAt = new Float64Array(KEPT).fill(Number.NEGATIVE_INFINITY);
  private readonly keptLatency = new Float64Array(KEPT);
  private readonly keptHops = new Float64Array(KEPT * SUMMED.length);
  private keptHead = 0;

  /** A new live session: nothing measured. */
  reset(): void {
    this.samples.clear();
    for (const s of this.hops.values()) s.clear();
    this.undrawn.length = 0;
    this.last = -1;
    this.keptAt.fill(Number.NEGATIVE_INFINITY);
  }

  /** The window dropped its first n frames: the frame measured last moved with them. */
  shift(n: number): void {
    this.last = Math.max(-1, this.last - n);
  }

  /** The display shows `playhead` of `frames` at `now`. */
  shown(frames: ShownFrames, playhead: number, now: number): void {
    const shown = Math.floor(playhead);
    if (shown <= this.last || shown >= frames.length) return;
    this.last = shown;
    const camera = frames.sourceTime[shown]!;
    if (!Number.isFinite(camera)) return;
    const moment = frames.tickTime[shown]! + ((playhead - shown) * 1000) / CANONICAL_FPS;
    this.samples.push(now - moment, now);
    if (frames.stamps) {
      const h = hopsOf(camera, moment, frames.stamps, shown, now);
      for (const hop of HOPS) this.hops.get(hop)!.push(h[hop], now);
      if (SUMMED.every((hop) => Number.isFinite(h[hop]))) {
        const k = this.keptHead;
        this.keptHead = (k + 1) % KEPT;
        this.keptAt[k] = now;
        this.keptLatency[k] = now - moment;
        SUMMED.forEach((hop, j) => {
          this.keptHops[k * SUMMED.length + j] = h[hop];
        });
      }
    }
    if (this.undrawn.length < MAX_UNDRAWN) this.undrawn.push(now);
  }

  /** The stage drew at `now` (what the display chose last): the frames shown since were drawn. */
  drawn(now: number): void {
    const draw = this.hops.get('draw')!;
    for (const at of this.undrawn) draw.push(now - at, now);
    this.undrawn.length = 0;
  }

  /** Median latency of the last two seconds at `now`, ms; NaN when nothing was measured. */
  median(now: number): number {
    return this.samples.quantile(0.5, now);
  }

  /**
   * The mean hops of the middle fifth of the last two seconds' frames by latency (at least one: the
   * median frame), ms: they add up to about the median latency. Draw is the median draw, on top.
   */
  hopsAtMedian(now: number): HopTimes {
    const idx: number[] = [];
    for (let k = 0; k < KEPT; k++) if (now - this.keptAt[k]! <= 2000) idx.push(k);
    idx.sort((a, b) => this.keptLatency[a]! - this.keptLatency[b]!);
    const from = Math.floor(idx.length * 0.4);
    const mid = idx.slice(from, Math.max(from + 1, Math.ceil(idx.length * 0.6)));
    const out = {} as HopTimes;
    SUMMED.forEach((hop, j) => {
      let sum = 0;
      for (const k of mid) sum += this.keptHops[k * SUMMED.length + j]!;
      out[hop] = mid.length ? sum / mid.length : Number.NaN;
    });
    out.draw = this.hops.get('draw')!.quantile(0.5, now);
    return out;
  }

  /** Median of each hop over the last two seconds at `now`, ms; NaN for a hop not measured. */
  hopMedians(now: number): HopTimes {
    const out = {} as HopTimes;
    for (const hop of HOPS) out[hop] = this.hops.get(hop)!.quantile(0.5, now);
    return out;
  }
}
