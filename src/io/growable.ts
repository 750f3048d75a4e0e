/** Append-only typed arrays, for readers that do not know the frame count until the end. */
type TypedCtor<A> = { new (n: number): A };

class Growable<A extends Float32Array | Float64Array | Int32Array> {
  data: A;
  length = 0;
  constructor(
    private readonly ctor: TypedCtor<A>,
    capacity = 1024,
  ) {
    this.data = new ctor(capacity);
  }
  /** Makes room for n more values and returns the offset to write them at. */
  reserve(n: number): number {
    const need = this.length + n;
    if (need > this.data.length) {
      const next = new this.ctor(Math.max(need, this.data.length * 2));
      next.set(this.data.subarray(0, this.length) as never);
      this.data = next;
    }
    const at = this.length;
    this.length = need;
    return at;
  }
  push(v: number): void {
    const at = this.reserve(1); // before reading this.data: reserve may replace it
    this.data[at] = v;
  }
  /** A view of the values written so far. */
  view(): A {
    return this.data.subarray(0, this.length) as A;
  }
}

export class GrowableFloat32 extends Growable<Float32Array> {
  constructor(capacity?: number) {
    super(Float32Array, capacity);
  }
}
export class GrowableFloat64 extends Growable<Float64Array> {
  constructor(capacity?: number) {
    super(Float64Array, capacity);
  }
}
export class GrowableInt32 extends Growable<Int32Array> {
  constructor(capacity?: number) {
    super(Int32Array, capacity);
  }
}
