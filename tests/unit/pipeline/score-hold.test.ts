import { describe, expect, it } from 'vitest';
import { JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { ScoreHold } from '../../../src/pipeline/score-hold.js';
import type { HeldFrame } from '../../../src/pipeline/score-hold.js';

/** Deterministic pseudo-random scores: frames x 25; null rows (nobody tracked) where gap(i). */
function scores(frames: number, seed: number, gap: (i: number) => boolean = () => false): (Float32Array | null)[] {
  let s = seed;
  const next = (): number => (s = (s * 1103515245 + 12345) >>> 0) / 2 ** 32;
  return Array.from({ length: frames }, (_, i) => (gap(i) ? null : Float32Array.from({ length: JOINT_COUNT }, next)));
}

/** Brute force: each joint's highest over [i - H + 1, i + A], inside i's stretch of tracked frames. */
function want(raw: (Float32Array | null)[], i: number, H: number, A: number): number[] | null {
  if (!raw[i]) return null;
  let lo = i;
  while (lo > Math.max(0, i - H + 1) && raw[lo - 1]) lo--;
  let hi = i;
  while (hi < Math.min(raw.length - 1, i + A) && raw[hi + 1]) hi++;
  return Array.from({ length: JOINT_COUNT }, (_, j) => Math.max(...raw.slice(lo, hi + 1).map((r) => r![j]!)));
}

function run(raw: (Float32Array | null)[], H: number, A: number): { out: HeldFrame<number>[]; firstAt: number } {
  const hold = new ScoreHold<number>(H, A);
  const out: HeldFrame<number>[] = [];
  let firstAt = -1;
  raw.forEach((row, i) => {
    const r = hold.push(row ? i : null, row);
    if (r) {
      if (firstAt < 0) firstAt = i;
      out.push(r);
    }
  });
  out.push(...hold.flush());
  return { out, firstAt };
}

describe('score hold', () => {
  it('gives each joint its highest score over the last H frames and the next A, as a brute force does', () => {
    for (const [H, A] of [
      [1, 0],
      [2, 0],
      [15, 0],
      [1, 3],
      [15, 10],
      [4, 12],
    ] as const) {
      const raw = scores(80, H * 31 + A);
      const { out, firstAt } = run(raw, H, A);
      expect(out.length).toBe(raw.length);
      // Frame i comes out when frame i + A goes in.
      expect(firstAt).toBe(Math.min(A, raw.length - 1));
      out.forEach((f, i) => {
        expect(f.item).toBe(i);
        expect(Array.from(f.scores!), `H ${H} A ${A} frame ${i}`).toEqual(want(raw, i, H, A));
      });
    }
  });

  it('never holds across a gap in tracking, either way', () => {
    const gap = (i: number): boolean => (i >= 20 && i < 23) || i === 40;
    const raw = scores(60, 7, gap);
    const { out } = run(raw, 15, 10);
    out.forEach((f, i) => {
      if (gap(i)) {
        expect(f.item).toBeNull();
        expect(f.scores).toBeNull();
      } else expect(Array.from(f.scores!), `frame ${i}`).toEqual(want(raw, i, 15, 10));
    });
    // A high score just after the gap does not reach back before it.
    const spike = scores(30, 3, (i) => i === 10);
    spike[11]!.fill(100);
    const before = run(spike, 15, 10).out[9]!.scores!;
    expect(Math.max(...before)).toBeLessThan(100);
  });

  it('holds each of `width` scores on its own (the pipeline carries the masked and the raw scores)', () => {
    const W = 2 * JOINT_COUNT;
    const hold = new ScoreHold<number>(3, 1, W);
    const rows = Array.from({ length: 6 }, (_, i) =>
      Float32Array.from({ length: W }, (_, c) => ((i * 7 + c * 3) % 11) / 10),
    );
    const out: HeldFrame<number>[] = [];
    rows.forEach((r, i) => {
      const f = hold.push(i, r);
      if (f) out.push(f);
    });
    out.push(...hold.flush());
    expect(out.length).toBe(rows.length);
    out.forEach((f, i) => {
      expect(f.scores!.length).toBe(W);
      for (let c = 0; c < W; c++) {
        const span = rows.slice(Math.max(0, i - 2), Math.min(rows.length, i + 2)).map((r) => r[c]!);
        expect(f.scores![c], `frame ${i} score ${c}`).toBe(Math.max(...span));
      }
    });
    for (const bad of [0, -2, 1.5]) expect(() => new ScoreHold(3, 1, bad)).toThrow(RangeError);
  });

  it('forgets everything on reset, frames still waiting included', () => {
    const hold = new ScoreHold<number>(10, 3);
    for (let i = 0; i < 5; i++) hold.push(i, new Float32Array(JOINT_COUNT).fill(9));
    hold.reset();
    expect(hold.flush()).toEqual([]);
    const low = new Float32Array(JOINT_COUNT).fill(0.5);
    for (let i = 0; i < 3; i++) expect(hold.push(i, low)).toBeNull();
    const f = hold.push(3, low)!;
    expect(f.item).toBe(0);
    expect([...f.scores!]).toEqual([...low]);
  });

  it('refuses a hold or lookahead that is not a whole number of frames', () => {
    for (const bad of [0, -1, 2.5, Number.NaN]) expect(() => new ScoreHold(bad)).toThrow(RangeError);
    for (const bad of [-1, 2.5, Number.NaN]) expect(() => new ScoreHold(5, bad)).toThrow(RangeError);
  });
});
