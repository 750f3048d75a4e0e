import { JOINT_COUNT } from '../core/index.js';

/** Bins of the per-joint speed histogram: geometric, 4% apart, from SLOWEST to about 2.4 rad per frame. */
const BINS = 256;
const SLOWEST = 1e-4;
const RATIO = 1.04;
const LOG_RATIO = Math.log(RATIO);
/** Frames of a joint's motion before its quantile is trusted (3 s at 30 fps). */
const MIN_FRAMES = 90;

/**
 * How fast the operator moves each joint: a histogram of every tracked frame's per-joint step (rad per
 * frame), for a high quantile of it. A blend must not turn a joint faster than the operator's own fast
 * motion does (issue #18's "no seam": the 99th percentile; joint-sources.ts holds blends to a lower one,
 * for a margin), even when the segment it leaves or enters moves faster. Counts only, so memory is fixed
 * however long the session runs, and the same frames give the same answer live and in batch.
 */
export class OperatorSpeed {
  private readonly counts = new Uint32Array(JOINT_COUNT * BINS);
  private readonly total = new Uint32Array(JOINT_COUNT);

  reset(): void {
    this.counts.fill(0);
    this.total.fill(0);
  }

  /** One frame's step of joint j (rad). */
  push(j: number, step: number): void {
    const b = step <= SLOWEST ? 0 : Math.min(BINS - 1, 1 + Math.floor(Math.log(step / SLOWEST) / LOG_RATIO));
    this.counts[j * BINS + b]!++;
    this.total[j]!++;
  }

  /** Steps of joint j seen since the reset. */
  seen(j: number): number {
    return this.total[j]!;
  }

  /**
   * The p-quantile of joint j's steps, rounded down to its bin's lower edge (so never above the true
   * quantile of what was seen); Infinity until MIN_FRAMES steps were seen (nothing to hold a blend to).
   */
  quantile(j: number, p: number): number {
    const n = this.total[j]!;
    if (n < MIN_FRAMES) return Number.POSITIVE_INFINITY;
    const want = Math.ceil(p * n);
    let seen = 0;
    for (let b = 0; b < BINS; b++) {
      seen += this.counts[j * BINS + b]!;
      if (seen >= want) return b === 0 ? 0 : SLOWEST * RATIO ** (b - 1);
    }
    return SLOWEST * RATIO ** (BINS - 2);
  }
}
