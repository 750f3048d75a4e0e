import { FEATURE_SIZE } from '../core/index.js';

/**
 * The last few poses (75 features each, or `width` values a frame: the 25 measured flags beside them) in
 * a fixed ring, so an hour of live frames allocates nothing. Index 0 is the newest.
 */
export class PoseHistory {
  private readonly buf: Float64Array;
  private head = 0;
  private count = 0;

  constructor(
    readonly capacity: number,
    readonly width: number = FEATURE_SIZE,
  ) {
    this.buf = new Float64Array(Math.max(1, capacity) * width);
  }

  get length(): number {
    return this.count;
  }

  /** Becomes a copy of `other` (same capacity and width): a checkpoint to go back to. */
  copyFrom(other: PoseHistory): void {
    if (other.capacity !== this.capacity || other.width !== this.width) throw new RangeError('history shapes differ');
    this.buf.set(other.buf);
    this.head = other.head;
    this.count = other.count;
  }

  clear(): void {
    this.count = 0;
    this.head = 0;
  }

  push(pose: ArrayLike<number>): void {
    this.head = (this.head + 1) % this.capacity;
    const W = this.width;
    const o = this.head * W;
    for (let c = 0; c < W; c++) this.buf[o + c] = pose[c]!;
    this.count = Math.min(this.capacity, this.count + 1);
  }

  /** The pose `age` frames back (0 = newest); a view that the next push overwrites. */
  get(age: number): Float64Array {
    if (age < 0 || age >= this.count) throw new RangeError(`no pose ${age} frames back (have ${this.count})`);
    const slot = (this.head - age + this.capacity * 2) % this.capacity;
    return this.buf.subarray(slot * this.width, (slot + 1) * this.width);
  }

  /**
   * The newest `frames` poses, oldest first, into out (frames * 75); when fewer are held, the oldest
   * held pose repeats at the start (edge padding).
   */
  window<T extends Float32Array | Uint8Array>(frames: number, out: T): T {
    if (this.count === 0) throw new RangeError('empty history');
    for (let k = 0; k < frames; k++) {
      const age = Math.min(this.count - 1, frames - 1 - k);
      out.set(this.get(age), k * this.width);
    }
    return out;
  }

  /**
   * window(frames, out) as it would be after push(pose), without pushing: the caller pushes once the
   * window has been used (the live pipeline, so a frame it refuses leaves the history as it was).
   */
  windowWith<T extends Float32Array | Uint8Array>(frames: number, pose: ArrayLike<number>, out: T): T {
    const count = Math.min(this.capacity, this.count + 1);
    const W = this.width;
    for (let k = 0; k < frames; k++) {
      const age = Math.min(count - 1, frames - 1 - k);
      if (age === 0) for (let c = 0; c < W; c++) out[k * W + c] = pose[c]!;
      else out.set(this.get(age - 1), k * W);
    }
    return out;
  }
}
