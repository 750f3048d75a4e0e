/*
 * The output's judge reads a joint the source never measures (a reader's placed hand tip) as the detector
 * reads it on the input: left out. Hand-made confidences for which joints count, then a real Kinect v2
 * recording seen as Kinect v1 would see it (no hand tips or thumbs), with the committed models; and the
 * output's own rules for guessed joints, which then act in the judge's run, are not counted as flags.
 */
import { describe, expect, it } from 'vitest';
import { J, JOINT_COUNT } from '../../../../src/core/skeleton/joints.js';
import {
  inputTrack,
  judgedRecording,
  judgeOutput,
  OutputRecorder,
  outputFlags,
} from '../../../../src/eval/output-quality/index.js';
import { asSource } from '../../../../src/io/index.js';
import { loadModels } from '../../../../src/models/load.js';
import { fsModelSource, REPO_MODELS_DIR } from '../../../../src/models/node/fs-source.js';
import { DEFAULT_SETTINGS, FLAG_GUESS, scoreRecording } from '../../../../src/pipeline/index.js';
import { readLabanotation } from '../../../../src/training/node/labanotation-files.js';
import { freshSynthCase } from '../../pipeline/validation-case.js';

describe('inputTrack: the joints the source never measured', () => {
  const frames = 3;
  const rec = (confidence?: Float32Array, present = Uint8Array.of(1, 1, 0)) => ({
    fps: 30,
    frameCount: frames,
    positions: new Float32Array(frames * JOINT_COUNT * 3),
    present,
    ...(confidence ? { confidence } : {}),
  });

  it('marks a joint placed in every present frame, not one measured once, and ignores frames with nobody', () => {
    const c = new Float32Array(frames * JOINT_COUNT).fill(1);
    for (let t = 0; t < frames; t++) c[t * JOINT_COUNT + J.HandTipLeft] = 0.5; // placed throughout
    c[0 * JOINT_COUNT + J.ThumbLeft] = 0.5; // guessed once, measured the next frame
    for (let t = 0; t < 2; t++) c[t * JOINT_COUNT + J.HandTipRight] = 0.5; // measured only with nobody there
    const never = inputTrack(rec(c)).neverMeasured;
    expect(never[J.HandTipLeft]).toBe(1);
    expect(never[J.HandTipRight]).toBe(1);
    expect(never[J.ThumbLeft]).toBe(0);
    expect([...never].reduce((a, b) => a + b, 0)).toBe(2);
  });

  it('counts every joint as measured when the source gives no confidence, or nobody is in any frame', () => {
    expect([...inputTrack(rec()).neverMeasured].every((v) => v === 0)).toBe(true);
    const none = new Float32Array(frames * JOINT_COUNT).fill(0.5);
    expect([...inputTrack(rec(none, new Uint8Array(frames))).neverMeasured].every((v) => v === 0)).toBe(true);
  });
});

describe('A real recording seen as Kinect v1, whose reader places the hand tips (committed models)', () => {
  it('flags no output frame for the placed tips the detector rightly left out; read as measured, they flag some', async () => {
    const real = readLabanotation('KinectReader_sample_joints.csv');
    const rec = await asSource(real, 'kinect1', { depthNoise: true, seed: 1 });
    const models = await loadModels(fsModelSource(REPO_MODELS_DIR));
    const settings = { ...DEFAULT_SETTINGS, method: 'proposed' as const };
    const shown = new OutputRecorder(rec);
    await scoreRecording(rec, models, settings, (f) => shown.add(f));
    const out = shown.finish();
    const input = inputTrack(rec);
    for (const j of [J.HandTipLeft, J.HandTipRight, J.ThumbLeft, J.ThumbRight]) expect(input.neverMeasured[j]).toBe(1);

    const judged = await judgeOutput(input, out, models, settings);
    expect(judged.summary.flaggedFrames).toBe(0);
    // The same output with the placed tips taken as measured: the straight guess reaches the face.
    const asMeasured = await judgeOutput(
      { ...input, neverMeasured: new Uint8Array(JOINT_COUNT) },
      out,
      models,
      settings,
    );
    expect(asMeasured.summary.flaggedFrames).toBeGreaterThan(0);
  }, 60_000);
});

describe("The judge counts the detector's flags, not the output's own rules for guessed joints", () => {
  it('leaves out the legs replaced for a guess in its run on a recording whose feet the sensor never measured', async () => {
    // Development head-scratch 610014 (a seed in no split): Kinect guesses the left ankle and both feet
    // throughout, so the judge reads them as guessed and GuessHold and GuessedLegsGuard act on the output.
    const { rec, models, settings } = await freshSynthCase('head-scratch', 610014);
    const shown = new OutputRecorder(rec);
    await scoreRecording(rec, models, settings, (f) => shown.add(f));
    const out = shown.finish();
    const input = inputTrack(rec);
    expect([J.AnkleLeft, J.FootLeft, J.FootRight].every((j) => input.neverMeasured[j] === 1)).toBe(true);

    const byGuess = new Set<number>();
    await scoreRecording(judgedRecording(out, input.neverMeasured), models, settings, (f) => {
      if (f.partFlags.some((v) => v === FLAG_GUESS)) byGuess.add(f.i);
    });
    expect(byGuess.size).toBeGreaterThan(0);
    const { flagged } = await outputFlags(out, models, settings, {}, input.neverMeasured);
    expect([...byGuess].filter((t) => flagged[t]).length).toBe(0);
    expect(flagged.reduce((a, b) => a + b, 0)).toBe(0);
  }, 60_000);
});
