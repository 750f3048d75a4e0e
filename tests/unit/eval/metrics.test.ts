import { describe, expect, it } from 'vitest';
import { Random } from '../../../src/core/random.js';
import { cohensKappa, disagreements, partKappas } from '../../../src/eval/agreement.js';
import { confusion, metrics } from '../../../src/eval/confusion.js';
import { evaluateScores } from '../../../src/eval/evaluate.js';
import { frameScores, partScores } from '../../../src/eval/frame-score.js';
import { mannWhitneyAuc, pickThreshold, rocCurve, rocToCsv } from '../../../src/eval/roc.js';
import { partMask, type LabelFile } from '../../../src/labels/label-file.js';
import { J, JOINT_COUNT, PART_NAMES } from '../../../src/core/skeleton/joints.js';

describe('confusion and metrics', () => {
  it('counts a hand-worked case', () => {
    const c = confusion([1, 1, 0, 0, 1, 0], [1, 0, 0, 1, 1, 0]);
    expect(c).toEqual({ tp: 2, fp: 1, tn: 2, fn: 1 });
    const m = metrics(c);
    expect(m.recall).toBeCloseTo(2 / 3, 12);
    expect(m.precision).toBeCloseTo(2 / 3, 12);
    expect(m.accuracy).toBeCloseTo(4 / 6, 12);
    expect(m.falsePositiveRate).toBeCloseTo(1 / 3, 12);
    // Excluded frames are not counted.
    expect(confusion([1, 1, 0], [1, 0, 0], [1, 0, 1])).toEqual({ tp: 1, fp: 0, tn: 1, fn: 0 });
  });

  it('gives null, not NaN, where a ratio is undefined', () => {
    const m = metrics(confusion([0, 0], [0, 0]));
    expect(m.recall).toBeNull();
    expect(m.precision).toBeNull();
    expect(m.accuracy).toBe(1);
    expect(metrics({ tp: 0, fp: 0, tn: 0, fn: 0 }).accuracy).toBeNull();
  });
});

describe('ROC and AUC', () => {
  it('matches the hand-worked curve of a four-frame case', () => {
    const roc = rocCurve([0.1, 0.4, 0.35, 0.8], [0, 0, 1, 1]);
    expect(roc.points.map((p) => [p.threshold, p.fpr, p.tpr])).toEqual([
      [Infinity, 0, 0],
      [0.8, 0, 0.5],
      [0.4, 0.5, 0.5],
      [0.35, 0.5, 1],
      [0.1, 1, 1],
    ]);
    expect(roc.auc).toBe(0.75);
    expect(mannWhitneyAuc([0.1, 0.4, 0.35, 0.8], [0, 0, 1, 1])).toBe(0.75);
  });

  it('makes tied scores one diagonal step, counting ties half', () => {
    const roc = rocCurve([0.5, 0.5, 0.5, 0.2], [1, 0, 1, 0]);
    expect(roc.points.map((p) => [p.fpr, p.tpr])).toEqual([
      [0, 0],
      [0.5, 1],
      [1, 1],
    ]);
    expect(roc.auc).toBe(0.75);
    expect(mannWhitneyAuc([0.5, 0.5, 0.5, 0.2], [1, 0, 1, 0])).toBe(0.75);
    // All tied: chance.
    expect(rocCurve([1, 1, 1, 1], [1, 0, 0, 1]).auc).toBe(0.5);
  });

  it('equals the Mann-Whitney statistic on random data with many ties, and skips NaN scores', () => {
    const rnd = new Random(7);
    for (let trial = 0; trial < 20; trial++) {
      const n = rnd.int(2, 400);
      const truth = Array.from({ length: n }, () => (rnd.chance(0.4) ? 1 : 0));
      const scores = truth.map((t) => (rnd.chance(0.05) ? NaN : Math.round(rnd.normal(t * 0.8) * 4) / 4));
      const roc = rocCurve(scores, truth);
      const mw = mannWhitneyAuc(scores, truth);
      if (roc.auc === null) expect(mw).toBeNull();
      else expect(roc.auc).toBeCloseTo(mw!, 12);
      const last = roc.points[roc.points.length - 1]!;
      expect(last.tp + last.fp).toBe(scores.filter((s) => !Number.isNaN(s)).length);
    }
    expect(rocCurve([0.3, 0.4], [1, 1]).auc).toBeNull();
  });

  it('picks thresholds by target recall, target precision and Youden J', () => {
    const roc = rocCurve([0.1, 0.4, 0.35, 0.8], [0, 0, 1, 1]);
    expect(pickThreshold(roc, { recall: 1 })?.threshold).toBe(0.35);
    expect(pickThreshold(roc, { recall: 0.5 })?.threshold).toBe(0.8);
    expect(pickThreshold(roc, { precision: 1 })?.threshold).toBe(0.8);
    expect(pickThreshold(roc, { precision: 0.6 })?.threshold).toBe(0.35);
    expect(pickThreshold(roc, { youden: true })?.threshold).toBe(0.8); // J = 0.5 at 0.8 and 0.35: the higher
    expect(pickThreshold(rocCurve([0.9, 0.1], [0, 1]), { precision: 0.9 })).toBeNull();
  });

  it('writes the curve as CSV', () => {
    const csv = rocToCsv(rocCurve([0.2, 0.6], [0, 1]))
      .trimEnd()
      .split('\n');
    expect(csv).toEqual([
      'threshold,fpr,tpr,precision,tp,fp,tn,fn',
      'inf,0,0,,0,0,1,1',
      '0.6,0,1,1,1,0,1,0',
      '0.2,1,1,0.5,1,1,0,0',
    ]);
  });
});

