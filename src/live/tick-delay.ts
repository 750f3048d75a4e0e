import type { LiveTick } from './resampler.js';

/** When the camera frame behind a tick was handed to pose estimation and its estimate was out, page ms. */
export interface EstimateTimes {
  start: number;
  end: number;
}

/** A tick whose estimate's times are not known (idle ticks, frames without an estimate). */
export const NO_ESTIMATE: EstimateTimes = { start: Number.NaN, end: Number.NaN };

interface Waiting {
  tick: LiveTick;
  camera: boolean;
  estimate: EstimateTimes;
}

/**
 * The ticks the pipeline holds back. Its lookahead gives frame i out when frame i + delay goes in
 * (createPipeline), so each output is paired here with its own tick (input pose, camera time), not with
 * the tick just stepped: the live window then shows the avatar with the ghost it was made from, and the
 * camera-to-avatar latency counts the delay. Its estimate's times wait with it (frame-stamps.ts).
 */
export class TickDelay {
  private readonly waiting: Waiting[] = [];

  /** A tick the pipeline has taken. */
  push(tick: LiveTick, camera: boolean, estimate: EstimateTimes = NO_ESTIMATE): void {
    this.waiting.push({ tick, camera, estimate });
  }

  /** The tick of the output that just came out: the oldest taken. */
  take(): Waiting {
    const w = this.waiting.shift();
    if (!w) throw new Error('the pipeline gave out more frames than it took');
    return w;
  }

  /** The pipeline was reset or replaced: its held frames are gone. */
  clear(): void {
    this.waiting.length = 0;
  }

  get length(): number {
    return this.waiting.length;
  }
}
