import { JOINT_COUNT } from '../core/index.js';

/** A frame leaving the hold: what was pushed with it, and its held scores (null: nobody tracked). */
export interface HeldFrame<T> {
  item: T | null;
  scores: Float32Array | null;
}

/**
 * Peak hold of the autoencoder's per-joint scores, with an optional lookahead. A frame's held score is
 * each joint's highest over the `frames` frames up to it (itself included) and the `ahead` frames after
 * it, within one stretch of tracking: a gap restarts it, as it restarts the autoencoder's window.
 *
 * Why both sides: the autoencoder rates a frame from the 30 before it, so its error rises only once the
 * hand is near the face and fades a few frames after the hand leaves. The hold keeps the arm unsuitable
 * on its way back; the lookahead catches the reach, which looks like any polite arm raise until its last
 * few frames. The lookahead is a display delay: frame t comes out when frame t + ahead goes in.
 * The calibration applies the same window (models/train/reliability.py, `hold_scores`), so thresholds
 * and scores agree.
 */
export class ScoreHold<T> {
  /** Ring of the last frames + ahead frames pushed: scores, items, tracked or not. */
  private readonly cap: number;
  private readonly ring: Float32Array;
  private readonly items: (T | null)[];
  private readonly tracked: Uint8Array;
  /** Frames pushed since the reset, and frames emitted. */
  private pushed = 0;
  private emitted = 0;

  /**
   * `ahead` is also how many frames a pushed frame waits before it comes out; `width`: scores per frame,
   * each held on its own (the pipeline's: the masked and the raw scores of each joint, HELD_WIDTH).
   */
  constructor(
    readonly frames: number,
    readonly ahead = 0,
    readonly width = JOINT_COUNT,
  ) {
    if (!Number.isInteger(frames) || frames < 1)
      throw new RangeError(`score hold: ${frames} is not a positive whole number of frames`);
    if (!Number.isInteger(ahead) || ahead < 0)
      throw new RangeError(`score hold: a lookahead of ${ahead} is not a whole number of frames`);
    this.cap = frames + ahead;
    if (!Number.isInteger(width) || width < 1)
      throw new RangeError(`score hold: ${width} is not a positive whole number of scores`);
    this.ring = new Float32Array(this.cap * width);
    this.items = new Array<T | null>(this.cap).fill(null);
    this.tracked = new Uint8Array(this.cap);
  }

  reset(): void {
    this.pushed = 0;
    this.emitted = 0;
    this.items.fill(null);
  }

  /**
   * The next frame in: its item and scores (width), or nulls when nobody is tracked. Returns the frame
   * `ahead` frames before it, now that its window is complete, or null while the first frames fill it.
   */
  push(item: T | null, scores: ArrayLike<number> | null): HeldFrame<T> | null {
    const slot = this.pushed % this.cap;
    this.items[slot] = item;
    this.tracked[slot] = scores ? 1 : 0;
    if (scores) for (let j = 0; j < this.width; j++) this.ring[slot * this.width + j] = scores[j]!;
    this.pushed++;
    return this.pushed - this.emitted > this.ahead ? this.emit() : null;
  }

  /** The frames still waiting (the last `ahead`), their lookahead cut at the last frame pushed. */
  flush(): HeldFrame<T>[] {
    const out: HeldFrame<T>[] = [];
    while (this.emitted < this.pushed) out.push(this.emit());
    return out;
  }

  private emit(): HeldFrame<T> {
    const t = this.emitted++;
    const slot = t % this.cap;
    const item = this.items[slot]!;
    if (!this.tracked[slot]) return { item, scores: null };
    const held = this.ring.slice(slot * this.width, (slot + 1) * this.width);
    // Back to the frame (frames - 1) before, forward to the newest within ahead, stopping at a gap.
    for (let s = t - 1; s >= Math.max(0, t - this.frames + 1) && this.merge(s, held); s--);
    for (let s = t + 1; s <= Math.min(this.pushed - 1, t + this.ahead) && this.merge(s, held); s++);
    return { item, scores: held };
  }

  /** Raises `held` to frame s's scores; false when s is untracked (the stretch ends there). */
  private merge(s: number, held: Float32Array): boolean {
    const slot = s % this.cap;
    if (!this.tracked[slot]) return false;
    const o = slot * this.width;
    for (let j = 0; j < this.width; j++) {
      const v = this.ring[o + j]!;
      if (v > held[j]!) held[j] = v;
    }
    return true;
  }
}
