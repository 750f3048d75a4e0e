import type { LiveTick } from './resampler.js';

interface Waiting {
  tick: LiveTick;
  camera: boolean;
}

/**
 * The ticks the pipeline holds back. Its lookahead gives frame i out when frame i + delay goes in
 * (createPipeline), so each output is paired here with its own tick (input pose, camera time), not with
 * the tick just stepped: the live window then shows the avatar with the ghost it was made from, and the
 * camera-to-avatar latency counts the delay.
 */
export class TickDelay {
  private readonly waiting: Waiting[] = [];

  /** A tick the pipeline has taken. */
  push(tick: LiveTick, camera: boolean): void {
    this.waiting.push({ tick, camera });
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
