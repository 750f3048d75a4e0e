import { CANONICAL_FPS } from '../core/index.js';
import { RecentSamples } from './stats.js';

/** What the meter reads of the live window (src/live/live-window.ts). */
export interface ShownFrames {
  /** Frames written. */
  readonly length: number;
  /** Page time (ms) of the camera frame behind each frame; NaN where none was (held, idle). */
  readonly sourceTime: ArrayLike<number>;
  /** Page time (ms) of each frame's tick. */
  readonly tickTime: ArrayLike<number>;
}

/**
 * Camera-to-avatar latency: for each frame of the live window, the first time the display shows it,
 * how long ago its tick was (the playhead is fractional: the part of a frame it is past counts). Only
 * frames with a camera frame behind them count; a frame shown again (the playhead held) does not.
 * The median of the last two seconds is what the stats show. Pure: times (page ms) come from the caller.
 */
export class LatencyMeter {
  private readonly samples = new RecentSamples(60, 2000);
  /** The newest frame measured, in the window's current numbering; -1: none. */
  private last = -1;

  /** A new live session: nothing measured. */
  reset(): void {
    this.samples.clear();
    this.last = -1;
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
    if (Number.isFinite(frames.sourceTime[shown]!)) {
      const frac = playhead - shown;
      this.samples.push(now - (frames.tickTime[shown]! + (frac * 1000) / CANONICAL_FPS), now);
    }
  }

  /** Median latency of the last two seconds at `now`, ms; NaN when nothing was measured. */
  median(now: number): number {
    return this.samples.quantile(0.5, now);
  }
}
