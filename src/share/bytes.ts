import { DecorumError } from '../core/index.js';

/**
 * Growable byte buffer with LEB128 varints and zig-zag signed varints: small deltas take one byte,
 * which is what makes predictive coding pay off before deflate even starts.
 */
export class ByteWriter {
  private buf = new Uint8Array(1024);
  private n = 0;

  get length(): number {
    return this.n;
  }

  private room(k: number): void {
    if (this.n + k <= this.buf.length) return;
    const next = new Uint8Array(Math.max(this.buf.length * 2, this.n + k));
    next.set(this.buf.subarray(0, this.n));
    this.buf = next;
  }

  byte(v: number): void {
    this.room(1);
    this.buf[this.n++] = v & 0xff;
  }

  /** Unsigned integer in [0, 2^32). */
  uvar(v: number): void {
    if (!Number.isInteger(v) || v < 0 || v > 0xffffffff) throw new RangeError(`uvar out of range: ${v}`);
    this.room(5);
    while (v >= 0x80) {
      this.buf[this.n++] = (v & 0x7f) | 0x80;
      v = Math.floor(v / 128);
    }
    this.buf[this.n++] = v;
  }

  /** Signed integer in [-2^31, 2^31), zig-zag coded so small magnitudes of either sign stay short. */
  svar(v: number): void {
    if (!Number.isInteger(v) || v < -0x80000000 || v > 0x7fffffff) throw new RangeError(`svar out of range: ${v}`);
    this.uvar(v >= 0 ? v * 2 : -v * 2 - 1);
  }

  bytes(b: Uint8Array): void {
    this.room(b.length);
    this.buf.set(b, this.n);
    this.n += b.length;
  }

  u32(v: number): void {
    this.room(4);
    this.buf[this.n++] = v >>> 24;
    this.buf[this.n++] = (v >>> 16) & 0xff;
    this.buf[this.n++] = (v >>> 8) & 0xff;
    this.buf[this.n++] = v & 0xff;
  }

  finish(): Uint8Array {
    return this.buf.slice(0, this.n);
  }
}

/** Bounds-checked reader: every read past the end or malformed varint is a DecorumError naming the field. */
export class ByteReader {
  private p = 0;
  constructor(private readonly buf: Uint8Array) {}

  get offset(): number {
    return this.p;
  }
  get remaining(): number {
    return this.buf.length - this.p;
  }

  private fail(field: string, what: string): never {
    throw new DecorumError(`the link is damaged (${what} at byte ${this.p})`, { field });
  }

  byte(field: string): number {
    if (this.p >= this.buf.length) this.fail(field, 'data ends early');
    return this.buf[this.p++]!;
  }

  uvar(field: string): number {
    let v = 0;
    let mul = 1;
    for (let i = 0; i < 5; i++) {
      const b = this.byte(field);
      v += (b & 0x7f) * mul;
      if (!(b & 0x80)) {
        if (v > 0xffffffff) this.fail(field, 'number too large');
        return v;
      }
      mul *= 128;
    }
    return this.fail(field, 'number too long');
  }

  svar(field: string): number {
    const u = this.uvar(field);
    return u % 2 === 0 ? u / 2 : -(u + 1) / 2;
  }

  /** A uvar that must lie in [lo, hi]. */
  uvarIn(field: string, lo: number, hi: number): number {
    const v = this.uvar(field);
    if (v < lo || v > hi) throw new DecorumError(`the link is damaged (${v} is outside ${lo}..${hi})`, { field });
    return v;
  }

  bytes(field: string, n: number): Uint8Array {
    if (n > this.remaining) this.fail(field, 'data ends early');
    const out = this.buf.subarray(this.p, this.p + n);
    this.p += n;
    return out;
  }
}
