/**
 * The pipeline with the committed models on a real Kinect v2 recording, and a tracking fault of real
 * sensors: the lower leg jumps 25 cm across the other for a third of a second. Marked tracked, that is a
 * crossed leg to replace; marked inferred (Kinect's guess), it is not evidence, and nothing is replaced.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { Recording } from '../../src/core/recording/recording.js';
import { J, JOINT_COUNT } from '../../src/core/skeleton/joints.js';
import { readRecording } from '../../src/io/read-recording.js';
import { loadModels } from '../../src/models/load.js';
import { REPO_MODELS_DIR, fsModelSource } from '../../src/models/node/fs-source.js';
import { scoreRecording } from '../../src/pipeline/pipeline.js';
import { DEFAULT_SETTINGS } from '../../src/pipeline/settings.js';

const TEXT = readFileSync(new URL('../../public/samples/labanotation/Ges01_wavehand.csv', import.meta.url), 'utf8');

function withAnkleJump(rec: Recording, confidence: number, from: number, to: number): Recording {
  const positions = rec.positions.slice();
  const conf = rec.confidence.slice();
  for (let f = from; f < to; f++) {
    for (const j of [J.KneeLeft, J.AnkleLeft, J.FootLeft]) {
      const i = (f * JOINT_COUNT + j) * 3;
      positions[i] = positions[i]! - 0.25; // 25 cm towards the performer's right, then back
      conf[f * JOINT_COUNT + j] = confidence;
    }
  }
  return { ...rec, positions, confidence: conf };
}

describe('pipeline: scores read only from measured joints', () => {
  it('replaces a leg whose tracked shin jumps across the other, not one whose inferred shin does', async () => {
    const models = await loadModels(fsModelSource(REPO_MODELS_DIR));
    const rec = await readRecording({ name: 'Ges01_wavehand.csv', data: TEXT });
    const from = 60;
    const to = 70;
    const legFlagged = async (r: Recording): Promise<number> => {
      const { frames } = await scoreRecording(r, models, DEFAULT_SETTINGS);
      return frames.filter((o) => o.flaggedParts.includes('left_leg')).length;
    };
    expect(await legFlagged(rec)).toBe(0);
    expect(await legFlagged(withAnkleJump(rec, 1, from, to))).toBeGreaterThan(5);
    const inferred = withAnkleJump(rec, 0.5, from, to);
    expect(await legFlagged(inferred)).toBe(0);
    // Only the knee, ankle and foot were guessed: the leg is still tracked (its hip bone is measured).
    const { frames } = await scoreRecording(inferred, models, DEFAULT_SETTINGS);
    expect(frames.some((o) => o.untrackedParts.includes('left_leg'))).toBe(false);
    // With the whole leg inferred, it is reported untracked.
    const all = withAnkleJump(rec, 0.5, from, to);
    for (let f = from; f < to; f++) all.confidence[f * JOINT_COUNT + J.HipLeft] = 0.5;
    const out = await scoreRecording(all, models, DEFAULT_SETTINGS);
    expect(out.frames[from + 2]!.untrackedParts).toEqual(['left_leg']);
    expect(out.frames[to + 20]!.untrackedParts).toEqual([]);
  });
});