describe('frame score', () => {
  it('is the max over joints of score / threshold, NaN when unscored', () => {
    const thresholds = new Float32Array(JOINT_COUNT).fill(2);
    thresholds[J.HandRight] = 0.5;
    const scores = new Float32Array(3 * JOINT_COUNT).fill(1);
    scores[1 * JOINT_COUNT + J.HandRight] = 1; // 1 / 0.5 = 2
    scores[2 * JOINT_COUNT + J.Head] = NaN;
    const f = frameScores(scores, thresholds);
    expect(f[0]).toBe(2); // HandRight 1/0.5 beats 1/2 elsewhere
    expect(f[1]).toBe(2);
    expect(f[2]).toBeNaN();
    const p = partScores(scores, thresholds);
    expect(p[PART_NAMES.indexOf('right_arm')]).toBe(2);
    expect(p[PART_NAMES.indexOf('head')]).toBe(0.5);
    expect(p[2 * 6 + PART_NAMES.indexOf('head')]).toBeNaN();
    expect(p[2 * 6 + PART_NAMES.indexOf('torso')]).toBe(0.5);
    expect(() => frameScores(scores, new Float32Array(JOINT_COUNT))).toThrow(/must be > 0/);
  });

  it('reads only the joints that can flag their part: a limb root over its threshold is no flagged frame', () => {
    const thresholds = new Float32Array(JOINT_COUNT).fill(1);
    const scores = new Float32Array(JOINT_COUNT).fill(0.5);
    for (const j of [J.HipLeft, J.HipRight, J.ShoulderLeft, J.ShoulderRight]) scores[j] = 9;
    expect(frameScores(scores, thresholds)[0]).toBe(0.5);
    expect(partScores(scores, thresholds)[PART_NAMES.indexOf('left_leg')]).toBe(0.5);
    scores[J.KneeLeft] = 3;
    expect(frameScores(scores, thresholds)[0]).toBe(3);
  });

  it('evaluates scores at a threshold, leaving unscored frames out', () => {
    const { summary, roc } = evaluateScores([NaN, 0.5, 1.5, 2, 0.9, 1], [1, 0, 1, 1, 1, 0], 1);
    expect(summary).toEqual({
      tp: 2,
      fp: 1,
      tn: 1,
      fn: 1,
      recall: 2 / 3,
      precision: 2 / 3,
      accuracy: 0.6,
      auc: roc.auc,
      threshold: 1,
      frames: 5,
      skipped: 1,
    });
    expect(roc.auc).toBeCloseTo(5 / 6, 12); // pairs (pos > neg): 1.5 and 2 beat both; 0.9 beats 0.5 only
  });
});

describe('annotator agreement', () => {
  it("matches the textbook Cohen's kappa cases", () => {
    // 20 yes/yes, 5 A-only, 10 B-only, 15 no/no: po 0.7, pe 0.5, kappa 0.4.
    const mk = (yy: number, yn: number, ny: number, nn: number) => {
      const a = [...Array(yy).fill(1), ...Array(yn).fill(1), ...Array(ny).fill(0), ...Array(nn).fill(0)];
      const b = [...Array(yy).fill(1), ...Array(yn).fill(0), ...Array(ny).fill(1), ...Array(nn).fill(0)];
      return cohensKappa(a, b);
    };
    const k = mk(20, 5, 10, 15);
    expect(k.table).toEqual([
      [15, 10],
      [5, 20],
    ]);
    expect(k.po).toBeCloseTo(0.7, 12);
    expect(k.pe).toBeCloseTo(0.5, 12);
    expect(k.kappa).toBeCloseTo(0.4, 12);
    // 45, 15, 25, 15: po 0.6, pe 0.54, kappa 0.06/0.46.
    expect(mk(45, 15, 25, 15).kappa).toBeCloseTo(0.06 / 0.46, 12);
    expect(mk(10, 0, 0, 10).kappa).toBe(1);
    expect(mk(0, 10, 10, 0).kappa).toBe(-1);
    expect(mk(0, 0, 0, 10).kappa).toBeNull(); // one class only
  });

  it('finds where two annotators disagree, and kappa per part', () => {
    expect(disagreements([0, 1, 1, 1, 0, 0, 1], [0, 1, 0, 0, 0, 1, 0])).toEqual([
      { start: 2, end: 4, marked: 'a' },
      { start: 5, end: 6, marked: 'b' },
      { start: 6, end: 7, marked: 'a' },
    ]);
    const a: LabelFile = {
      version: 1,
      frameCount: 4,
      fps: 30,
      segments: [{ start: 0, end: 2, label: 'inappropriate', parts: ['right_arm'] }],
    };
    const b: LabelFile = {
      version: 1,
      frameCount: 4,
      fps: 30,
      segments: [{ start: 1, end: 2, label: 'inappropriate', parts: ['right_arm', 'head'] }],
    };
    const k = partKappas(partMask(a), partMask(b));
    // right_arm: a 1100, b 0100 -> po 3/4, pa 1/2, pb 1/4, pe 1/2 -> kappa 0.5.
    expect(k.right_arm.kappa).toBeCloseTo(0.5, 12);
    // head: a 0000, b 0100 -> po 3/4, pe 3/4 -> 0.
    expect(k.head.kappa).toBe(0);
    expect(k.left_leg.kappa).toBeNull();
  });
});
