/*
 * The live view's buffers: frames land in the shell's Recording + ScoreTrack layout, the window drops
 * its oldest frames when full (memory flat), and a recorded take round-trips through Azure Kinect JSON
 * and the app's own reader.
 */
import { describe, expect, it } from 'vitest';
import {
  FEATURE_SIZE,
  J,
  JOINT_COUNT,
  PART_COUNT,
  PART_NAMES,
  type PartName,
} from '../../../src/core/skeleton/joints.js';
import { decodePose } from '../../../src/core/features/pose-features.js';
import { DEFAULT_BONE_LENGTH } from '../../../src/core/skeleton/rest.js';
import { readRecording } from '../../../src/io/read-recording.js';
import { LiveChunkBuilder } from '../../../src/live/live-chunk.js';
import type { LiveChunk } from '../../../src/live/live-chunk.js';
import { LIVE_JOB, LiveWindow } from '../../../src/live/live-window.js';
import { TakeRecorder } from '../../../src/live/take.js';
import type { LiveTick } from '../../../src/live/resampler.js';
import { STAMP, STAMP_COUNT } from '../../../src/live/frame-stamps.js';
import type { FrameOutput } from '../../../src/pipeline/index.js';
import { generate } from '../../../src/synth/generate.js';

/** A pipeline output whose every field encodes the frame number i (so moved frames can be traced). */
function output(i: number, present: boolean): FrameOutput {
  const partFlags = new Uint8Array(PART_COUNT);
  partFlags[i % PART_COUNT] = i % 3 === 0 ? 1 : 0;
  return {
    i,
    present,
    idle: !present,
    scores: new Float32Array(JOINT_COUNT).fill(i),
    baselineScores: new Float32Array(JOINT_COUNT).fill(i / 2),
    jointFlags: new Uint8Array(JOINT_COUNT),
    partFlags,
    flaggedJoints: [],
    flaggedParts: [],
    untrackedParts: present ? untrackedOf(i) : [],
    segment: i % 2 ? { index: i % 7, name: 'x', tau: i } : null,
    features: new Float32Array(FEATURE_SIZE).fill(i / 1000),
    root: { position: [i, 1, 2], heading: i / 100 },
    blending: false,
    offsets: new Float32Array(JOINT_COUNT),
  };
}

/** Frame i's untracked parts: part i % 6 on every fifth frame, and both legs on frames 7 mod 10. */
function untrackedOf(i: number): PartName[] {
  const out = new Set<PartName>();
  if (i % 5 === 0) out.add(PART_NAMES[i % PART_COUNT]!);
  if (i % 10 === 7) out.add('left_leg').add('right_leg');
  return PART_NAMES.filter((p) => out.has(p));
}

/** What the track should say for frame i of the stream: 6 bits. */
const untrackedBits = (i: number): number[] => PART_NAMES.map((p) => (untrackedOf(i).includes(p) ? 1 : 0));

function tick(i: number, positions: Float32Array | null): LiveTick {
  return {
    index: i,
    time: 1 + i / 30,
    positions,
    confidence: positions ? new Float32Array(JOINT_COUNT).fill(0.9) : null,
    sourceTime: 1 + (i + 0.5) / 30,
  };
}

/** Frames [from, to) as chunks of `size`, inputs from `positionsAt`. */
function chunks(from: number, to: number, size: number, positionsAt: (i: number) => Float32Array | null): LiveChunk[] {
  const b = new LiveChunkBuilder(size);
  const out: LiveChunk[] = [];
  for (let i = from; i < to; i++) {
    const p = positionsAt(i);
    b.add(tick(i, p), output(i, p !== null));
    if (b.full) out.push(b.take().chunk);
  }
  if (b.count) out.push(b.take().chunk);
  return out;
}

const marked = (i: number): Float32Array => new Float32Array(FEATURE_SIZE).fill(i);

