import { describe, expect, it } from 'vitest';
import { JOINT_COUNT, PART_COUNT } from '../../../../src/core/skeleton/joints.js';
import { rocCurve } from '../../../../src/eval/roc.js';
import type { LabelFile, LabelSegment } from '../../../../src/labels/label-file.js';
import { DEFAULT_SETTINGS } from '../../../../src/pipeline/settings.js';
import { agreementOf, evaluateBoth, thresholdFor, trackScores } from '../../../../src/app/label/eval-measures.js';

const N = 10;
const seg = (start: number, end: number, parts?: LabelSegment['parts']): LabelSegment => ({
  start,
  end,
  label: 'inappropriate',
  ...(parts ? { parts } : {}),
});
const file = (...segments: LabelSegment[]): LabelFile => ({ version: 1, frameCount: N, fps: 30, segments });

/** A track of N frames, every joint of frame f scoring perFrame[f]; frame 0 has nobody in it. */
function track(perFrame: number[]) {
  const scores = new Float32Array(N * JOINT_COUNT);
  perFrame.forEach((v, f) => scores.fill(v, f * JOINT_COUNT, (f + 1) * JOINT_COUNT));
  const present = new Uint8Array(N).fill(1);
  present[0] = 0;
  return {
    frameCount: N,
    present,
    scores,
    baselineScores: scores.map((v) => v * 2),
    partFlags: new Uint8Array(N * PART_COUNT),
  };
}

describe('what the evaluation view measures', () => {
  it('reads the track as `eval` does: NaN where nobody was tracked, copies of the rest', () => {
    const t = track([5, 0.1, 0.1, 0.1, 0.1, 2, 2, 2, 2, 2]);
    const s = trackScores(t, new Float32Array(JOINT_COUNT).fill(1));
    expect(s.frameCount).toBe(N);
    expect(
      Number.isNaN(s.proposed[0]!) && Number.isNaN(s.proposed[JOINT_COUNT - 1]!) && Number.isNaN(s.baseline[0]!),
    ).toBe(true);
    expect(s.proposed[JOINT_COUNT]).toBeCloseTo(0.1);
    expect(s.baseline[5 * JOINT_COUNT]).toBe(4);
    t.scores[JOINT_COUNT] = 9;
    expect(s.proposed[JOINT_COUNT]).toBeCloseTo(0.1); // a copy: the track may go on being written
    expect(t.scores[0]).toBe(5); // and the track itself keeps its values
  });

  it("evaluates each method at its picked threshold, else at the settings' operating threshold", () => {
    const scores = trackScores(track([0, 0.1, 0.1, 0.1, 0.1, 2, 2, 2, 2, 2]), new Float32Array(JOINT_COUNT).fill(1));
    const r = evaluateBoth(scores, file(seg(5, 10)), DEFAULT_SETTINGS, { proposed: 3, baseline: null });
    expect(r.proposed!.summary.threshold).toBe(3);
    expect(r.proposed!.summary.recall).toBe(0); // nothing reaches 3
    expect(r.baseline!.summary.threshold).toBe(DEFAULT_SETTINGS.hysteresisEnter * DEFAULT_SETTINGS.baselineThreshold);
    expect(r.baseline!.summary.recall).toBe(1);
    expect(r.baseline!.summary.skipped).toBe(1); // the untracked frame
  });

  it('picks a threshold by a target, and says when the target is out of range or unreachable', () => {
    const roc = rocCurve([0.1, 0.2, 0.8, 0.9], [0, 0, 1, 1]);
    expect(thresholdFor(roc, 'recall', 1)).toEqual({ threshold: expect.closeTo(0.8, 5) });
    expect(thresholdFor(roc, 'youden', NaN)).toEqual({ threshold: expect.closeTo(0.8, 5) }); // no target needed
    expect(thresholdFor(roc, 'precision', 1)).toEqual({ threshold: expect.closeTo(0.8, 5) });
    expect(thresholdFor(roc, 'recall', 1.5)).toEqual({ error: 'range' });
    expect(thresholdFor(roc, 'precision', -0.1)).toEqual({ error: 'range' });
    expect(thresholdFor(roc, 'recall', NaN)).toEqual({ error: 'range' });
    expect(thresholdFor(rocCurve([0.1, 0.2], [0, 0]), 'recall', 0.5)).toEqual({ error: 'none' });
  });

  it('compares two annotators: kappa over frames and per part, and where only one marked', () => {
    const mine = file(seg(2, 6, ['head']));
    const other = file(seg(4, 8, ['head']));
    const a = agreementOf(mine, other)!;
    expect(a.ranges).toEqual([
      { start: 2, end: 4, marked: 'a' },
      { start: 6, end: 8, marked: 'b' },
    ]);
    expect(a.frames).toBe(4);
    expect(a.all.po).toBeCloseTo(0.6);
    expect(a.parts.head.po).toBeCloseTo(0.6);
    expect(a.parts.torso.po).toBe(1); // neither marked the torso
    expect(agreementOf(mine, mine)!.all.kappa).toBe(1);
  });

  it('compares nothing without both labels of the same length', () => {
    expect(agreementOf(null, file())).toBeNull();
    expect(agreementOf(file(), null)).toBeNull();
    expect(agreementOf(file(), { ...file(), frameCount: N + 1 })).toBeNull();
  });
});
