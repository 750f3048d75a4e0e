/*
 * WindowMasks: the shown flags beside the measured ones, counting the sensor's own hand guesses (not a
 * reader's placed joints), and which windows need the pose scored again as shown. Then the whole path on
 * a development yawn whose inferred hand tip at the mouth the detector does not count and the judge does.
 */
import { describe, expect, it } from 'vitest';
import { J, JOINT_COUNT, PART_NAMES } from '../../../src/core/skeleton/joints.js';
import { inputTrack, judgeOutput, OutputRecorder } from '../../../src/eval/output-quality/index.js';
import { createPipeline, type FrameOutput, FLAG_GUESS, scoreRecording } from '../../../src/pipeline/index.js';
import { type PreparedFrame, prepareInput } from '../../../src/pipeline/input-check.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';
import { WindowMasks } from '../../../src/pipeline/window-masks.js';
import { outputBytes } from './pipeline-fixtures.js';
import { freshSynthCase } from './validation-case.js';

const W = 4;
const RIGHT = 2;
const RIGHT_ARM = PART_NAMES.indexOf('right_arm');

// Development yawn 610028 (a seed in no split): at frame 1420 the right hand is at the mouth and Kinect
// only infers its tip (face channel 0.215 without the tip, 0.267 with it); at 1405 the tip is inferred
// as the hand is still rising, away from the face (0.000 either way); at 1400 the tip is measured.
const { rec, models, settings } = await freshSynthCase('yawn', 610028);
const frameAt = (f: number, change?: (confidence: Float32Array) => void): PreparedFrame => {
  const confidence = rec.confidence.slice(f * JOINT_COUNT, (f + 1) * JOINT_COUNT);
  change?.(confidence);
  return prepareInput({ positions: rec.positions.subarray(f * 75, (f + 1) * 75), confidence }, f, DEFAULT_SETTINGS)!;
};
const at = (rows: Uint8Array, row: number, j: number): number => rows[row * JOINT_COUNT + j]!;

function pushed(masks: WindowMasks, ...frames: PreparedFrame[]): void {
  for (const p of frames) {
    masks.take(p);
    masks.push();
  }
}

describe('WindowMasks', () => {
  it("counts the sensor's guessed hand tip at the mouth in the shown flags, and asks for the window again", () => {
    expect(rec.confidence[1420 * JOINT_COUNT + J.HandTipRight]).toBeLessThan(0.75);
    expect(rec.confidence[1400 * JOINT_COUNT + J.HandTipRight]).toBeGreaterThanOrEqual(0.75);
    const masks = new WindowMasks(W, models);
    const measured = new Uint8Array(W * JOINT_COUNT);
    const shown = new Uint8Array(W * JOINT_COUNT);
    pushed(masks, frameAt(1400));
    masks.take(frameAt(1420));
    const sides = masks.windowWith(W, measured, shown);
    expect(sides).toBe(RIGHT);
    expect(at(measured, W - 1, J.HandTipRight)).toBe(0);
    expect(at(shown, W - 1, J.HandTipRight)).toBe(1);
    // The rows before it had the tip measured: the same in both.
    expect(at(measured, W - 2, J.HandTipRight)).toBe(1);
    expect(at(shown, W - 2, J.HandTipRight)).toBe(1);
    // Pushed, window() gives what windowWith() gave; the guess stays in the window for W frames.
    masks.push();
    const again = new Uint8Array(W * JOINT_COUNT);
    expect(masks.window(W, measured, again)).toBe(RIGHT);
    expect([...again]).toEqual([...shown]);
    pushed(masks, frameAt(1400), frameAt(1400), frameAt(1400));
    expect(masks.window(W, measured, shown)).toBe(RIGHT);
    pushed(masks, frameAt(1400));
    expect(masks.window(W, measured, shown)).toBe(0);
  });

  it('never counts a joint not measured since the reset (a reader places it), nor a guess that moves no channel', () => {
    const measured = new Uint8Array(W * JOINT_COUNT);
    const shown = new Uint8Array(W * JOINT_COUNT);
    // The tip never measured since the reset: placed, as a reader without hand tips gives it.
    const placed = (c: Float32Array) => {
      c[J.HandTipRight] = 0.5;
    };
    const masks = new WindowMasks(W, models);
    pushed(masks, frameAt(1400, placed));
    masks.take(frameAt(1420));
    expect(masks.windowWith(W, measured, shown)).toBe(0);
    expect(at(shown, W - 1, J.HandTipRight)).toBe(0);
    // Measured, then a reset (nobody tracked): forgotten.
    masks.clear();
    pushed(masks, frameAt(1400));
    masks.clear();
    masks.take(frameAt(1420));
    expect(masks.windowWith(W, measured, shown)).toBe(0);
    // The tip guessed with the hand away from the face and hips: counted as shown, but nothing to redo.
    expect(rec.confidence[1405 * JOINT_COUNT + J.HandTipRight]).toBeLessThan(0.75);
    pushed(masks, frameAt(1400));
    masks.take(frameAt(1405));
    expect(masks.windowWith(W, measured, shown)).toBe(0);
    expect(at(shown, W - 1, J.HandTipRight)).toBe(1);
  });

  it('is a checkpoint: copyFrom gives back the windows and what was seen', () => {
    const a = new WindowMasks(W, models);
    const b = new WindowMasks(W, models);
    pushed(a, frameAt(1400));
    b.copyFrom(a);
    a.clear();
    b.take(frameAt(1420));
    expect(b.windowWith(W, new Uint8Array(W * JOINT_COUNT), new Uint8Array(W * JOINT_COUNT))).toBe(RIGHT);
  });
});

