/*
 * The pipeline with the committed models on a real Kinect v2 recording, and a tracking fault of real
 * sensors: the lower leg jumps 25 cm across the other for a third of a second. Marked tracked, that is a
 * crossed leg to replace; marked inferred (Kinect's guess), it is not evidence, and nothing is replaced;
 * guessed only at the knee, with the ankles measured, it is a crossing still.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { Recording } from '../../../src/core/recording/recording.js';
import type { PartName } from '../../../src/core/skeleton/joints.js';
import { J, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { readRecording } from '../../../src/io/read-recording.js';
import { loadModels } from '../../../src/models/load.js';
import { REPO_MODELS_DIR, fsModelSource } from '../../../src/models/node/fs-source.js';
import { createPipeline, firstTrackedRoot, scoreRecording } from '../../../src/pipeline/index.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';

const TEXT = readFileSync(new URL('../../../public/samples/labanotation/Ges01_wavehand.csv', import.meta.url), 'utf8');

/** `guessed`: the joints of the shin given `confidence` (the rest of it stays measured). */
function withAnkleJump(
  rec: Recording,
  confidence: number,
  from: number,
  to: number,
  guessed: readonly number[] = [J.KneeLeft, J.AnkleLeft, J.FootLeft],
): Recording {
  const positions = rec.positions.slice();
  const conf = rec.confidence.slice();
  for (let f = from; f < to; f++) {
    for (const j of [J.KneeLeft, J.AnkleLeft, J.FootLeft]) {
      const i = (f * JOINT_COUNT + j) * 3;
      positions[i] = positions[i]! - 0.25; // 25 cm towards the performer's right, then back
      if (guessed.includes(j)) conf[f * JOINT_COUNT + j] = confidence;
    }
  }
  return { ...rec, positions, confidence: conf };
}

let models: ReturnType<typeof loadModels> | undefined;
/** The frames of the wave recording `r` (scored with the committed models) that flag any of `legs`. */
async function legFrames(r: Recording, legs: readonly PartName[] = ['left_leg']): Promise<number> {
  models ??= loadModels(fsModelSource(REPO_MODELS_DIR));
  const { frames } = await scoreRecording(r, await models, DEFAULT_SETTINGS);
  return frames.filter((o) => o.flaggedParts.some((q) => legs.includes(q))).length;
}
const waveRecording = (): Promise<Recording> => readRecording({ name: 'Ges01_wavehand.csv', data: TEXT });

