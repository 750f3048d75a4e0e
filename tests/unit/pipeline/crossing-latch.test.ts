/*
 * CrossingLatch: legs a method replaced for a crossing stay replaced while the operator's legs stay crossed,
 * and go back once they are apart. Hand-made poses (a standing pose with the left ankle and foot moved
 * across), then development cross-legs 610052 (a seed in no split) with the committed models.
 */
import { describe, expect, it } from 'vitest';
import { anklesPassed } from '../../../src/core/features/contact-channels.js';
import { canonicalPose } from '../../../src/core/features/face-proximity.js';
import { decodePose, encodePose } from '../../../src/core/features/pose-features.js';
import { FEATURE_SIZE, J, PART_COUNT, PART_NAMES } from '../../../src/core/skeleton/joints.js';
import { DEFAULT_BONE_LENGTH } from '../../../src/core/skeleton/rest.js';
import { inputTrack, judgeOutput, OutputRecorder } from '../../../src/eval/output-quality/index.js';
import { CrossingLatch } from '../../../src/pipeline/crossing-latch.js';
import { GUESSED_LEGS_SHOWN_AT } from '../../../src/pipeline/legs-guard.js';
import { FLAG_BASELINE, FLAG_GUESS, FLAG_PROPOSED, scoreRecording } from '../../../src/pipeline/index.js';
import { standingFeatures } from './pipeline-fixtures.js';
import { freshSynthCase } from './validation-case.js';

const LL = PART_NAMES.indexOf('left_leg');
const RL = PART_NAMES.indexOf('right_leg');
const LA = PART_NAMES.indexOf('left_arm');

/** The standing pose with the left ankle and foot moved k of the way to the right ankle (1: on it). */
function legsAt(k: number): { features: Float64Array; c: number } {
  const p = decodePose(standingFeatures(0), { position: [0, 1, 0], heading: 0 }, DEFAULT_BONE_LENGTH);
  const dx = p[J.AnkleRight * 3]! - p[J.AnkleLeft * 3]!;
  const dz = p[J.AnkleRight * 3 + 2]! - p[J.AnkleLeft * 3 + 2]!;
  for (const j of [J.AnkleLeft, J.FootLeft]) {
    p[j * 3] = p[j * 3]! + k * dx;
    p[j * 3 + 2] = p[j * 3 + 2]! + k * dz;
  }
  const features = new Float64Array(FEATURE_SIZE);
  encodePose(p, features);
  return { features, c: anklesPassed(canonicalPose(features, 0, new Float64Array(FEATURE_SIZE))) };
}

const state = (legs = 0, arm = 0): Uint8Array => {
  const s = new Uint8Array(PART_COUNT);
  s[LL] = legs;
  s[RL] = legs;
  s[LA] = arm;
  return s;
};

describe('CrossingLatch', () => {
  const apart = legsAt(0);
  const together = legsAt(0.85);
  const crossed = legsAt(1.6);

  it('has poses apart, nearly crossed and crossed', () => {
    expect(apart.c).toBeLessThan(GUESSED_LEGS_SHOWN_AT);
    expect(together.c).toBeGreaterThan(GUESSED_LEGS_SHOWN_AT);
    expect(together.c).toBeLessThan(0);
    expect(crossed.c).toBeGreaterThan(0);
  });

  it("keeps the method's flag on both legs while they stay crossed, until they are apart again", () => {
    const latch = new CrossingLatch();
    // Flagged as the legs cross: nothing to add yet.
    let s = state(FLAG_PROPOSED);
    latch.apply(s, crossed.features);
    expect([s[LL], s[RL]]).toEqual([FLAG_PROPOSED, FLAG_PROPOSED]);
    // The score falls while they stay crossed: held.
    for (const pose of [crossed, crossed, together]) {
      s = state(0, FLAG_BASELINE);
      latch.apply(s, pose.features);
      expect([s[LL], s[RL], s[LA]]).toEqual([FLAG_PROPOSED, FLAG_PROPOSED, FLAG_BASELINE]);
      expect(latch.holding).toBe(true);
    }
    // Apart: let go, and a crossing without a flag is not held.
    s = state();
    latch.apply(s, apart.features);
    expect([s[LL], s[RL]]).toEqual([0, 0]);
    s = state();
    latch.apply(s, crossed.features);
    expect([s[LL], s[RL]]).toEqual([0, 0]);
  });

  it('starts only on a crossing a method flagged, and nobody tracked ends it', () => {
    const latch = new CrossingLatch();
    // Flagged with the legs only nearly crossed, or for the sensor's guess alone: not a crossing to hold.
    latch.apply(state(FLAG_PROPOSED), together.features);
    latch.apply(state(FLAG_GUESS), crossed.features);
    let s = state();
    latch.apply(s, crossed.features);
    expect([s[LL], s[RL]]).toEqual([0, 0]);
    latch.apply(state(FLAG_BASELINE), crossed.features);
    latch.reset();
    s = state();
    latch.apply(s, crossed.features);
    expect(latch.holding).toBe(false);
    expect([s[LL], s[RL]]).toEqual([0, 0]);
  });
});

describe('CrossingLatch on development cross-legs 610052 (committed models)', () => {
  it('never shows the legs crossed while the operator holds a crossing the detector let go', async () => {
    const { rec, models, settings } = await freshSynthCase('cross-legs', 610052);
    const shown = new OutputRecorder(rec);
    await scoreRecording(rec, models, settings, (f) => shown.add(f));
    const out = shown.finish();
    // Without it: 71 frames shown crossed (5.2-7.5 s), 37 of them flagged by our own detector on the output.
    let crossedFrames = 0;
    const f = new Float64Array(FEATURE_SIZE);
    const scratch = new Float64Array(FEATURE_SIZE);
    for (let t = 0; t < out.frames; t++) {
      encodePose(out.positions.subarray(t * FEATURE_SIZE, (t + 1) * FEATURE_SIZE), f);
      if (anklesPassed(canonicalPose(f, 0, scratch)) > 0) crossedFrames++;
    }
    expect(crossedFrames).toBe(0);
    const report = await judgeOutput(inputTrack(rec), out, models, settings);
    expect(report.summary.flaggedFrames).toBe(0);
  }, 60_000);
});