describe('The pose as shown, guessed hand tip and all, on development yawn 610028 (committed models)', () => {
  it('replaces the arm whose guessed tip is shown at the mouth, and the judge flags no output frame', async () => {
    const recorder = new OutputRecorder(rec);
    const guarded: number[] = [];
    await scoreRecording(rec, models, settings, (f) => {
      recorder.add(f);
      if (f.partFlags[RIGHT_ARM] === FLAG_GUESS) guarded.push(f.i);
    });
    // Before the shown pose counted the guessed tip, the arm went on showing it there: 50 frames flagged.
    const judged = await judgeOutput(inputTrack(rec), recorder.finish(), models, settings);
    expect(judged.summary.flaggedFrames).toBe(0);
    expect(guarded.some((i) => i >= 1405 && i < 1440)).toBe(true);
    expect(judged.summary.worstSeamStepRatio).toBeLessThanOrEqual(1.0005);
  });
});

describe('The shown pass, live and batched', () => {
  it('gives the same bits frame by frame, in groups and for the whole recording', async () => {
    // 1360-1500: the hand rises to the mouth, the tip guessed there, and the arm is replaced for it.
    const from = 1360;
    const n = 140;
    const part = {
      fps: rec.fps,
      frameCount: n,
      positions: rec.positions.slice(from * 75, (from + n) * 75),
      confidence: rec.confidence.slice(from * JOINT_COUNT, (from + n) * JOINT_COUNT),
      present: new Uint8Array(n).fill(1),
    };
    const input = (f: number) => ({
      positions: part.positions.subarray(f * 75, (f + 1) * 75),
      confidence: part.confidence.subarray(f * JOINT_COUNT, (f + 1) * JOINT_COUNT),
    });
    const batch = (await scoreRecording(part, models, settings, undefined, { batch: 16 })).frames;
    expect(batch.some((f) => f.partFlags[RIGHT_ARM] === FLAG_GUESS)).toBe(true);
    const initialRoot = batch[0]!.root;
    const one = createPipeline(models, settings, { initialRoot });
    const grouped = createPipeline(models, settings, { initialRoot });
    const a: FrameOutput[] = [];
    const b: FrameOutput[] = [];
    for (let f = 0; f < n; f++) {
      const o = await one.step(input(f));
      if (o) a.push(o);
    }
    for (let f = 0; f < n; f += 3) {
      for (const r of await grouped.stepMany([0, 1, 2].filter((k) => f + k < n).map((k) => input(f + k))))
        if ('output' in r && r.output) b.push(r.output);
    }
    a.push(...(await one.flush()));
    b.push(...(await grouped.flush()));
    expect(a).toHaveLength(n);
    expect(outputBytes(a).equals(outputBytes(batch))).toBe(true);
    expect(outputBytes(b).equals(outputBytes(batch))).toBe(true);
  });
});
