import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { calibrateThresholds } from '../../../src/pipeline/operator-calibration.js';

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
    expect(r).toEqual({ thresholds: base, before: 0, after: 0, raised: [], frames: 300, percentile: 0 });
  });

  it('leaves them alone too when some frames are flagged but no more than the target rate', () => {
    // Joint 6 over its threshold (at 2.5) in 4 of 400 frames: 1%, under the 2% target.
    const scores = take(400, 0.3, 6, (f) => (f % 100 === 7 ? 2.5 : 0.3));
    const high = base.map((v, j) => (j === 6 ? 2 : v));
    const r = calibrateThresholds(scores, high, { targetRate: 0.02 });
    expect(r).toEqual({ thresholds: high, before: 0.01, after: 0.01, raised: [], frames: 400, percentile: 0 });
    // One more frame over it and the same take is lifted.
    scores[123]![6] = 2.5;
    scores[124]![6] = 2.5;
    scores[125]![6] = 2.5;
    scores[126]![6] = 2.5;
    scores[127]![6] = 2.5;
    expect(calibrateThresholds(scores, high, { targetRate: 0.02 }).raised).toEqual([6]);
  });

  it('raises only the joint this operator moves oddly, just enough for the target rate', () => {
    // Joint 6 (ElbowLeft) goes over the model's threshold in 40% of the frames, up to 3x.
    const scores = take(500, 0.3, 6, (f) => (f % 5 < 2 ? 1 + (f % 50) / 25 : 0.4));
    const r = calibrateThresholds(scores, base, { targetRate: 0.02 });
    expect(r.before).toBeCloseTo(0.4, 5);
    expect(r.raised).toEqual([6]);
    // Its scores over 1 are 1 + k/25 for k in {0, 1, 5, 6, ..., 45, 46}, 10 frames each: 2% of 500 frames
    // is the 10 at the peak (2.84), so the lift lands just above the next value, 2.8 (0.1% above it,
    // as calibrateThresholds puts a raised joint), leaving exactly those 10 flagged.
    const next = Math.fround(1 + 45 / 25);
    expect(r.thresholds[6]).toBeCloseTo(next * 1.001, 5);
    expect(r.after).toBe(0.02);
    expect(r.frames).toBe(500);
    // The percentile that lift is: 2.8 / 1.001 interpolated between the sorted values 2.64 (k = 41, index
    // 479) and 2.8 (index 480) of the 500.
    const prev = Math.fround(1 + 41 / 25);
    expect(r.percentile).toBeCloseTo((100 * (479 + (next / 1.001 - prev) / (next - prev))) / 499, 4);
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

  it("with a target of 0 lets even the take's peak pass", () => {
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
