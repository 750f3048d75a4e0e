import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { validationCase } from './validation-case.js';
import { anklesPassed, canonicalPose, FEATURE_SIZE, J, JOINT_COUNT } from '../../../src/core/index.js';
import { inputTrack, judgeMotion, judgeOutput, OutputRecorder } from '../../../src/eval/output-quality/index.js';
import { placeMissingJoints } from '../../../src/io/place-missing-joints.js';
import { readRecording } from '../../../src/io/read-recording.js';
import { scoreRecording } from '../../../src/pipeline/index.js';
import { GUESSED_LEGS_LIMIT, GuessHold, STEP_IN_FLIP, STEP_IN_HOLD_FRAMES } from '../../../src/pipeline/guess-hold.js';
import type { PreparedFrame } from '../../../src/pipeline/input-check.js';
import { featuresOf } from './pipeline-fixtures.js';

/** A tracked frame whose features are all `v`, the joints in `guessed` only inferred (confidence 0.5). */
function frame(v: number, guessed: readonly number[] = []): PreparedFrame {
  const confidence = new Float32Array(JOINT_COUNT).fill(1);
  for (const j of guessed) confidence[j] = 0.5;
  return {
    features: new Float32Array(FEATURE_SIZE).fill(v),
    root: { position: [0, 0, 0], heading: 0 },
    positions: new Float32Array(FEATURE_SIZE),
    confidence,
  };
}
const shown = new Float64Array(FEATURE_SIZE).fill(0.25);
const wrist = (f: ArrayLike<number>): number[] => [0, 1, 2].map((a) => f[J.WristRight * 3 + a]!);

describe('GuessHold: a joint guessed as someone steps in keeps what the idle motion showed', () => {
  it('holds the guessed joint (and the bone it ends) at the shown rotation, and lets go once measured', () => {
    const h = new GuessHold();
    h.reset();
    const first = h.apply(frame(1, [J.WristRight]), shown);
    // The wrist's rotation and the hand's (its bone starts at the wrist) rest on the guess.
    expect(wrist(first)).toEqual([0.25, 0.25, 0.25]);
    expect(first[J.HandRight * 3]).toBe(0.25);
    expect(first[J.ElbowRight * 3]).toBe(1);
    expect(Array.from(h.released).some((r) => r)).toBe(false);
    // Still guessed: still held.
    expect(wrist(h.apply(frame(2, [J.WristRight]), shown))).toEqual([0.25, 0.25, 0.25]);
    // Measured: the input, and marked for a blend from what was shown.
    const back = h.apply(frame(3), shown);
    expect(wrist(back)).toEqual([3, 3, 3]);
    expect(h.released[J.WristRight]).toBe(1);
    expect(h.released[J.HandRight]).toBe(1);
    expect(h.released[J.ElbowRight]).toBe(0);
    h.apply(frame(4), shown);
    expect(h.released[J.WristRight]).toBe(0);
  });

  it('holds no longer than STEP_IN_HOLD_FRAMES: a lasting guess is the sensor’s estimate of a hidden limb', () => {
    const h = new GuessHold();
    h.reset();
    const held: number[] = [];
    for (let t = 0; t < STEP_IN_HOLD_FRAMES + 3; t++)
      held.push(h.apply(frame(1, [J.WristRight]), shown)[J.WristRight * 3]!);
    expect(held.slice(0, STEP_IN_HOLD_FRAMES)).toEqual(Array(STEP_IN_HOLD_FRAMES).fill(0.25));
    expect(held.slice(STEP_IN_HOLD_FRAMES)).toEqual([1, 1, 1]);
  });

  it('holds nothing mid-session, nor before anything was shown', () => {
    const h = new GuessHold();
    h.reset();
    h.apply(frame(1), shown);
    expect(wrist(h.apply(frame(2, [J.WristRight]), shown))).toEqual([2, 2, 2]);
    const fresh = new GuessHold();
    expect(wrist(fresh.apply(frame(1, [J.WristRight]), null))).toEqual([1, 1, 1]);
  });

  it('holds a step-in guess only when it is turned over from what was shown, not a placed joint near it', () => {
    // A reader's placed hand stays "guessed" for good: held, it would turn to the input by itself 1 s on.
    const near = new Float64Array(FEATURE_SIZE).fill(0.8); // (1,1,1) vs (0.8,0.8,0.8): 0.35 rad apart
    const h = new GuessHold();
    h.reset();
    expect(wrist(h.apply(frame(1, [J.WristRight]), near))).toEqual([1, 1, 1]);
    const far = new Float64Array(FEATURE_SIZE).fill(-0.2); // 2.08 rad apart
    const g = new GuessHold();
    g.reset();
    expect(wrist(g.apply(frame(1, [J.WristRight]), far)).map((v) => Math.round(v * 10) / 10)).toEqual([
      -0.2, -0.2, -0.2,
    ]);
    expect(STEP_IN_FLIP).toBeLessThan(2.08);
  });

  it('returns each frame in its own buffer, so the frame before stays as it was', () => {
    const h = new GuessHold();
    const a = h.apply(frame(1), shown);
    const b = h.apply(frame(2), shown);
    expect(a[0]).toBe(1);
    expect(b[0]).toBe(2);
  });
});

