/**
 * Small bounded statistics for the live overlay and the playout delay: a fixed ring of recent samples
 * (percentiles) and an events-per-second meter. Bounded by construction, so hours of use cost nothing.
 */
export class RecentSamples {
  private readonly values: Float64Array;
  private readonly times: Float64Array;
  private head = 0;
  count = 0;

  constructor(
    readonly capacity: number,
    private readonly maxAgeMs = Number.POSITIVE_INFINITY,
  ) {
    this.values = new Float64Array(capacity);
    this.times = new Float64Array(capacity);
  }

  push(v: number, at = 0): void {
    if (!Number.isFinite(v)) return;
    this.values[this.head] = v;
    this.times[this.head] = at;
    this.head = (this.head + 1) % this.capacity;
    this.count = Math.min(this.count + 1, this.capacity);
  }

  clear(): void {
    this.count = 0;
    this.head = 0;
  }

  /** The q-quantile (0..1) of the samples no older than maxAgeMs at `now`; NaN when there are none. */
  quantile(q: number, now = 0): number {
    const kept: number[] = [];
    for (let k = 0; k < this.count; k++) {
      const i = (this.head - 1 - k + this.capacity) % this.capacity;
      if (now - this.times[i]! <= this.maxAgeMs) kept.push(this.values[i]!);
    }
    if (!kept.length) return Number.NaN;
    kept.sort((a, b) => a - b);
    const pos = Math.min(kept.length - 1, Math.max(0, q * (kept.length - 1)));
    const lo = Math.floor(pos);
    const hi = Math.min(kept.length - 1, lo + 1);
    return kept[lo]! + (pos - lo) * (kept[hi]! - kept[lo]!);
  }
}

/** Events per second over the last `windowMs`. */
export class RateMeter {
  private readonly stamps: Float64Array;
  private head = 0;
  private count = 0;

  constructor(
    private readonly windowMs = 2000,
    capacity = 512,
  ) {
    this.stamps = new Float64Array(capacity);
  }

  tick(at: number): void {
    this.stamps[this.head] = at;
    this.head = (this.head + 1) % this.stamps.length;
    this.count = Math.min(this.count + 1, this.stamps.length);
  }

  rate(now: number): number {
    let n = 0;
    let oldest = now;
    for (let k = 0; k < this.count; k++) {
      const t = this.stamps[(this.head - 1 - k + this.stamps.length) % this.stamps.length]!;
      if (now - t > this.windowMs) break;
      n++;
      oldest = t;
    }
    if (n < 2) return 0;
    return ((n - 1) * 1000) / Math.max(1, now - oldest);
  }
}

/** Rate of a growing counter (e.g. frames delivered) over the last `windowMs`. */
export class CounterRate {
  private readonly t: Float64Array;
  private readonly v: Float64Array;
  private head = 0;
  private count = 0;

  constructor(
    private readonly windowMs = 2000,
    capacity = 256,
  ) {
    this.t = new Float64Array(capacity);
    this.v = new Float64Array(capacity);
  }

  push(at: number, value: number): void {
    this.t[this.head] = at;
    this.v[this.head] = value;
    this.head = (this.head + 1) % this.t.length;
    this.count = Math.min(this.count + 1, this.t.length);
  }

  /** Per second; 0 without two samples in the window. */
  rate(now: number): number {
    const n = this.t.length;
    const last = (this.head - 1 + n) % n;
    if (this.count < 2 || now - this.t[last]! > this.windowMs) return 0;
    let first = last;
    for (let k = 1; k < this.count; k++) {
      const i = (this.head - 1 - k + n) % n;
      if (now - this.t[i]! > this.windowMs) break;
      first = i;
    }
    const dt = this.t[last]! - this.t[first]!;
    return dt > 0 ? ((this.v[last]! - this.v[first]!) * 1000) / dt : 0;
  }
}
