/*
 * ShownGuard: an arm replaced while the sensor only guesses it and the pose as shown would be flagged, on
 * hand-made scores, then on a validation arms-crossed recording with the committed models.
 */
import { describe, expect, it } from 'vitest';
import { J, JOINT_COUNT, PART_COUNT, PART_NAMES } from '../../../src/core/skeleton/joints.js';
import { inputTrack, judgeOutput, OutputRecorder } from '../../../src/eval/output-quality/index.js';
import { FLAG_GUESS, scoreRecording } from '../../../src/pipeline/index.js';
import { MeasuredEvidence } from '../../../src/pipeline/measured-evidence.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';
import { ShownGuard } from '../../../src/pipeline/shown-guard.js';
import { freshSynthCase } from './validation-case.js';

const S = { hysteresisEnter: 1, hysteresisExit: 0.8, minDwellFrames: 3 };
const LEFT_ARM = PART_NAMES.indexOf('left_arm');
const RIGHT_ARM = PART_NAMES.indexOf('right_arm');
const LEFT_LEG = PART_NAMES.indexOf('left_leg');

/** Ratios all 0.1 but `joint` at `ratio`. */
function ratios(joint: number, ratio: number): Float64Array {
  const r = new Float64Array(JOINT_COUNT).fill(0.1);
  r[joint] = ratio;
  return r;
}
const none = new Uint8Array(PART_COUNT);
const guessedAt = (...joints: number[]): Uint8Array => {
  const g = new Uint8Array(JOINT_COUNT);
  for (const j of joints) g[j] = 1;
  return g;
};

describe('ShownGuard on hand-made scores', () => {
  it('replaces a guessed arm while the pose as shown is flagged, from the first frame, until that flag lets go', () => {
    const g = new ShownGuard();
    const guessed = guessedAt(J.HandLeft);
    g.update(ratios(J.HandLeft, 1.4), none, guessed, S);
    expect(g.guarding[LEFT_ARM]).toBe(1);
    expect(g.entered[LEFT_ARM]).toBe(1);
    expect(g.guarding[RIGHT_ARM]).toBe(0);
    // It holds through the flag's hysteresis, even once the hand is measured again (no guess now).
    g.update(ratios(J.HandLeft, 0.9), none, guessedAt(), S);
    expect(g.guarding[LEFT_ARM]).toBe(1);
    expect(g.entered[LEFT_ARM]).toBe(0);
    // Under exit: the shown flag ends after its dwell, and the guard with it.
    g.update(ratios(J.HandLeft, 0.5), none, guessedAt(), S);
    expect(g.guarding[LEFT_ARM]).toBe(1);
    g.update(ratios(J.HandLeft, 0.5), none, guessedAt(), S);
    expect(g.guarding[LEFT_ARM]).toBe(0);
  });

  it('never replaces an arm the detector judged (measured), one it already replaces, a leg or the head, nor after a reset', () => {
    const g = new ShownGuard();
    // Flagged as shown, but measured: the detector's own call stands.
    for (let t = 0; t < 5; t++) g.update(ratios(J.HandLeft, 2), none, guessedAt(), S);
    expect(g.guarding[LEFT_ARM]).toBe(0);
    // Already replaced by the detector.
    const detected = new Uint8Array(PART_COUNT);
    detected[LEFT_ARM] = 1;
    g.update(ratios(J.HandLeft, 2), detected, guessedAt(J.HandLeft), S);
    expect(g.guarding[LEFT_ARM]).toBe(0);
    // A guessed leg or head: GuessHold and the legs guard answer for legs; the spine's guesses come at a step-in.
    g.reset();
    g.update(ratios(J.KneeLeft, 2), none, guessedAt(J.KneeLeft), S);
    expect(g.guarding[LEFT_LEG]).toBe(0);
    g.update(ratios(J.Head, 2), none, guessedAt(J.Head), S);
    expect(g.guarding[PART_NAMES.indexOf('head')]).toBe(0);
    // Guessed but polite as shown.
    g.reset();
    g.update(ratios(J.HandLeft, 0.7), none, guessedAt(J.HandLeft), S);
    expect(g.guarding[LEFT_ARM]).toBe(0);
    // A guard, then a reset (nobody tracked): nothing is held over.
    g.update(ratios(J.WristRight, 3), none, guessedAt(J.WristRight), S);
    expect(g.guarding[RIGHT_ARM]).toBe(1);
    g.reset();
    expect([...g.guarding]).toEqual(Array(PART_COUNT).fill(0));
  });
});