describe('GuessHold: guessed leg joints that would show the legs together keep what was shown', () => {
  const text = readFileSync(
    new URL('../../../public/samples/labanotation/Ges01_wavehand.csv', import.meta.url),
    'utf8',
  );
  /** Frame 60 of a real Kinect v2 recording, its left ankle and foot moved `dx` m sideways, `guessed` inferred. */
  async function legFrame(dx: number, guessed: readonly number[]): Promise<PreparedFrame> {
    const rec = await readRecording({ name: 'Ges01_wavehand.csv', data: text });
    const one = { ...rec, frameCount: 1, positions: rec.positions.slice(60 * 75, 61 * 75) };
    for (const j of [J.AnkleLeft, J.FootLeft]) one.positions[j * 3]! -= dx;
    const confidence = new Float32Array(JOINT_COUNT).fill(1);
    for (const j of guessed) confidence[j] = 0.5;
    return {
      features: featuresOf(one),
      root: { position: [0, 0, 0], heading: 0 },
      positions: one.positions,
      confidence,
    };
  }
  const passed = (f: ArrayLike<number>): number => anklesPassed(canonicalPose(f, 0, new Float64Array(FEATURE_SIZE)));
  const slots = [J.AnkleLeft, J.FootLeft];
  const rotations = (f: ArrayLike<number>): number[] => slots.flatMap((j) => [0, 1, 2].map((a) => f[j * 3 + a]!));

  it('holds a guessed shin sliding in towards the other, and lets go once it is measured', async () => {
    const apart = await legFrame(0, []);
    const together = await legFrame(0.15, [J.AnkleLeft, J.FootLeft]);
    // The frame is real: apart, the ankles stand well clear; the guess brings them past the limit.
    expect(passed(apart.features)).toBeLessThan(GUESSED_LEGS_LIMIT - 0.1);
    expect(passed(together.features)).toBeGreaterThan(GUESSED_LEGS_LIMIT);
    const h = new GuessHold();
    h.apply(apart, null); // not a step-in any more
    const shown = apart.features;
    const held = h.apply(together, shown);
    expect(rotations(held)).toEqual(rotations(shown));
    expect(passed(held)).toBeLessThan(GUESSED_LEGS_LIMIT);
    expect(h.legsTogether).toBe(true);
    // The measured leg joints are kept too: a measured leg moving on beside a held guess brought the
    // shown ankles past each other (validation cross-legs 200034).
    const legJoints = [J.KneeLeft, J.KneeRight, J.AnkleRight, J.FootRight];
    const turned = { ...together, features: together.features.slice() };
    for (const j of legJoints) turned.features[j * 3]! += 0.2;
    const kept = h.apply(turned, held);
    expect(rotations(kept)).toEqual(rotations(shown));
    for (const j of legJoints) expect(kept[j * 3], `joint ${j}`).toBe(shown[j * 3]);
    // The rest of the body is the input's.
    expect(kept[J.ElbowLeft * 3]).toBe(turned.features[J.ElbowLeft * 3]);
    // Measured in the same place: the detector's to judge, shown as it is, and blended from the hold.
    const measured = await legFrame(0.15, []);
    expect(rotations(h.apply(measured, kept))).toEqual(rotations(measured.features));
    for (const j of [...slots, ...legJoints]) expect(h.released[j], `joint ${j}`).toBe(1);
    expect(h.legsTogether).toBe(false);
  });

  it('keeps the input as shown the frame before, not the pose shown while a blend still runs', async () => {
    // The pose shown carries a blend's offset on top of its source; the inertializer goes on adding it to
    // what is held, so holding the shown pose counted it twice and the legs jumped as the hold began.
    const apart = await legFrame(0, []);
    const together = await legFrame(0.15, [J.AnkleLeft, J.FootLeft]);
    const h = new GuessHold();
    h.apply(apart, null);
    const blending = Float64Array.from(apart.features);
    for (const j of [J.KneeLeft, J.AnkleLeft, J.FootLeft, J.KneeRight, J.AnkleRight]) blending[j * 3]! += 0.1;
    const held = h.apply(together, blending);
    expect(rotations(held)).toEqual(rotations(apart.features));
    for (const j of [J.KneeLeft, J.KneeRight, J.AnkleRight])
      expect(held[j * 3], `joint ${j}`).toBe(apart.features[j * 3]);
    expect(h.legsTogether).toBe(true);
    // After nobody was tracked there is no input before: what was shown is kept.
    h.reset();
    h.apply(apart, null);
    h.reset();
    const afterGap = h.apply(together, blending);
    expect(rotations(afterGap)).toEqual(rotations(blending).map((v) => Math.fround(v)));
  });

  it('holds nothing for a guess that keeps the feet apart, nor for legs measured together', async () => {
    const h = new GuessHold();
    const apart = await legFrame(0, []);
    h.apply(apart, null);
    const guessedApart = await legFrame(0.02, [J.AnkleLeft, J.FootLeft]);
    expect(rotations(h.apply(guessedApart, apart.features))).toEqual(rotations(guessedApart.features));
    const measuredTogether = await legFrame(0.15, []);
    expect(rotations(h.apply(measuredTogether, apart.features))).toEqual(rotations(measuredTogether.features));
    expect(Array.from(h.released).some((r) => r)).toBe(false);
    expect(h.legsTogether).toBe(false);
  });
});

