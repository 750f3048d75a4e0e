import { describe, expect, it } from 'vitest';
import { JOINT_COUNT } from '../../src/core/skeleton/joints.js';
import { ScoreHold } from '../../src/pipeline/score-hold.js';

/** Deterministic pseudo-random scores: frames x 25. */
function scores(frames: number, seed: number): Float32Array[] {
  let s = seed;
  const next = (): number => ((s = (s * 1103515245 + 12345) >>> 0) / 2 ** 32);
  return Array.from({ length: frames }, () => Float32Array.from({ length: JOINT_COUNT }, next));
}

describe('score hold', () => {
  it('gives each joint its highest score over the last H frames, as a brute force does', () => {
    for (const H of [1, 2, 7, 15]) {
      const raw = scores(80, H);
      const hold = new ScoreHold(H);
      raw.forEach((row, i) => {
        const got = row.slice();
        hold.apply(got);
        for (let j = 0; j < JOINT_COUNT; j++) {
          let want = -Infinity;
          for (let k = Math.max(0, i - H + 1); k <= i; k++) want = Math.max(want, raw[k]![j]!);
          expect(got[j], `H ${H} frame ${i} joint ${j}`).toBe(want);
        }
      });
    }
  });

  it('forgets everything on reset (a gap in tracking)', () => {
    const hold = new ScoreHold(10);
    const high = new Float32Array(JOINT_COUNT).fill(9);
    hold.apply(high.slice());
    hold.reset();
    const low = new Float32Array(JOINT_COUNT).fill(0.5);
    const got = low.slice();
    hold.apply(got);
    expect([...got]).toEqual([...low]);
  });

  it('refuses a hold that is not a positive whole number of frames', () => {
    for (const bad of [0, -1, 2.5, Number.NaN]) expect(() => new ScoreHold(bad)).toThrow(RangeError);
  });
});
