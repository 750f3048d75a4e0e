import type { AppStore } from '../app-state.js';
import {
  DirtyRange,
  type HopTimes,
  LatencyMeter,
  type LiveChunk,
  type LiveWindow,
  PlayoutDelay,
  PlayoutFollower,
} from '../../live/index.js';

/** The shell hears of new scores, and the stats refresh, this often (ms): a few times a second is enough to read. */
const FLUSH_MS = 250;

/** What the display reads of the live mode. */
export interface LiveSource {
  readonly window: LiveWindow | null;
  readonly active: boolean;
  /** Stage frames drawn so far (StageView.draws): the draw hop ends at the next one. */
  readonly stageDraws: number;
}

/**
 * The live window on the shell's screen, each display frame: while the camera runs the playhead shows
 * the moment the playout delay ago (src/live/playout-delay.ts), moving like motion towards it
 * (src/live/playout.ts); the latency of what is shown is measured; and a few times a second the shell
 * hears which frames' scores changed (timeline, body map) and `onFlush` refreshes the stats. Nothing
 * happens while the shell shows another recording. LiveMode (live-mode.ts) feeds it the frames.
 */
export class LiveDisplay {
  /** Called at each flush with the display time (ms). */
  onFlush: (now: number) => void = () => {};
  private readonly delay = new PlayoutDelay();
  private readonly playout = new PlayoutFollower();
  private readonly latency = new LatencyMeter();
  private readonly dirty = new DirtyRange();
  private lastFlush = 0;
  private draws = 0;

  constructor(
    private readonly store: AppStore,
    private readonly live: LiveSource,
  ) {
    const frame = (now: number): void => {
      this.onAnimationFrame(now);
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }

  /** The playout delay now (the stats' buffer), ms. */
  get bufferMs(): number {
    return this.delay.ms;
  }

  /** Camera-to-avatar latency of what was shown (median of the last two seconds), ms. */
  latencyMs(now: number): number {
    return this.latency.median(now);
  }

  /** The camera-to-avatar latency per hop (medians of the last two seconds), ms. */
  hopMedians(now: number): HopTimes {
    return this.latency.hopMedians(now);
  }

  /** The hops of the frames around the median latency (they add up to it), ms. */
  hopsAtMedian(now: number): HopTimes {
    return this.latency.hopsAtMedian(now);
  }

  /** The pipeline's lookahead, frames: a fixed delay on top of the jitter buffer. */
  setLookahead(frames: number): void {
    this.delay.setLookahead(frames);
  }

  /** A new live session. */
  reset(): void {
    this.delay.reset();
    this.playout.reset();
    this.latency.reset();
  }

  /**
   * Writes a chunk received at `receivedAt` into the window; when that drops its oldest frames, what is
   * shown moves with them.
   */
  append(win: LiveWindow, c: LiveChunk, receivedAt = performance.now()): void {
    // After a stall the delay does not cover, the playhead goes straight on rather than replay it late.
    if (this.delay.arrived(receivedAt, c.tickTime[c.count - 1]!)) this.playout.skipAhead();
    const start = win.length;
    const shifted = win.append(c, receivedAt);
    const store = this.store;
    if (shifted) {
      this.latency.shift(shifted);
      this.playout.shift(shifted);
      if (store.recording?.recording === win.recording) store.seek(Math.max(0, store.playhead - shifted));
      this.dirty.all(win.capacity);
    } else this.dirty.written(start, win.length);
  }

  private onAnimationFrame(now: number): void {
    // The shell's render loop runs before this one in each display frame: a new stage draw has just
    // drawn what this loop chose last frame.
    const draws = this.live.stageDraws;
    if (draws !== this.draws) {
      this.draws = draws;
      this.latency.drawn(performance.now());
    }
    const win = this.live.window;
    const store = this.store;
    if (!win || store.recording?.recording !== win.recording) return;
    if (this.live.active && store.playing && win.length) {
      // Towards the moment `delay` ago at a pace close to real time, so a late batch never makes the avatar leap.
      const f = win.frameAtTime(now - this.delay.update(now));
      if (f !== null) store.seek(this.playout.next(f, win.newest, now));
    }
    this.latency.shown(win, store.playhead, now);
    if (now - this.lastFlush > FLUSH_MS) {
      this.lastFlush = now;
      const dirty = this.dirty.take();
      if (dirty) store.emit('scores', dirty);
      if (this.live.active) store.emit('progress', { fresh: win.length, total: win.capacity, done: true });
      this.onFlush(now);
    }
  }
}
