import { describe, expect, it } from 'vitest';
import {
  anklesPassed,
  angleBetween,
  canonicalPose,
  decodePose,
  DEFAULT_BONE_LENGTH,
  FEATURE_SIZE,
  J,
  jointRotation,
  multiply,
  readVec3,
  type RootTransform,
  toRotationVector,
  writeVec3,
} from '../../../src/core/index.js';
import { fromAxisAngle } from '../../../src/core/math/quat.js';
import { GUESSED_LEGS_LIMIT } from '../../../src/pipeline/guess-hold.js';
import { anklesApart, FOOT_LEGS } from '../../../src/pipeline/leg-ik.js';
import { LegsApart } from '../../../src/pipeline/legs-apart.js';
import { scoreRecording } from '../../../src/pipeline/index.js';
import { inputTrack, judgeOutput, OutputRecorder } from '../../../src/eval/index.js';
import { standingLegs } from './pipeline-fixtures.js';
import { freshSynthCase } from './validation-case.js';

const ROOT: RootTransform = { position: [0, 0.95, 0], heading: 0 };
const L = DEFAULT_BONE_LENGTH;
const BOTH = [true, true];
const FREE = [0, 0];
/** No pace limit: the geometry alone. */
const ANY = (): number => 10;
const NONE = new Uint8Array(25);

/** Standing, knees a little bent, the left thigh swung sideways by `angle` about the forward axis. */
function pose(angle: number): Float64Array {
  const f = standingLegs();
  writeVec3(
    f,
    J.KneeLeft,
    toRotationVector(multiply(fromAxisAngle([0, 0, 1], angle), jointRotation(f, 0, J.KneeLeft))),
  );
  return f;
}

const c = (f: ArrayLike<number>): number => anklesApart(decodePose(f, ROOT, L, new Float64Array(FEATURE_SIZE)));
/** The sideways swing of the left thigh that brings its ankle towards the right one. */
const IN = c(pose(0.1)) > c(pose(0)) ? 1 : -1;

describe('LegsApart: blending legs never shown crossing', () => {
  it('moves the blending ankles apart to the edge of feet together, feet still on the floor', () => {
    const target = pose(0);
    const shown = pose(IN * 0.35);
    expect(c(target)).toBeLessThan(-0.9);
    expect(c(shown)).toBeGreaterThan(0.2); // the blend between two stances apart has crossed them
    const before = decodePose(shown, ROOT, L, new Float64Array(FEATURE_SIZE));
    const legs = new LegsApart();
    expect(legs.apply(shown, target, ROOT, L, BOTH, FREE, ANY, NONE)).toBe(true);
    expect(c(shown)).toBeCloseTo(GUESSED_LEGS_LIMIT, 2);
    const after = decodePose(shown, ROOT, L, new Float64Array(FEATURE_SIZE));
    for (const { ankle, knee } of FOOT_LEGS) {
      expect(readVec3(after, ankle)[1]).toBeCloseTo(readVec3(before, ankle)[1], 2); // no lift, no sink
      expect(legs.offsets[knee]).toBeGreaterThan(0);
    }
  });

  it('leaves a crossing the pose it blends to has itself (the operator crossing their legs)', () => {
    const crossed = pose(IN * 0.35);
    const shown = Float64Array.from(crossed);
    expect(new LegsApart().apply(shown, crossed, ROOT, L, BOTH, FREE, ANY, NONE)).toBe(false);
    expect(Array.from(shown)).toEqual(Array.from(crossed));
  });

  it('never moves a held leg: the other one takes the whole correction', () => {
    const shown = pose(IN * 0.35);
    const given = Float64Array.from(shown);
    const legs = new LegsApart();
    expect(legs.apply(shown, pose(0), ROOT, L, BOTH, [1, 0], ANY, NONE)).toBe(true);
    for (const j of FOOT_LEGS[0]!.slots)
      expect([0, 1, 2].map((a) => shown[j * 3 + a])).toEqual([0, 1, 2].map((a) => given[j * 3 + a]));
    // One leg's ankle moves twice as far; the IK's straight knee falls a little short.
    expect(c(shown)).toBeLessThan(GUESSED_LEGS_LIMIT + 0.02);
    expect(new LegsApart().apply(Float64Array.from(given), pose(0), ROOT, L, [false, false], FREE, ANY, NONE)).toBe(
      false,
    );
  });

  it('begins and ends with the blend: no joint jumps as the correction comes and goes', () => {
    // The left thigh swings in and back out over 2 s, up to 0.018 rad a frame; the right leg stands. The
    // correction turns no joint faster than PACE beyond the swing's own step.
    const PACE = 0.03;
    const legs = new LegsApart();
    let last: Float64Array | null = null;
    let worst = 0;
    let most = Number.NEGATIVE_INFINITY;
    let moved = 0;
    for (let t = 0; t <= 60; t++) {
      const shown = pose(IN * 0.35 * Math.sin((Math.PI * t) / 60));
      if (legs.apply(shown, pose(0), ROOT, L, BOTH, FREE, () => PACE, NONE)) moved++;
      most = Math.max(most, c(shown));
      if (last)
        for (const leg of FOOT_LEGS)
          for (const j of leg.slots)
            worst = Math.max(worst, angleBetween(jointRotation(shown, 0, j), jointRotation(last, 0, j)));
      last = shown;
    }
    expect(moved).toBeGreaterThan(10);
    expect(most).toBeLessThanOrEqual(GUESSED_LEGS_LIMIT + 0.01);
    expect(worst).toBeLessThanOrEqual(PACE + 1e-9);
  });
});

describe('LegsApart on a step-in beyond the splits (committed models)', () => {
  // A fresh seed in validation's style: the operator steps in from the idle motion standing wide (c -0.86),
  // the idle motion stands at -0.51, and between the two the legs' blend swung the ankles across each other
  // (shown c up to +0.08): our own detector flagged 45 output frames of it.
  it('shows the legs apart all the way, and the output stays polite', async () => {
    const { rec, models, settings } = await freshSynthCase('nose-scratch', 610005);
    const recorder = new OutputRecorder(rec);
    let most = Number.NEGATIVE_INFINITY;
    await scoreRecording(rec, models, settings, (f) => {
      recorder.add(f);
      if (f.i < 150) most = Math.max(most, anklesPassed(canonicalPose(f.features, 0, new Float64Array(FEATURE_SIZE))));
    });
    expect(most).toBeLessThan(-0.15); // as our own detector reads the pose; it reached +0.08 without
    const judged = await judgeOutput(inputTrack(rec), recorder.finish(), models, settings);
    expect(judged.summary.flaggedFrames).toBe(0);
  });
});