describe('LiveWindow', () => {
  it("fills the shell's recording and track from the left; unwritten frames stay unscored", () => {
    const w = new LiveWindow(100, 20);
    for (const c of chunks(0, 7, 3, (i) => (i === 4 ? null : marked(i)))) expect(w.append(c)).toBe(0);
    expect(w.length).toBe(7);
    expect(w.recording.frameCount).toBe(100);
    expect(w.recording.info.format).toBe('live');
    expect(w.track.has(6)).toBe(true);
    expect(w.track.has(7)).toBe(false);
    expect(w.track.isFresh(6)).toBe(true);
    expect(w.track.job[0]).toBe(LIVE_JOB);
    expect(w.recording.positions[5 * FEATURE_SIZE + 10]).toBe(5);
    expect(w.recording.present[4]).toBe(0);
    expect(w.recording.present[5]).toBe(1);
    expect(w.recording.confidence[5 * JOINT_COUNT]).toBeCloseTo(0.9, 6);
    expect(w.track.scores[6 * JOINT_COUNT]).toBe(6);
    expect(w.track.rootPos[6 * 3]).toBe(6);
    expect(w.track.segment[5]).toBe(5);
    expect(w.track.segment[4]).toBe(-1);
    expect(w.sourceTime[6]).toBeCloseTo(1000 + (6.5 * 1000) / 30, 6);
    expect(w.tickTime[6]).toBeCloseTo(1000 + (6 * 1000) / 30, 6);
    expect(w.recording.info.bodyChosen).toBe('1');
  });

  it("carries each frame's untracked parts from the live chunk to the track the panel reads", () => {
    const w = new LiveWindow(100, 20);
    for (const c of chunks(0, 12, 5, (i) => (i === 4 ? null : marked(i)))) w.append(c);
    for (let i = 0; i < 12; i++)
      expect(Array.from(w.track.untrackedAt(i)), `frame ${i}`).toEqual(i === 4 ? [0, 0, 0, 0, 0, 0] : untrackedBits(i));
    expect(Array.from(w.track.untrackedAt(7))).toEqual([0, 0, 0, 0, 1, 1]);
    expect(Array.from(w.track.untrackedAt(5))).toEqual([0, 0, 0, 0, 0, 1]);
    expect(w.track.untrackedAt(6).some(Boolean)).toBe(false);
  });

  it('drops its oldest frames in steps when full, keeping order and a flat size', () => {
    const w = new LiveWindow(110, 20, 10);
    let shifted = 0;
    for (const c of chunks(0, 990, 7, marked)) shifted += w.append(c);
    // 990 frames through a 100-frame window: dropped in steps of 20, never more than 100 kept.
    expect(shifted).toBe(w.dropped);
    expect(w.dropped % 20).toBe(0);
    expect(w.length).toBe(990 - w.dropped);
    expect(w.length).toBeGreaterThan(80);
    expect(w.length).toBeLessThanOrEqual(100);
    expect(w.recording.positions.length).toBe(110 * FEATURE_SIZE);
    // Frame k of the window is frame dropped + k of the stream, in every array.
    for (const k of [0, 1, w.length - 1]) {
      const i = w.dropped + k;
      expect(w.recording.positions[k * FEATURE_SIZE + 3]).toBe(i);
      expect(w.track.scores[k * JOINT_COUNT]).toBe(i);
      expect(w.track.baselineScores[k * JOINT_COUNT]).toBe(i / 2);
      expect(w.track.rootPos[k * 3]).toBe(i);
      expect(w.track.tau[k]).toBe(i % 2 ? i : 0);
      expect(w.tickTime[k]).toBeCloseTo(1000 + (i * 1000) / 30, 6);
    }
    // Untracked parts move with their frames too.
    for (let k = 0; k < w.length; k++)
      expect(Array.from(w.track.untrackedAt(k)), `frame ${w.dropped + k}`).toEqual(untrackedBits(w.dropped + k));
    // The freed tail is empty again: no stale frame can be played.
    expect(w.length).toBeLessThan(100);
    for (let k = w.length; k < 110; k++) {
      expect(w.track.has(k)).toBe(false);
      expect(w.track.segment[k]).toBe(-1);
      expect(w.track.untrackedAt(k).some(Boolean)).toBe(false);
      expect(w.recording.present[k]).toBe(0);
      expect(Number.isNaN(w.sourceTime[k]!)).toBe(true);
    }
    // The last `headroom` frames are never filled (the shell loops a playhead that reaches the end).
    expect(w.usable).toBe(100);
  });
});

