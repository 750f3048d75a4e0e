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
/** A wait this many times the median wait (of every arrival, stalls included) is a stall. */
const STALL_RATIO = 2;

/**
 * The live view's playout delay (its jitter buffer), ms: it shows the moment that long ago. Frames
 * come back from the worker in bursts and late, so the delay must cover the worst recent lateness or
 * the playhead starves and stutters. It grows at once when frames come later and
 * shrinks slowly when they come sooner (a starved playhead stutters; a long delay only lags). Its
 * bounds are for jitter: the pipeline's lookahead is a fixed delay by design and comes on top, or a
 * 0.6 s cap would starve the playhead.
 *
 * A wait longer than the cap, or more than twice the usual one (the median of all recent waits, so a
 * source slow throughout is jitter and covered; the lookahead left out of both), is a stall, not
 * jitter, and is not counted: covering it held the delay at its cap, 0.6 s added to every frame, and
 * the stall showed anyway. On a software renderer each stage frame held pose estimation up for half
 * a second or more (MediaPipe's input goes through WebGL, behind the page's frame) every second or
 * two (bench/live-camera.bench.ts, playout hop); a person missed for up to a second (presence.ts) is
 * another. The caller shows a stall as one, held and then straight on to the present (arrived() says
 * so). Pure: times (page ms) come from the caller.
 */
export class PlayoutDelay {
  /** How stale the newest frame was just before each arrival that was no stall (the last 3 s). */
  private readonly staleness = new RecentSamples(90, 3000);
  /** The same for every arrival, stalls included: their median is the usual wait. */
  private readonly waits = new RecentSamples(90, 3000);
  private newestTick = Number.NaN;
  private lookaheadMs = 0;
  /** The delay now, ms. */
  ms = DEFAULT_MS;

  /** A new live session: no arrival seen yet. The delay itself carries on from where it was. */
  reset(): void {
    this.staleness.clear();
    this.waits.clear();
    this.newestTick = Number.NaN;
  }

  /**
   * Frames arrived at `now`; the newest of them was ticked at `newestTick`. True when they end a stall
   * (not counted as lateness; see the class).
   */
  arrived(now: number, newestTick: number): boolean {
    const stale = now - this.newestTick;
    this.newestTick = newestTick;
    if (!Number.isFinite(stale)) return false;
    this.waits.push(stale, now);
    const usual = this.waits.quantile(0.5, now) - this.lookaheadMs;
    if (stale > this.maxMs || stale - this.lookaheadMs > STALL_RATIO * usual) return true;
    this.staleness.push(stale, now);
    return false;
  }

  /** The cap, ms: the most lateness the delay covers, the lookahead on top. */
  get maxMs(): number {
    return MAX_MS + this.lookaheadMs;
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
    this.ms = Math.min(this.maxMs, Math.max(MIN_MS + this.lookaheadMs, this.ms));
    return this.ms;
  }
}
