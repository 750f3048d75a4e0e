/*
 * The corrected motion judged through the pipeline: a blend never borrows a tracking glitch's speed,
 * and `decorum score` reports the output measures in its summary.
 */
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it, vi } from 'vitest';
import { readVec3, writeVec3 } from '../../../../src/core/math/vec3.js';
import { FEATURE_SIZE, J, JOINT_COUNT, PART_JOINTS } from '../../../../src/core/skeleton/joints.js';
import type { Models, MotionSegment, ReliabilityModel } from '../../../../src/models/model-types.js';
import { scoreRecording } from '../../../../src/pipeline/index.js';
import { DEFAULT_SETTINGS } from '../../../../src/pipeline/settings.js';
import { runCli } from '../../../../src/cli/run.js';
import { REPO_MODELS_DIR } from '../../../../src/models/node/fs-source.js';
import {
  FPS,
  jointStep,
  noseScratchRecording,
  OneSegmentSelector,
  standingFeatures,
} from '../../pipeline/pipeline-fixtures.js';

/** Flags the right arm while its forearm is bent more than 1.9 rad (the last frame of the window). */
class BentArm implements ReliabilityModel {
  readonly window = 30;
  async score(windows: Float32Array, batch: number): Promise<Float32Array> {
    const out = new Float32Array(batch * JOINT_COUNT).fill(0.1);
    for (let b = 0; b < batch; b++) {
      const o = (b * this.window + this.window - 1) * FEATURE_SIZE + J.WristRight * 3;
      const bend = Math.hypot(windows[o]!, windows[o + 1]!, windows[o + 2]!);
      for (const j of PART_JOINTS.right_arm) out[b * JOINT_COUNT + j] = bend / 1.9;
    }
    return out;
  }
}

/** One segment: standing, its right hand tip turned 1.5 rad from the forearm's line. */
function models(): Models {
  const frames = new Float32Array(90 * FEATURE_SIZE);
  for (let t = 0; t < 90; t++) {
    const f = standingFeatures(t / FPS);
    f[J.HandTipRight * 3 + 1] = 1.5;
    frames.set(f, t * FEATURE_SIZE);
  }
  const seg: MotionSegment = { index: 0, name: 'idle-a', frames, length: 90, idle: true };
  return {
    reliability: new BentArm(),
    selector: new OneSegmentSelector(),
    library: { segments: [seg], channelScale: new Float32Array(FEATURE_SIZE).fill(0.5) },
    thresholds: { joint: new Float32Array(JOINT_COUNT).fill(1) },
    card: {},
  };
}

describe('a blend into the library', () => {
  it('never borrows the speed of a tracking glitch just before it', async () => {
    const m = models();
    const { rec } = noseScratchRecording(200, { start: 60, reach: 15, hold: 60 });
    const first = (await scoreRecording(rec, m, DEFAULT_SETTINGS)).frames.findIndex((f) => f.segment !== null);
    expect(first).toBeGreaterThan(10);
    // The sensor's hand tip flips back through the hand for one frame, two frames before the switch.
    const g = first - 2;
    const pos = rec.positions.subarray(g * FEATURE_SIZE, (g + 1) * FEATURE_SIZE);
    const h = readVec3(pos, J.HandRight);
    const tip = readVec3(pos, J.HandTipRight);
    writeVec3(pos, J.HandTipRight, [2 * h[0] - tip[0], 2 * h[1] - tip[1], 2 * h[2] - tip[2]]);
    const { frames } = await scoreRecording(rec, m, DEFAULT_SETTINGS);
    expect(frames[first]!.segment).not.toBeNull();
    let worst = 0;
    for (let t = first; t < first + 30; t++)
      worst = Math.max(worst, jointStep(frames[t]!.features, frames[t - 1]!.features, J.HandTipRight));
    // The 1.5 rad offset fades at the motions' own pace, not in a frame or two at the glitch's.
    expect(worst).toBeLessThan(0.35);
  });
});

describe('decorum score: the output summary', () => {
  const tmp = mkdtempSync(join(tmpdir(), 'decorum-output-'));
  afterAll(() => rmSync(tmp, { recursive: true, force: true }));
  it('carries flaggedFrames, worstSeamStepRatio, addedGestures, interpenetrationFrames, footSlideMm after the rest', async () => {
    const out = join(tmp, 's.json');
    const sample = new URL('../../../../public/samples/generated/nose-scratch-left.json', import.meta.url).pathname;
    const spy = vi.spyOn(process.stderr, 'write').mockImplementation(() => true);
    try {
      expect(
        await runCli([
          'score',
          sample,
          '--models',
          process.env.DECORUM_MODELS ?? REPO_MODELS_DIR,
          '--no-pose',
          '-o',
          out,
        ]),
      ).toBe(0);
    } finally {
      spy.mockRestore();
    }
    const doc = JSON.parse(readFileSync(out, 'utf8'));
    expect(Object.keys(doc.summary)).toEqual([
      'frames',
      'present',
      'bridged',
      'idle',
      'flagged',
      'parts',
      'byMethod',
      'replacements',
      'segments',
      'method',
      'output',
    ]);
    expect(Object.keys(doc.summary.output)).toEqual([
      'flaggedFrames',
      'worstSeamStepRatio',
      'addedGestures',
      'interpenetrationFrames',
      'footSlideMm',
    ]);
    for (const v of Object.values(doc.summary.output)) expect(Number.isFinite(v)).toBe(true);
    expect(doc.summary.output.flaggedFrames).toBeLessThanOrEqual(doc.summary.frames);
  }, 60_000);
});