describe('pipeline: scores read only from measured joints', () => {
  it('replaces a leg whose tracked shin jumps across the other, not one whose inferred shin does', async () => {
    const models = await loadModels(fsModelSource(REPO_MODELS_DIR));
    const rec = await waveRecording();
    const from = 60;
    const to = 70;
    const legFlagged = (r: Recording): Promise<number> => legFrames(r);
    expect(await legFlagged(rec)).toBe(0);
    expect(await legFlagged(withAnkleJump(rec, 1, from, to))).toBeGreaterThan(5);
    const inferred = withAnkleJump(rec, 0.5, from, to);
    expect(await legFlagged(inferred)).toBe(0);
    // Measured at the ankles and guessed at the knee (Kinect hides the knee behind the other leg first):
    // the crossing is still seen, since a guessed knee hardly moves where the ankles are read to be.
    expect(await legFlagged(withAnkleJump(rec, 0.5, from, to, [J.KneeLeft]))).toBeGreaterThan(5);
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

  it('sees a crossing whose ankle behind is guessed once the measured ankle in front is past the midline', async () => {
    const rec = await waveRecording();
    const from = 60;
    const to = 70;
    const flagged = (r: Recording): Promise<number> => legFrames(r, ['left_leg', 'right_leg']);
    /** Kinect guesses the right leg's knee, ankle and foot (behind the left) over the same frames. */
    const behindGuessed = (r: Recording): Recording => {
      const confidence = r.confidence.slice();
      for (let f = from; f < to; f++)
        for (const j of [J.KneeRight, J.AnkleRight, J.FootRight]) confidence[f * JOINT_COUNT + j] = 0.5;
      return { ...r, confidence };
    };
    // The measured left shin crosses 25 cm over, in front of the guessed right one: replaced.
    expect(await flagged(behindGuessed(withAnkleJump(rec, 1, from, to)))).toBeGreaterThan(5);
    // The right leg guessed while the left stands on its own side: nothing to read, nothing replaced.
    expect(await flagged(behindGuessed(rec))).toBe(0);
  });
});

describe('pipeline: contact channels read only measured hand points', () => {
  it("hands the model each row's measured flags, in batches and live alike, and they change only the windows they are in", async () => {
    const models = await loadModels(fsModelSource(REPO_MODELS_DIR));
    const rec = await readRecording({ name: 'Ges01_wavehand.csv', data: TEXT });
    const from = 60;
    const to = 90;
    const guessed: Recording = { ...rec, confidence: rec.confidence.slice() };
    for (let f = from; f < to; f++)
      for (const j of [J.HandTipLeft, J.ThumbLeft, J.HandTipRight, J.ThumbRight])
        guessed.confidence[f * JOINT_COUNT + j] = 0.5;
    // A spy on the real model: per call, the last row of each window (its own frame). The detector's
    // windows come first; a second call scores again, as shown, the windows whose hand guess moves a
    // contact channel (window-masks.ts), with the guessed points counted.
    const calls: number[][][] = [];
    const spy = {
      window: models.reliability.window,
      score: (w: Float32Array, b: number, m?: Uint8Array) => {
        const rows: number[][] = [];
        for (let k = 0; k < b; k++) {
          const row = (k * spy.window + spy.window - 1) * JOINT_COUNT;
          rows.push(m ? Array.from(m.subarray(row, row + JOINT_COUNT)) : []);
        }
        calls.push(rows);
        return models.reliability.score(w, b, m);
      },
    };
    const spied = { ...models, reliability: spy };
    const plain = await scoreRecording(rec, models, DEFAULT_SETTINGS);
    const batch = await scoreRecording(guessed, spied, DEFAULT_SETTINGS, undefined, { batch: rec.frameCount });
    const lastRows = calls[0]!;
    expect(lastRows).toHaveLength(rec.frameCount);
    for (let f = 0; f < rec.frameCount; f++)
      expect(lastRows[f]![J.HandTipLeft], `frame ${f}`).toBe(f >= from && f < to ? 0 : 1);
    const shownRows = calls.slice(1).flat();
    expect(calls.length).toBeLessThanOrEqual(2);
    for (const r of shownRows) expect(r[J.HandTipLeft]).toBe(1);
    // Live, frame by frame: the same flags (a lone window runs as a pair) and the same scores.
    calls.length = 0;
    const live = createPipeline(spied, DEFAULT_SETTINGS, { initialRoot: firstTrackedRoot(guessed) });
    const liveScores: Float32Array[] = [];
    const liveRows: number[][] = [];
    for (let i = 0; i < guessed.frameCount; i++) {
      const first = calls.length;
      const o = await live.step({
        positions: guessed.positions.subarray(i * 75, (i + 1) * 75),
        confidence: guessed.confidence.subarray(i * 25, (i + 1) * 25),
      });
      liveRows.push(calls[first]![0]!);
      if (o) liveScores.push(o.scores);
    }
    for (const o of await live.flush()) liveScores.push(o.scores);
    for (let f = 0; f < rec.frameCount; f++) expect(liveRows[f]![J.HandTipLeft]).toBe(f >= from && f < to ? 0 : 1);
    for (let f = 0; f < rec.frameCount; f++)
      expect(Array.from(liveScores[f]!), `frame ${f}`).toEqual(Array.from(batch.frames[f]!.scores));
    // Same positions, fewer measured points: only frames whose windows hold a guessed row can differ.
    const W = models.reliability.window;
    const ahead = models.thresholds.lookaheadFrames ?? 0;
    const hold = models.thresholds.holdFrames ?? 1;
    const differs = (f: number): boolean =>
      Array.from(plain.frames[f]!.scores).some((v, j) => v !== batch.frames[f]!.scores[j]);
    for (let f = 0; f < from - ahead; f++) expect(differs(f), `frame ${f}`).toBe(false);
    for (let f = to + W + hold; f < rec.frameCount; f++) expect(differs(f), `frame ${f}`).toBe(false);
    expect(Array.from({ length: to - from }, (_, k) => differs(from + k)).some(Boolean)).toBe(true);
  });
});
