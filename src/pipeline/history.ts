import { FEATURE_SIZE } from '../core/skeleton/joints.js';

/**
 * The last few poses (75 features each) in a fixed ring, so an hour of live frames allocates nothing.
 * Index 0 is the newest.
 */
export class PoseHistory {
  private readonly buf: Float64Array;
  private head = 0;
  private count = 0;

  constructor(readonly capacity: number) {
    this.buf = new Float64Array(Math.max(1, capacity) * FEATURE_SIZE);
  }

  get length(): number {
    return this.count;
  }

  clear(): void {
    this.count = 0;
    this.head = 0;
  }

  push(pose: ArrayLike<number>): void {
    this.head = (this.head + 1) % this.capacity;
    const o = this.head * FEATURE_SIZE;
    for (let c = 0; c < FEATURE_SIZE; c++) this.buf[o + c] = pose[c]!;
    this.count = Math.min(this.capacity, this.count + 1);
  }

  /** The pose `age` frames back (0 = newest); a view that the next push overwrites. */
  get(age: number): Float64Array {
    if (age < 0 || age >= this.count) throw new RangeError(`no pose ${age} frames back (have ${this.count})`);
    const slot = (this.head - age + this.capacity * 2) % this.capacity;
    return this.buf.subarray(slot * FEATURE_SIZE, (slot + 1) * FEATURE_SIZE);
  }

  /**
   * The newest `frames` poses, oldest first, into out (frames * 75); when fewer are held, the oldest
   * held pose repeats at the start (edge padding).
   */
  window(frames: number, out: Float32Array): Float32Array {
    if (this.count === 0) throw new RangeError('empty history');
    for (let k = 0; k < frames; k++) {
      const age = Math.min(this.count - 1, frames - 1 - k);
      out.set(this.get(age), k * FEATURE_SIZE);
    }
    return out;
  }

  /**
   * window(frames, out) as it would be after push(pose), without pushing: the caller pushes once the
   * window has been used (the live pipeline, so a frame it refuses leaves the history as it was).
   */
  windowWith(frames: number, pose: ArrayLike<number>, out: Float32Array): Float32Array {
    const count = Math.min(this.capacity, this.count + 1);
    for (let k = 0; k < frames; k++) {
      const age = Math.min(count - 1, frames - 1 - k);
      if (age === 0) for (let c = 0; c < FEATURE_SIZE; c++) out[k * FEATURE_SIZE + c] = pose[c]!;
      else out.set(this.get(age - 1), k * FEATURE_SIZE);
    }
    return out;
  }
}
