import { describe, expect, it } from 'vitest';
import { validationCase } from './validation-case.js';
import { effectiveThresholds, scoreRecording } from '../../../src/pipeline/index.js';
import { J, JOINT_COUNT, JOINT_NAMES, PART_NAMES } from '../../../src/core/skeleton/joints.js';
import {
  FLAG_BASELINE,
  FLAG_GUESS,
  FLAG_PROPOSED,
  PartFlagger,
  flagsItsPart,
  methodsOf,
} from '../../../src/pipeline/flags.js';

const S = { hysteresisEnter: 1, hysteresisExit: 0.8, minDwellFrames: 4 };
const RA = PART_NAMES.indexOf('right_arm');
const ratios = (j: number, v: number): Float64Array => {
  const r = new Float64Array(JOINT_COUNT);
  r[j] = v;
  return r;
};

/** Feeds a sequence of one joint's ratios; returns the right arm's state per frame. */
function feed(values: number[], settings = S): number[] {
  const f = new PartFlagger();
  return values.map((v) => {
    f.update(ratios(J.WristRight, v), null, settings);
    return f.state[RA]!;
  });
}

describe('flags: joints -> parts with hysteresis and dwell', () => {
  it('never flags a limb for its root (the pelvis or clavicle bone a replacement keeps as the operator’s)', () => {
    for (const root of [J.HipLeft, J.HipRight, J.ShoulderLeft, J.ShoulderRight]) {
      const f = new PartFlagger();
      f.update(ratios(root, 5), ratios(root, 5), S);
      expect(f.anyFlagged(), JOINT_NAMES[root]).toBe(false);
      expect(f.jointFlags[root]).toBe(0);
      expect(flagsItsPart(root)).toBe(false);
    }
    const f = new PartFlagger();
    f.update(ratios(J.KneeLeft, 5), null, S);
    expect(f.state[PART_NAMES.indexOf('left_leg')]).toBe(FLAG_PROPOSED);
    // A root over the exit does not hold its limb either: the knee's own scores decide.
    const r = ratios(J.HipLeft, 5);
    for (let i = 0; i < S.minDwellFrames; i++) f.update(r, null, S);
    expect(f.state[PART_NAMES.indexOf('left_leg')]).toBe(0);
  });

  it('flags a part as soon as one of its joints reaches the threshold, and only that part', () => {
    const f = new PartFlagger();
    f.update(ratios(J.HandRight, 1), null, S);
    expect(Array.from(f.state)).toEqual(PART_NAMES.map((p) => (p === 'right_arm' ? FLAG_PROPOSED : 0)));
    expect(f.jointFlags[J.HandRight]).toBe(FLAG_PROPOSED);
    expect(f.entered[RA]).toBe(1);
    const g = new PartFlagger();
    g.update(ratios(J.HandRight, 0.999), null, S);
    expect(g.anyFlagged()).toBe(false);
  });

  it('stays flagged above the exit ratio and leaves below it', () => {
    const st = feed([1.2, 0.9, 0.9, 0.85, 0.81, 0.9, 0.79, 0.5]);
    expect(st.map((b) => (b ? 1 : 0))).toEqual([1, 1, 1, 1, 1, 1, 0, 0]);
  });

  it('holds each state for the minimum dwell, so a one-frame spike is one dwell long', () => {
    expect(feed([2, 0, 0, 0, 0, 0, 0]).map((b) => (b ? 1 : 0))).toEqual([1, 1, 1, 1, 0, 0, 0]);
    // Released at frame 4, a new spike at frame 5 waits until the part has been live for 4 frames.
    expect(feed([2, 0, 0, 0, 0, 2, 2, 2, 2, 2]).map((b) => (b ? 1 : 0))).toEqual([1, 1, 1, 1, 0, 0, 0, 0, 1, 1]);
    // Dwell 0: follows the hysteresis alone.
    expect(feed([2, 0, 2, 0], { ...S, minDwellFrames: 0 }).map((b) => (b ? 1 : 0))).toEqual([1, 0, 1, 0]);
  });

  it('records which method holds each part', () => {
    const f = new PartFlagger();
    f.update(ratios(J.KneeLeft, 0.5), ratios(J.KneeLeft, 1.5), S);
    expect(f.state[PART_NAMES.indexOf('left_leg')]).toBe(FLAG_BASELINE);
    f.update(ratios(J.KneeLeft, 1.5), ratios(J.KneeLeft, 1.5), S);
    expect(f.state[PART_NAMES.indexOf('left_leg')]).toBe(FLAG_PROPOSED | FLAG_BASELINE);
    expect(methodsOf(FLAG_PROPOSED | FLAG_BASELINE)).toBe('both');
    // The sensor's guess is no method: a method holding the part too is named; alone it is 'guess'.
    expect(methodsOf(FLAG_GUESS)).toBe('guess');
    expect(methodsOf(FLAG_GUESS | FLAG_BASELINE)).toBe('baseline');
    expect(methodsOf(FLAG_GUESS | FLAG_PROPOSED)).toBe('proposed');
    expect(methodsOf(FLAG_PROPOSED)).toBe('proposed');
    // A method not in use (null) flags nothing.
    const g = new PartFlagger();
    g.update(null, ratios(J.Head, 0.2), S);
    expect(g.anyFlagged()).toBe(false);
  });
});

describe('flags on the validation nose scratch (committed models)', () => {
  it('leaves the legs to the operator while the hips’ scores rise with the upper body’s lean', async () => {
    // Validation 200026: the pelvis bones, read in a body frame whose up is the spine, scored over their
    // thresholds during the scratch and flagged both legs; their replacement slid a foot 408 mm.
    const { rec, models, settings: s } = await validationCase('synth/validation/nose-scratch/200026');
    const thr = effectiveThresholds(s, models.thresholds.joint);
    let hipsOver = 0;
    let legs = 0;
    let arm = 0;
    await scoreRecording(rec, models, s, (f) => {
      if (f.scores[J.HipLeft]! >= thr[J.HipLeft]! || f.scores[J.HipRight]! >= thr[J.HipRight]!) hipsOver++;
      if (f.flaggedParts.some((p) => p.endsWith('_leg'))) legs++;
      if (f.flaggedParts.includes('left_arm')) arm++;
    });
    expect(hipsOver).toBeGreaterThan(20);
    expect(legs).toBe(0);
    expect(arm).toBeGreaterThan(20); // the scratch itself is still replaced
  });
});
