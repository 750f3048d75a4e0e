/**
 * Where the live playhead goes each display frame. The live view shows the moment `delay` ago (see
 * playout-delay.ts and src/app/live/live-display.ts); that target jumps when a late batch of frames arrives (it was held at the newest frame,
 * then leaps to catch up) or when the delay grows at once (it leaps back), and the stage would show a
 * leap of the avatar: seconds of motion in one display frame. The follower moves the playhead towards
 * the target at between `minRate` and `maxRate` times real time, never backwards and never past the
 * newest frame, so what is shown always moves like motion (a little faster or slower while it catches
 * up); only a target more than `maxLag` frames away is jumped to (after a long stall nothing else
 * helps), or one ahead after skipAhead() (a stall the playout delay does not cover: replayed at 1.5x,
 * its frames would be shown late for twice its length). Pure: times come from the caller.
 */
export interface PlayoutOptions {
  /** Frames per second of the live view (default 30). */
  fps?: number;
  /** Fastest catch-up, times real time (default 1.5). */
  maxRate?: number;
  /** Slowest pace while ahead of the target, times real time (default 0.5). */
  minRate?: number;
  /** A target further than this many frames is jumped to (default 30: a second). */
  maxLag?: number;
}

export class PlayoutFollower {
  private readonly fps: number;
  private readonly maxRate: number;
  private readonly minRate: number;
  private readonly maxLag: number;
  private pos: number | null = null;
  private last = 0;
  private skip = false;

  constructor(opts: PlayoutOptions = {}) {
    this.fps = opts.fps ?? 30;
    this.maxRate = opts.maxRate ?? 1.5;
    this.minRate = opts.minRate ?? 0.5;
    this.maxLag = opts.maxLag ?? 30;
  }

  /** Forget the position: the next target is taken as it is. */
  reset(): void {
    this.pos = null;
    this.skip = false;
  }

  /** The next target, when ahead, is jumped to (never one behind). */
  skipAhead(): void {
    this.skip = true;
  }

  /** The window dropped its first n frames: the position moves with its frame. */
  shift(n: number): void {
    if (this.pos !== null) this.pos = Math.max(0, this.pos - n);
  }

  /**
   * The playhead for display time `now` (ms), given the target frame (fractional) and the newest frame
   * written.
   */
  next(target: number, newest: number, now: number): number {
    const dt = Math.max(0, now - this.last);
    this.last = now;
    const skip = this.skip;
    this.skip = false;
    if (this.pos === null || Math.abs(target - this.pos) > this.maxLag || (skip && target > this.pos)) {
      this.pos = Math.min(target, newest);
      return this.pos;
    }
    const frames = (dt * this.fps) / 1000;
    const lo = this.pos + frames * this.minRate;
    const hi = this.pos + frames * this.maxRate;
    this.pos = Math.min(newest, Math.max(this.pos, Math.min(hi, Math.max(lo, target))));
    return this.pos;
  }
}