describe('GuessHold on the validation nod (committed models)', () => {
  it('does not show a guessed ankle sliding in to the other, which our own detector read as a crossing', async () => {
    // Kinect guesses the left ankle and foot over frames 1506-1520 and slides them in until the feet
    // nearly meet (c -0.59 -> -0.10); shown as guessed, 25 output frames were flagged for the legs.
    const { rec, models, settings: s } = await validationCase('synth/validation/nod/200014');
    const recorder = new OutputRecorder(rec);
    const shown: number[] = [];
    const scratch = new Float64Array(FEATURE_SIZE);
    await scoreRecording(rec, models, s, (f) => {
      recorder.add(f);
      shown.push(anklesPassed(canonicalPose(f.features, 0, scratch)));
    });
    const input = featuresOf(rec);
    const inputPassed = (t: number): number => anklesPassed(canonicalPose(input, t * FEATURE_SIZE, scratch));
    expect(Math.max(...[1510, 1514, 1518].map(inputPassed))).toBeGreaterThan(GUESSED_LEGS_LIMIT);
    for (let t = 1500; t < 1530; t++) expect(shown[t], `frame ${t}`).toBeLessThan(GUESSED_LEGS_LIMIT);
    const judged = await judgeOutput(inputTrack(rec), recorder.finish(), models, s);
    expect(judged.summary.flaggedFrames).toBe(0);
    expect(judged.summary.worstSeamStepRatio).toBeLessThanOrEqual(1.0005);
  });
});

describe('GuessHold as someone steps in with placed hand tips (committed models, a real Kinect v2 take)', () => {
  it('leaves a placed joint near the idle pose to the input: no seam over the operator’s own p99', async () => {
    // 1 s of nobody (the idle motion plays), then the wave take with its hand tips and thumbs placed by a
    // reader, as Kinect v1 and a webcam give them: guessed in every frame. Held at the idle rotation, a tip
    // turned to the input by itself 1 s on, at 4 times its own 99th-percentile step.
    const text = readFileSync(
      new URL('../../../public/samples/labanotation/Ges01_wavehand.csv', import.meta.url),
      'utf8',
    );
    const take = await readRecording({ name: 'Ges01_wavehand.csv', data: text });
    const lead = 30;
    const n = take.frameCount + lead;
    const positions = new Float32Array(n * FEATURE_SIZE);
    positions.set(take.positions, lead * FEATURE_SIZE);
    const confidence = new Float32Array(n * JOINT_COUNT);
    confidence.set(take.confidence, lead * JOINT_COUNT);
    const tips = new Set([J.HandTipLeft, J.ThumbLeft, J.HandTipRight, J.ThumbRight]);
    for (let t = lead; t < n; t++) {
      placeMissingJoints(positions.subarray(t * FEATURE_SIZE, (t + 1) * FEATURE_SIZE), tips);
      for (const j of tips) confidence[t * JOINT_COUNT + j] = 0.5;
    }
    const present = new Uint8Array(n).fill(1, lead);
    const rec = { ...take, frameCount: n, positions, confidence, present };
    const { models, settings } = await validationCase('synth/validation/nod/200014');
    const recorder = new OutputRecorder(rec);
    await scoreRecording(rec, models, settings, (f) => recorder.add(f));
    const judged = judgeMotion(inputTrack(rec), recorder.finish(), models.library.segments);
    expect(judged.summary.worstSeamStepRatio).toBeLessThanOrEqual(1.0005);
  });
});
