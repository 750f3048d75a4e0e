import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { validationCase } from './validation-case.js';
import { anklesPassed, canonicalPose, FEATURE_SIZE, J, PART_NAMES } from '../../../src/core/index.js';
import { inputTrack, judgeOutput, OutputRecorder } from '../../../src/eval/output-quality/index.js';
import { readRecording } from '../../../src/io/read-recording.js';
import { FLAG_GUESS } from '../../../src/pipeline/flags.js';
import { scoreRecording } from '../../../src/pipeline/index.js';
import { GUESSED_LEGS_SHOWN_AT, GuessedLegsGuard } from '../../../src/pipeline/legs-guard.js';
import { featuresOf } from './pipeline-fixtures.js';

const passed = (f: ArrayLike<number>): number => anklesPassed(canonicalPose(f, 0, new Float64Array(FEATURE_SIZE)));

describe('GuessedLegsGuard: both legs replaced while a guess would bring them together and the shown are nearly crossed', () => {
  const text = readFileSync(
    new URL('../../../public/samples/labanotation/Ges01_wavehand.csv', import.meta.url),
    'utf8',
  );
  /** Frame 60 of a real Kinect v2 recording, its left ankle and foot moved `dx` m sideways. */
  async function pose(dx: number): Promise<Float32Array> {
    const rec = await readRecording({ name: 'Ges01_wavehand.csv', data: text });
    const one = { ...rec, frameCount: 1, positions: rec.positions.slice(60 * 75, 61 * 75) };
    for (const j of [J.AnkleLeft, J.FootLeft]) one.positions[j * 3]! -= dx;
    return featuresOf(one);
  }

  it('starts once the legs have been held a frame, stays while the guess lasts, and ends with it', async () => {
    const nearlyCrossed = await pose(0.18);
    const apart = await pose(0);
    expect(passed(nearlyCrossed)).toBeGreaterThan(GUESSED_LEGS_SHOWN_AT);
    expect(passed(apart)).toBeLessThan(GUESSED_LEGS_SHOWN_AT - 0.5);
    const g = new GuessedLegsGuard();
    // The first frame the guess would bring them together: GuessHold holds the legs, nothing replaced yet
    // (the legs moving in at a switch carried on in the blend).
    expect(g.update(true, nearlyCrossed)).toBe(false);
    expect(g.update(true, nearlyCrossed)).toBe(true);
    expect(g.entered).toBe(true);
    // Showing the stored legs (apart now) does not end it while the guess lasts.
    expect(g.update(true, apart)).toBe(true);
    expect(g.entered).toBe(false);
    // The legs measured again, or the guess back apart: the detector's to judge.
    expect(g.update(false, apart)).toBe(false);
    expect(g.update(true, nearlyCrossed)).toBe(false);
  });

  it('never replaces legs shown apart, however long the guess lasts, nor after a reset', async () => {
    const feetTogether = await pose(0.1); // c -0.48: feet together, not crossing
    expect(passed(feetTogether)).toBeLessThan(GUESSED_LEGS_SHOWN_AT);
    const g = new GuessedLegsGuard();
    for (let t = 0; t < 60; t++) expect(g.update(true, feetTogether), `frame ${t}`).toBe(false);
    g.update(true, null);
    expect(g.update(true, null)).toBe(false);
    g.reset();
    expect(g.update(true, await pose(0.18))).toBe(false);
  });
});

describe('GuessedLegsGuard on the validation crossing (committed models)', () => {
  it('shows no start of a crossing while Kinect guesses the ankle behind it', async () => {
    // From frame 1089 Kinect guesses the right ankle as the left leg crosses in front; the detector can
    // judge the legs only from 1094. Held as shown, the legs stood nearly crossed (c -0.13) and our own
    // detector flagged 33 output frames; without the measured leg held too, the shown ankles passed.
    const { rec, models, settings: s } = await validationCase('synth/validation/cross-legs/200034');
    const recorder = new OutputRecorder(rec);
    const legs = [PART_NAMES.indexOf('left_leg'), PART_NAMES.indexOf('right_leg')];
    const guessOnly: number[] = [];
    const shown: number[] = [];
    const scratch = new Float64Array(FEATURE_SIZE);
    await scoreRecording(rec, models, s, (f) => {
      recorder.add(f);
      shown.push(anklesPassed(canonicalPose(f.features, 0, scratch)));
      if (legs.every((q) => f.partFlags[q] === FLAG_GUESS)) guessOnly.push(f.i);
    });
    // The guess alone replaced the legs until the detector flagged them, and reported it as the guess's.
    expect(guessOnly).toContain(1090);
    expect(
      guessOnly.every((i) => i >= 1089 && i < 1094),
      guessOnly.join(','),
    ).toBe(true);
    // Never further in than when the guess began, and soon in the stored stance, well apart.
    for (let t = 1089; t < 1120; t++) expect(shown[t], `frame ${t}`).toBeLessThanOrEqual(shown[1088]! + 1e-3);
    expect(shown[1088]).toBeGreaterThan(GUESSED_LEGS_SHOWN_AT);
    for (let t = 1093; t < 1120; t++) expect(shown[t], `frame ${t}`).toBeLessThan(-0.35);
    const judged = await judgeOutput(inputTrack(rec), recorder.finish(), models, s);
    expect(judged.summary.flaggedFrames).toBe(0);
    expect(judged.summary.worstSeamStepRatio).toBeLessThanOrEqual(1.0005);
  });
});
