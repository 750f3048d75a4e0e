import { describe, expect, it } from 'vitest';
import { J, JOINT_COUNT, PART_COUNT } from '../../../src/core/skeleton/joints.js';
import { evaluateMethod, replacedMask, type RecordingScores } from '../../../src/eval/recording-eval.js';
import { DEFAULT_SETTINGS, validateSettings } from '../../../src/pipeline/settings.js';
import type { LabelFile } from '../../../src/labels/label-file.js';

/** Ten frames: nobody in frame 0; the right hand scores high in 4-7 (proposed) and in 6-9 (baseline). */
function scores(): RecordingScores {
  const n = 10;
  const s: RecordingScores = {
    frameCount: n,
    present: new Uint8Array(n).fill(1),
    proposed: new Float32Array(n * JOINT_COUNT).fill(0.05),
    baseline: new Float32Array(n * JOINT_COUNT).fill(0.2),
    partFlags: new Uint8Array(n * PART_COUNT),
    modelThresholds: new Float32Array(JOINT_COUNT).fill(0.1),
  };
  s.present[0] = 0;
  s.proposed.fill(NaN, 0, JOINT_COUNT);
  s.baseline.fill(NaN, 0, JOINT_COUNT);
  for (let f = 4; f < 8; f++) s.proposed[f * JOINT_COUNT + J.HandRight] = 0.1 + f / 100; // 1.4 .. 1.7 x threshold
  for (let f = 6; f < 10; f++) s.baseline[f * JOINT_COUNT + J.HandRight] = 1.5;
  s.partFlags[5 * PART_COUNT + 3] = 1;
  return s;
}

const LABELS: LabelFile = {
  version: 1,
  frameCount: 10,
  fps: 30,
  segments: [{ start: 3, end: 8, label: 'inappropriate', parts: ['right_arm'] }],
};

describe('recording evaluation', () => {
  it('scores each method against the labels at the settings operating threshold', () => {
    const settings = validateSettings({ ...DEFAULT_SETTINGS });
    const p = evaluateMethod(scores(), LABELS, 'proposed', settings);
    // Labelled 3..7; proposed flags 4..7 (frame 3 at 0.5x); frame 0 unscored.
    expect(p.summary).toMatchObject({ tp: 4, fp: 0, fn: 1, tn: 4, frames: 9, skipped: 1, threshold: 1 });
    expect(p.summary.auc).toBeCloseTo(0.9, 12); // frame 3 ties the 4 appropriate frames: 18 of 20 pairs
    expect(p.frameScores[5]).toBeCloseTo(1.5, 5);
    const b = evaluateMethod(scores(), LABELS, 'baseline', settings);
    expect(b.summary).toMatchObject({ tp: 2, fp: 2, fn: 3, tn: 2 });
    // A higher operating threshold through the settings.
    const strict = evaluateMethod(
      scores(),
      LABELS,
      'proposed',
      validateSettings({ ...DEFAULT_SETTINGS, thresholdScale: 1.55 }),
    );
    expect(strict.summary).toMatchObject({ tp: 2, fn: 3, threshold: 1.55 });
    expect([...replacedMask(scores())]).toEqual([0, 0, 0, 0, 0, 1, 0, 0, 0, 0]);
  });

  it('refuses labels of another length', () => {
    expect(() =>
      evaluateMethod(scores(), { ...LABELS, frameCount: 11 }, 'proposed', validateSettings({}), 1, 'l.json'),
    ).toThrow(/l\.json, field "frameCount": the labels are for 11 frames/);
  });
});