describe('TakeRecorder', () => {
  it("keeps each frame's stage times, stamps it received, and moves them with the frames it drops", () => {
    const w = new LiveWindow(40, 10, 10);
    const b = new LiveChunkBuilder(5);
    for (let i = 0; i < 35; i++) {
      // Frame i: handed to pose estimation at 10 i, estimated at 10 i + 5, stepped at 10 i + 6.
      b.add(tick(i, marked(i)), output(i, true), true, [10 * i, 10 * i + 5, 10 * i + 6, Number.NaN]);
      if (b.full) w.append(b.take().chunk, 10 * i + 9);
    }
    // 35 frames through 30 usable: 10 dropped once.
    expect(w.dropped).toBe(10);
    for (let k = 0; k < w.length; k++) {
      const i = w.dropped + k;
      const row = k * STAMP_COUNT;
      expect(w.stamps[row + STAMP.estimateStart]).toBe(10 * i);
      expect(w.stamps[row + STAMP.estimateEnd]).toBe(10 * i + 5);
      expect(w.stamps[row + STAMP.stepStart]).toBe(10 * i + 6);
      // Received with the last frame of its chunk of five.
      expect(w.stamps[row + STAMP.received]).toBe(10 * (i - (i % 5) + 4) + 9);
    }
    expect(w.stamps[w.length * STAMP_COUNT]).toBeNaN();
    // Without stamps (idle ticks) they are unknown.
    b.add(tick(35, null), output(35, false));
    w.append(b.take().chunk);
    expect(w.stamps[(w.length - 1) * STAMP_COUNT + STAMP.estimateStart]).toBeNaN();
  });

  it('records the input skeleton and writes Azure Kinect JSON that the reader gives back', async () => {
    const synth = generate({ scenario: 'wave', seconds: 5, seed: 3 }).recording;
    const take = new TakeRecorder();
    const at = (i: number): Float32Array | null =>
      i >= 30 && i < 40 ? null : synth.positions.slice(i * FEATURE_SIZE, (i + 1) * FEATURE_SIZE);
    for (const c of chunks(0, synth.frameCount, 16, at)) take.add(c);
    expect(take.frames).toBe(synth.frameCount);
    let text = '';
    for (const part of take.azureJson('camera take')) text += part;
    const back = await readRecording({ name: 'take.json', data: text });
    expect(back.frameCount).toBe(synth.frameCount);
    expect(back.present[35]).toBe(0);
    expect(back.present[50]).toBe(1);
    for (const i of [0, 50, synth.frameCount - 1]) {
      for (const j of [J.SpineBase, J.HandRight, J.FootLeft, J.Head]) {
        for (let k = 0; k < 3; k++) {
          // Azure JSON keeps millimetres to 0.001 mm.
          expect(back.positions[i * FEATURE_SIZE + j * 3 + k]).toBeCloseTo(
            synth.positions[i * FEATURE_SIZE + j * 3 + k]!,
            4,
          );
        }
      }
    }
  });

  it('grows past its first allocation without losing frames', () => {
    const take = new TakeRecorder();
    for (const c of chunks(0, 1000, 64, marked)) take.add(c);
    const rec = take.recording();
    expect(rec.frameCount).toBe(1000);
    for (const i of [0, 299, 300, 777, 999]) expect(rec.positions[i * FEATURE_SIZE + 7]).toBe(i);
    expect(rec.confidence[999 * JOINT_COUNT]).toBeCloseTo(0.9, 6);
  });

  it('stops taking frames at its limit', () => {
    const take = new TakeRecorder(50);
    const pos = decodePose(new Float64Array(FEATURE_SIZE), { position: [0, 1, 0], heading: 0 }, DEFAULT_BONE_LENGTH);
    const results = chunks(0, 80, 10, () => Float32Array.from(pos)).map((c) => take.add(c));
    expect(take.frames).toBe(50);
    expect(take.full).toBe(true);
    expect(results.slice(0, 5).every(Boolean)).toBe(true);
    expect(results[5]).toBe(false);
    expect(take.recording().frameCount).toBe(50);
  });
});

describe('LiveWindow.frameAtTime', () => {
  it('maps a page-clock time to a fractional frame, clamped to what is written', () => {
    const w = new LiveWindow(100, 20);
    expect(w.frameAtTime(5000)).toBeNull();
    for (const c of chunks(0, 10, 4, marked)) w.append(c);
    expect(w.frameAtTime(0)).toBe(0);
    expect(w.frameAtTime(1000 + (2.25 * 1000) / 30)).toBeCloseTo(2.25, 6);
    expect(w.frameAtTime(99_999)).toBe(9);
  });
});
