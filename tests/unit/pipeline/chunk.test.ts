/* FrameChunkBuilder: the one packing of pipeline outputs that the scoring worker and the live worker post. */
import { describe, expect, it } from 'vitest';
import { FEATURE_SIZE, JOINT_COUNT, PART_COUNT } from '../../../src/core/skeleton/joints.js';
import { ScoreTrack } from '../../../src/scoring/score-track.js';
import { LiveChunkBuilder } from '../../../src/live/live-chunk.js';
import { FrameChunkBuilder, chunkBuffers } from '../../../src/pipeline/chunk.js';
import type { FrameOutput } from '../../../src/pipeline/index.js';

/** An output whose every field encodes i. */
function output(i: number): FrameOutput {
  const partFlags = new Uint8Array(PART_COUNT);
  partFlags[i % PART_COUNT] = 1 + (i % 3);
  const jointFlags = new Uint8Array(JOINT_COUNT);
  jointFlags[i % JOINT_COUNT] = 2;
  return {
    i,
    present: i % 4 !== 0,
    idle: i % 4 === 0,
    scores: Float32Array.from({ length: JOINT_COUNT }, (_, j) => i + j / 100),
    baselineScores: new Float32Array(JOINT_COUNT).fill(i / 2),
    jointFlags,
    partFlags,
    flaggedJoints: [],
    flaggedParts: [],
    untrackedParts: [],
    segment: i % 2 ? { index: i % 7, name: 'x', tau: 3 * i } : null,
    features: Float32Array.from({ length: FEATURE_SIZE }, (_, c) => i + c / 1000),
    root: { position: [i, 1, -i], heading: i / 100 },
    blending: false,
    offsets: new Float32Array(JOINT_COUNT),
  };
}

/** Checks frame k of a chunk against output(i). */
function expectFrame(c: ReturnType<FrameChunkBuilder['take']>['chunk'], k: number, i: number): void {
  const o = output(i);
  expect(Array.from(c.scores.subarray(k * JOINT_COUNT, (k + 1) * JOINT_COUNT))).toEqual(Array.from(o.scores));
  expect(Array.from(c.baselineScores.subarray(k * JOINT_COUNT, (k + 1) * JOINT_COUNT))).toEqual(
    Array.from(o.baselineScores),
  );
  expect(Array.from(c.jointFlags.subarray(k * JOINT_COUNT, (k + 1) * JOINT_COUNT))).toEqual(Array.from(o.jointFlags));
  expect(Array.from(c.partFlags.subarray(k * PART_COUNT, (k + 1) * PART_COUNT))).toEqual(Array.from(o.partFlags));
  expect(Array.from(c.features.subarray(k * FEATURE_SIZE, (k + 1) * FEATURE_SIZE))).toEqual(Array.from(o.features));
  expect([c.present[k], c.idle[k], c.segment[k], c.tau[k]]).toEqual([
    o.present ? 1 : 0,
    o.idle ? 1 : 0,
    o.segment?.index ?? -1,
    o.segment?.tau ?? 0,
  ]);
  expect(Array.from(c.rootPos.subarray(k * 3, k * 3 + 3))).toEqual(o.root.position);
  expect(c.heading[k]).toBeCloseTo(o.root.heading, 6);
}

describe('FrameChunkBuilder', () => {
  it('packs consecutive outputs into trimmed, transferable chunks that ScoreTrack and the live view read', () => {
    const b = new FrameChunkBuilder(4);
    for (let i = 10; i < 14; i++) b.add(output(i));
    expect(b.full).toBe(true);
    expect(() => b.add(output(14))).toThrow(RangeError);
    const first = b.take();
    expect(b.count).toBe(0);
    // The next chunk reuses the builder's arrays: the first one is a copy and keeps its frames.
    b.add(output(3), 40);
    b.add(output(4), 41);
    const second = b.take();
    expect([first.chunk.start, first.chunk.count, second.chunk.start, second.chunk.count]).toEqual([10, 4, 40, 2]);
    for (let k = 0; k < 4; k++) expectFrame(first.chunk, k, 10 + k);
    for (let k = 0; k < 2; k++) expectFrame(second.chunk, k, 3 + k);
    // Trimmed to its frames, and every array has its own buffer, all in the transfer list.
    expect(second.chunk.features.length).toBe(2 * FEATURE_SIZE);
    expect(second.chunk.features.buffer.byteLength).toBe(2 * FEATURE_SIZE * 4);
    expect(new Set(second.transfer).size).toBe(12);
    expect(second.transfer).toEqual(chunkBuffers(second.chunk));
    // Transferring works (no buffer listed twice) and the receiver gets the same frames.
    const received = structuredClone(first.chunk, { transfer: first.transfer });
    expect(first.chunk.scores.byteLength).toBe(0);
    const track = new ScoreTrack(50);
    track.currentJob = 1;
    expect(track.write(1, received)).toBe(true);
    expect(Array.from(track.featuresAt(12))).toEqual(Array.from(output(12).features));
    expect(track.segment[11]).toBe(output(11).segment!.index);
    expect(() => new FrameChunkBuilder(0)).toThrow(RangeError);
  });

  it('is what the live chunk is made of: the same frames, plus the input skeleton and its times', () => {
    const live = new LiveChunkBuilder(3);
    const plain = new FrameChunkBuilder(3);
    const positions = new Float32Array(FEATURE_SIZE).fill(0.5);
    for (let i = 7; i < 10; i++) {
      const tick = {
        index: i,
        time: i / 30,
        positions: i === 8 ? null : positions,
        confidence: null,
        sourceTime: (i - 1) / 30,
      };
      live.add(tick, output(i), i !== 9);
      plain.add(output(i));
    }
    const { chunk, transfer } = live.take();
    const { chunk: same } = plain.take();
    for (const key of Object.keys(same) as (keyof typeof same)[]) expect(chunk[key]).toEqual(same[key]);
    expect(Array.from(chunk.inputPresent)).toEqual([1, 0, 1]);
    expect(Array.from(chunk.inputConfidence.subarray(0, JOINT_COUNT))).toEqual(new Array(JOINT_COUNT).fill(1));
    expect(Array.from(chunk.inputConfidence.subarray(JOINT_COUNT, 2 * JOINT_COUNT))).toEqual(
      new Array(JOINT_COUNT).fill(0),
    );
    expect(chunk.sourceTime[0]).toBeCloseTo((6 / 30) * 1000, 9);
    expect(chunk.sourceTime[2]).toBeNaN();
    expect(new Set(transfer).size).toBe(18);
    structuredClone(chunk, { transfer });
    expect(chunk.tickTime.byteLength).toBe(0);
  });
});
