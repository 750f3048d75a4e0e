import { CANONICAL_FPS } from '../core/index.js';
import { RecentSamples } from './stats.js';

/** Before any lateness is known, ms. */
const DEFAULT_MS = 120;
/** Head room over the 95th percentile of recent lateness, ms. */
const MARGIN_MS = 12;
/** Share of the way down to a smaller delay taken each display frame. */
const SHRINK = 0.02;
const MIN_MS = 35;
const MAX_MS = 600;

/**
 * The live view's playout delay (its jitter buffer), ms: it shows the moment that long ago. Frames
 * come back from the worker in bursts and late, so the delay must cover the worst recent lateness or
 * the playhead starves and stutters. It grows at once when frames come later and
 * shrinks slowly when they come sooner (a starved playhead stutters; a long delay only lags). Its
 * bounds are for jitter: the pipeline's lookahead is a fixed delay by design and comes on top, or a
 * 0.6 s cap would starve the playhead. Pure: times (page ms) come from the caller.
 */
export class PlayoutDelay {
  /** How stale the newest frame was just before each arrival (the last 3 s). */
  private readonly staleness = new RecentSamples(90, 3000);
  private newestTick = Number.NaN;
  private lookaheadMs = 0;
  /** The delay now, ms. */
  ms = DEFAULT_MS;

  /** A new live session: no arrival seen yet. The delay itself carries on from where it was. */
  reset(): void {
    this.staleness.clear();
    this.newestTick = Number.NaN;
  }

  /** Frames arrived at `now`; the newest of them was ticked at `newestTick`. */
  arrived(now: number, newestTick: number): void {
    if (Number.isFinite(this.newestTick)) this.staleness.push(now - this.newestTick, now);
    this.newestTick = newestTick;
  }

  /** The pipeline's lookahead, frames: every frame comes back that much later, by design (not jitter). */
  setLookahead(frames: number): void {
    this.lookaheadMs = (frames * 1000) / CANONICAL_FPS;
  }

  /** The delay for the display frame at `now`, ms. */
  update(now: number): number {
    const late = this.staleness.quantile(0.95, now);
    const want = Number.isFinite(late) ? late + MARGIN_MS : DEFAULT_MS;
    this.ms = want > this.ms ? want : this.ms + (want - this.ms) * SHRINK;
    this.ms = Math.min(MAX_MS + this.lookaheadMs, Math.max(MIN_MS + this.lookaheadMs, this.ms));
    return this.ms;
  }
}