describe("MeasuredEvidence.guessed: a score masked for the sensor's guess, not for a reader's placement", () => {
  it('marks a joint measured before and guessed now; never one that was never measured; forgets on reset', () => {
    const e = new MeasuredEvidence(new Array(JOINT_COUNT).fill(null), 3, 2);
    e.reset();
    const conf = new Float32Array(JOINT_COUNT).fill(1);
    conf[J.HandTipLeft] = 0.5; // placed for good, as a reader without hand tips does
    for (let t = 0; t < 4; t++) e.push(conf);
    expect(e.usable[J.HandLeft]).toBe(1);
    expect(e.guessed[J.HandTipLeft]).toBe(0);
    expect(e.usable[J.HandTipLeft]).toBe(0);
    conf[J.HandLeft] = 0.5; // the sensor loses the hand
    e.push(conf);
    expect(e.usable[J.HandLeft]).toBe(0);
    expect(e.guessed[J.HandLeft]).toBe(1);
    // HandTipLeft rests on HandLeft and itself: itself never measured, so still no guess of the sensor's.
    expect(e.guessed[J.HandTipLeft]).toBe(0);
    conf[J.HandLeft] = 1; // measured again, but not yet for the score's frames
    e.push(conf);
    expect(e.usable[J.HandLeft]).toBe(0);
    expect(e.guessed[J.HandLeft]).toBe(1);
    e.reset();
    conf[J.HandLeft] = 0.5;
    e.push(conf);
    expect(e.guessed[J.HandLeft]).toBe(0);
  });
});

describe('ShownGuard on an arms-crossed recording beyond the splits (committed models)', () => {
  // Validation has no such moment (its one arms-crossed recording keeps both hands measured), so this is a
  // fresh seed in validation's style: Kinect guesses the left hand, tucked under the right arm, for seconds.
  // Shown as guessed, our own detector flagged 302 output frames of it.
  it('replaces the hidden arm for the guess alone, and the output stays polite and seamless', async () => {
    const { rec, models, settings } = await freshSynthCase('arms-crossed', 610033);
    const recorder = new OutputRecorder(rec);
    const guessOnly: number[] = [];
    let other = 0;
    await scoreRecording(rec, models, settings, (f) => {
      recorder.add(f);
      if (f.partFlags[LEFT_ARM] === FLAG_GUESS || f.partFlags[RIGHT_ARM] === FLAG_GUESS) guessOnly.push(f.i);
      for (let q = 0; q < PART_COUNT; q++)
        if (q !== LEFT_ARM && q !== RIGHT_ARM && f.partFlags[q] === FLAG_GUESS) other++;
    });
    expect(guessOnly.length).toBeGreaterThan(100);
    // Each frame the guard replaced an arm, a joint of an arm was guessed in the 15 frames up to it.
    const guessedNear = (t: number): boolean => {
      for (let u = Math.max(0, t - 15); u <= t; u++)
        for (const j of [J.ElbowLeft, J.WristLeft, J.HandLeft, J.ElbowRight, J.WristRight, J.HandRight])
          if (rec.confidence[u * JOINT_COUNT + j]! < 0.75) return true;
      return false;
    };
    expect(guessOnly.filter((t) => !guessedNear(t))).toEqual([]);
    expect(other).toBe(0);
    const judged = await judgeOutput(inputTrack(rec), recorder.finish(), models, settings);
    expect(judged.summary.flaggedFrames).toBe(0);
    expect(judged.summary.worstSeamStepRatio).toBeLessThanOrEqual(1.0005);
  });

  it('is off with the baseline method alone: the judge of the output is the autoencoder', async () => {
    const { rec, models } = await freshSynthCase('arms-crossed', 610033);
    let guessed = 0;
    await scoreRecording(rec, models, { ...DEFAULT_SETTINGS, method: 'baseline' }, (f) => {
      if ((f.partFlags[LEFT_ARM]! | f.partFlags[RIGHT_ARM]!) & FLAG_GUESS) guessed++;
    });
    expect(guessed).toBe(0);
  });
});
