/*
 * ArmsClear: a blending arm's forearm or hand is never shown through the head or the torso. Hand-made
 * poses (the right wrist placed so the forearm crosses the spine or the head), then the committed models
 * on development stretch 610058 with its second dropout made longer than a bridged gap, where the blend
 * back from nobody tracked swung both forearms through the head and then the torso.
 */
import { describe, expect, it } from 'vitest';
import { angleBetween } from '../../../src/core/math/quat.js';
import { readVec3 } from '../../../src/core/math/vec3.js';
import { armPenetration } from '../../../src/core/skeleton/body-capsules.js';
import { DEFAULT_BONE_LENGTH } from '../../../src/core/skeleton/rest.js';
import { FEATURE_SIZE, J, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { encodePose, jointRotation } from '../../../src/core/features/pose-features.js';
import { inputTrack, interpenetration, judgeOutput, OutputRecorder } from '../../../src/eval/output-quality/index.js';
import { ArmsClear } from '../../../src/pipeline/arms-clear.js';
import { scoreRecording } from '../../../src/pipeline/index.js';
import { placeRightArm, positionsOf, ROOT, standingFeatures } from './pipeline-fixtures.js';
import { freshSynthCase } from './validation-case.js';

const L = DEFAULT_BONE_LENGTH;
const none = new Uint8Array(JOINT_COUNT);

/** A standing pose with the right wrist at `target(positions)`, as features (two-bone IK, elbow out). */
function armAt(target: (pos: Float64Array) => [number, number, number]): Float64Array {
  const pos = positionsOf(standingFeatures(0));
  placeRightArm(pos, target(pos), [-0.3, -1, 0.2]);
  const f = new Float64Array(FEATURE_SIZE);
  encodePose(pos, f);
  return f;
}
// The wrist behind the spine line: the forearm crosses the torso's capsule.
const through = armAt((p) => {
  const s = readVec3(p, J.SpineMid);
  return [s[0] + 0.05, s[1] + 0.05, s[2] - 0.02];
});
const depthOf = (f: ArrayLike<number>): number => armPenetration(positionsOf(f, ROOT), 'right');

describe('ArmsClear on hand-made poses', () => {
  it('turns a blending upper arm out of the torso; the elbow, wrist and hand keep their own rotations', () => {
    expect(depthOf(through)).toBeGreaterThan(0.02);
    const c = new ArmsClear();
    const shown = Float64Array.from(through);
    const moved = c.apply(shown, ROOT, L, [false, true], () => 1, none);
    expect(moved).toBe(true);
    expect(depthOf(shown)).toBeLessThan(0);
    for (const j of [J.WristRight, J.HandRight, J.HandTipRight, J.ThumbRight])
      expect(angleBetween(jointRotation(shown, 0, j), jointRotation(through, 0, j))).toBeLessThan(1e-6);
    // Only the right upper arm's slot changed, and its offset says by how much.
    for (let c3 = 0; c3 < FEATURE_SIZE; c3++)
      if (Math.floor(c3 / 3) !== J.ElbowRight) expect(shown[c3]).toBe(through[c3]);
    expect(c.offsets[J.ElbowRight]).toBeGreaterThan(0.05);
    expect(c.offsets[J.ElbowLeft]).toBe(0);
  });

  it('leaves an arm that does not blend (the operator’s own, or a segment played as it is), and a clear one', () => {
    const c = new ArmsClear();
    const shown = Float64Array.from(through);
    expect(c.apply(shown, ROOT, L, [true, false], () => 1, none)).toBe(false);
    expect([...shown]).toEqual([...through]);
    const standing = standingFeatures(0);
    const clear = Float64Array.from(standing);
    expect(c.apply(clear, ROOT, L, [true, true], () => 1, none)).toBe(false);
    expect([...clear]).toEqual([...standing]);
  });

  it('turns no faster than the pace as the correction comes, and goes back to the pose given the same way', () => {
    const c = new ArmsClear();
    const pace = 0.02;
    const elbow = (f: ArrayLike<number>) => jointRotation(f, 0, J.ElbowRight);
    const standing = standingFeatures(0);
    // The arm at rest, then through the torso (a jump in the pose given: its own step sets the limit),
    // held there, then back at rest.
    const given = [standing, ...Array(6).fill(through), ...Array(8).fill(standing)] as Float64Array[];
    const shown: Float64Array[] = [];
    for (const g of given) {
      const s = Float64Array.from(g);
      c.apply(s, ROOT, L, [false, true], () => pace, none);
      shown.push(s);
    }
    const own = angleBetween(elbow(standing), elbow(through));
    for (let t = 1; t < shown.length; t++) {
      const step = angleBetween(elbow(shown[t]!), elbow(shown[t - 1]!));
      const givenStep = angleBetween(elbow(given[t]!), elbow(given[t - 1]!));
      expect(step).toBeLessThanOrEqual(Math.max(pace, givenStep) + 1e-6);
    }
    expect(own).toBeGreaterThan(pace);
    // Held through the torso long enough, the arm is out of it.
    expect(depthOf(shown[6]!)).toBeLessThan(0);
    // Back at rest, the correction goes at the pace (beyond the jump back, the pose's own step), and ends.
    expect(c.offsets[J.ElbowRight]).toBe(0);
    expect([...shown.at(-1)!]).toEqual([...standing]);
  });
});

describe('ArmsClear on development stretch 610058 (committed models)', () => {
  it('keeps the forearms out of the head and torso as they blend back from nobody tracked', async () => {
    const { rec, models, settings } = await freshSynthCase('stretch', 610058);
    // Its second dropout (25.30-26.13 s) made longer than a bridged gap (BRIDGE_SECONDS), so the arms
    // lowered meanwhile come back from the idle motion.
    for (let t = Math.round(25.3 * rec.fps); t < Math.round(26.6 * rec.fps); t++) rec.present[t] = 0;
    const recorder = new OutputRecorder(rec);
    await scoreRecording(rec, models, settings, (f) => recorder.add(f));
    const out = recorder.finish();
    const depth = interpenetration(out);
    // Without it: 18 frames, down to 4 cm through the head and then the torso.
    let deepest = 0;
    let frames = 0;
    for (let t = 0; t < out.frames; t++) {
      if (depth[t]! > 0) frames++;
      deepest = Math.max(deepest, depth[t]!);
    }
    expect(frames).toBe(0);
    expect(deepest).toBe(0);
    const judged = await judgeOutput(inputTrack(rec), out, models, settings);
    expect(judged.summary.worstSeamStepRatio).toBeLessThanOrEqual(1.0005);
  });
});
