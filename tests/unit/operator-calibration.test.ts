import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../src/core/errors.js';
import { JOINT_COUNT } from '../../src/core/skeleton/joints.js';
import { calibrateThresholds } from '../../src/pipeline/operator-calibration.js';

/** n frames of scores: every joint at `level`, joint `odd` following `oddScores(f)`. */
function take(n: number, level: number, odd = -1, oddScores: (f: number) => number = () => level): Float32Array[] {
  return Array.from({ length: n }, (_, f) => {
    const s = new Float32Array(JOINT_COUNT).fill(level);
    if (odd >= 0) s[odd] = oddScores(f);
    return s;
  });
}

const flaggedShare = (scores: Float32Array[], thr: ArrayLike<number>): number =>
  scores.filter((s) => s.some((v, j) => v >= thr[j]!)).length / scores.length;

describe('calibrateThresholds', () => {
  const base = new Array<number>(JOINT_COUNT).fill(1);

  it('leaves the thresholds alone when the take already passes', () => {
    const r = calibrateThresholds(take(300, 0.5), base);
    expect(r.thresholds).toEqual(base);
    expect(r.raised).toEqual([]);
    expect(r.before).toBe(0);
    expect(r.after).toBe(0);
  });

  it('raises only the joint this operator moves oddly, just enough for the target rate', () => {
    // Joint 6 (ElbowLeft) goes over the model's threshold in 40% of the frames, up to 3x.
    const scores = take(500, 0.3, 6, (f) => (f % 5 < 2 ? 1 + (f % 50) / 25 : 0.4));
    const r = calibrateThresholds(scores, base, { targetRate: 0.02 });
    expect(r.before).toBeCloseTo(0.4, 5);
    expect(r.raised).toEqual([6]);
    expect(r.after).toBeLessThanOrEqual(0.02);
    expect(flaggedShare(scores, r.thresholds)).toBe(r.after);
    // No higher than needed: a little lower and more than 2% are flagged again.
    const lower = r.thresholds.slice();
    lower[6] = lower[6]! * 0.97;
    expect(flaggedShare(scores, lower)).toBeGreaterThan(0.02);
    for (let j = 0; j < JOINT_COUNT; j++) if (j !== 6) expect(r.thresholds[j]).toBe(1);
  });

  it('lets a take whose scores sit exactly at the thresholds pass', () => {
    const r = calibrateThresholds(take(200, 1), base);
    expect(r.before).toBe(1);
    expect(r.after).toBe(0);
    expect(r.raised).toHaveLength(JOINT_COUNT);
    for (const v of r.thresholds) expect(v).toBeLessThan(1.01);
  });

  it('never lowers a threshold below the one in use', () => {
    const scores = take(200, 0.1, 3, (f) => (f % 2 ? 5 : 0));
    const high = base.map((v, j) => (j === 3 ? 10 : v));
    const r = calibrateThresholds(scores, high);
    expect(r.thresholds).toEqual(high);
  });

  it('with a target of 0 lets even the take\'s peak pass', () => {
    const scores = take(200, 0.2, 10, (f) => 1 + f / 100);
    const r = calibrateThresholds(scores, base, { targetRate: 0 });
    expect(r.after).toBe(0);
    expect(r.thresholds[10]).toBeGreaterThan(2.99);
  });

  it('refuses a take too short to say anything, and bad numbers, naming the field', () => {
    expect(() => calibrateThresholds(take(100, 0.5), base)).toThrow(DecorumError);
    try {
      calibrateThresholds(take(100, 0.5), base);
    } catch (e) {
      expect((e as DecorumError).message).toMatch(/at least 150/);
    }
    const bad = take(200, 0.5);
    bad[42]![7] = NaN;
    expect(() => calibrateThresholds(bad, base)).toThrow(/not a number/);
    expect(() => calibrateThresholds(take(200, 0.5), base.slice(0, 24))).toThrow(/25 values/);
    expect(() => calibrateThresholds(take(200, 0.5), base, { targetRate: 1 })).toThrow(/target rate/);
  });
});
