import type { Random } from '../core/index.js';

/**
 * Time curves for the generator. Every transition uses minimum-jerk easing (zero velocity and
 * acceleration at both ends), which is how people move between poses and keeps every scenario C2.
 */
export const clamp = (x: number, lo: number, hi: number): number => (x < lo ? lo : Math.min(x, hi));

/** Minimum-jerk easing of x in [0,1]: 10x^3 - 15x^4 + 6x^5. */
export function smoother(x: number): number {
  const u = clamp(x, 0, 1);
  return u * u * u * (u * (6 * u - 15) + 10);
}

/** 0 until a, 1 from b on, minimum-jerk in between. */
export function ramp(t: number, a: number, b: number): number {
  if (t <= a) return 0;
  if (t >= b) return 1;
  return smoother((t - a) / (b - a));
}

/**
 * 0 outside the open interval (t0, t3), rising to 1 on [t1, t2]. Strictly positive inside (t0, t3), so
 * "the behaviour has an effect" and "the envelope is above zero" are the same frames.
 */
export function envelope(t: number, t0: number, t1: number, t2: number, t3: number): number {
  if (t <= t0 || t >= t3) return 0;
  if (t < t1) return ramp(t, t0, t1);
  if (t > t2) return 1 - ramp(t, t2, t3);
  return 1;
}

/** A smooth bump on (a, b): 0 outside, 1 at the middle, sin^2 shaped. */
export function bump(t: number, a: number, b: number): number {
  if (t <= a || t >= b) return 0;
  const s = Math.sin((Math.PI * (t - a)) / (b - a));
  return s * s;
}

/**
 * Smooth, aperiodic noise in about [-1, 1]: three sines with incommensurate frequencies and random
 * phases. Infinitely smooth, cheap, and the same for a given Random state.
 */
export class Wobble {
  private readonly f: number[];
  private readonly p: number[];
  private static readonly A = [0.62, 0.28, 0.14];
  constructor(rng: Random, hz: number) {
    this.f = [1, 2.13, 3.71].map((r) => 2 * Math.PI * hz * r * rng.uniform(0.85, 1.15));
    this.p = [0, 0, 0].map(() => rng.uniform(0, 2 * Math.PI));
  }
  at(t: number): number {
    let s = 0;
    for (let i = 0; i < 3; i++) s += Wobble.A[i]! * Math.sin(this.f[i]! * t + this.p[i]!);
    return s;
  }
}

/**
 * A piecewise-constant target that glides between values with minimum-jerk easing: used for weight
 * shifts and idle head turns (hold a while, move, hold).
 */
export class Glide {
  private readonly times: number[] = [];
  private readonly values: number[] = [];
  private readonly moves: number[] = [];
  /** `next` gives (hold seconds, move seconds, new value) after each hold. */
  constructor(duration: number, first: number, next: (prev: number) => [number, number, number]) {
    let t = 0;
    let v = first;
    this.times.push(0);
    this.values.push(v);
    this.moves.push(0);
    while (t < duration + 1) {
      const [hold, move, value] = next(v);
      t += hold;
      this.times.push(t);
      this.moves.push(move);
      this.values.push(value);
      t += move;
      v = value;
    }
  }
  /** Last segment looked up: frames ask for times in order, so the search starts there. */
  private cursor = 0;
  at(t: number): number {
    let k = this.cursor;
    while (k + 1 < this.times.length && this.times[k + 1]! <= t) k++;
    while (k > 0 && this.times[k]! > t) k--;
    this.cursor = k;
    const v = this.values[k]!;
    if (k === 0 || this.moves[k]! <= 0) return v;
    const u = (t - this.times[k]!) / this.moves[k]!;
    if (u >= 1) return v;
    const from = this.values[k - 1]!;
    return from + (v - from) * smoother(u);
  }
}
