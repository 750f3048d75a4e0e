import { describe, expect, it } from 'vitest';
import { FEATURE_SIZE, J, JOINT_COUNT, PART_COUNT, PART_NAMES } from '../../../src/core/skeleton/joints.js';
import type { Models, MotionSegment, SelectorModel } from '../../../src/models/model-types.js';
import { OutputRecorder, addedGestureFrames, inputTrack, restPose } from '../../../src/eval/output-quality/index.js';
import { AddressingGate } from '../../../src/pipeline/addressing.js';
import { type FrameOutput, scoreRecording } from '../../../src/pipeline/index.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';
import { BentArmReliability, FPS, noseScratchRecording, positionsOf, standingFeatures } from './pipeline-fixtures.js';

/** A selector that always likes the segments in `order` best, in that order. */
class FixedSelector implements SelectorModel {
  readonly window = 1;
  constructor(
    private readonly count: number,
    private readonly order: number[],
  ) {}
  get segmentCount(): number {
    return this.count;
  }
  async probabilities(): Promise<Float32Array> {
    const p = new Float32Array(this.count).fill(0.01);
    this.order.forEach((k, r) => (p[k] = 0.9 - 0.1 * r));
    return p;
  }
}

const RA = PART_NAMES.indexOf('right_arm');
const LA = PART_NAMES.indexOf('left_arm');
const TORSO = PART_NAMES.indexOf('torso');

function segmentOf(
  index: number,
  name: string,
  length: number,
  idle: boolean,
  pose: (t: number) => Float64Array,
): MotionSegment {
  const frames = new Float32Array(length * FEATURE_SIZE);
  for (let t = 0; t < length; t++) frames.set(pose(t / FPS), t * FEATURE_SIZE);
  return { index, name, frames, length, idle };
}

/** Right arm raised (and, with both, the left too): a wave. */
const waving = (t: number, both = false): Float64Array => {
  const f = standingFeatures(t);
  f[J.ElbowRight * 3 + 2] = -0.6 + 0.1 * Math.sin(t * 6);
  if (both) f[J.ElbowLeft * 3 + 2] = 0.6;
  return f;
};
const bowing = (t: number): Float64Array => {
  const f = standingFeatures(t);
  f[J.SpineMid * 3] = 0.8 * Math.sin((Math.PI * t) / 2);
  f[J.SpineShoulder * 3] = 0.6 * Math.sin((Math.PI * t) / 2);
  return f;
};

function library(): MotionSegment[] {
  return [
    segmentOf(0, 'idle-a', 120, true, (t) => standingFeatures(t + 3)),
    segmentOf(1, 'wave-b', 90, false, (t) => waving(t)),
    segmentOf(2, 'talk-a', 90, false, (t) => standingFeatures(t + 5)),
  ];
}

function models(segments: MotionSegment[], order: number[]): Models {
  return {
    reliability: new BentArmReliability(),
    selector: new FixedSelector(segments.length, order),
    library: { segments, channelScale: new Float32Array(FEATURE_SIZE).fill(0.5) },
    thresholds: { joint: new Float32Array(JOINT_COUNT).fill(1) },
    card: {},
  };
}

describe('selection adds no gesture', () => {
  it('never plays a wave on a lone replaced arm, even when the selector likes it best', async () => {
    const { rec } = noseScratchRecording(330, { start: 60, reach: 15, hold: 90 });
    const segs = library();
    const shown = new OutputRecorder(rec);
    const frames: FrameOutput[] = [];
    await scoreRecording(rec, models(segs, [1, 2]), DEFAULT_SETTINGS, (f) => {
      shown.add(f);
      frames.push(f);
    });
    const replacedArm = frames.filter((f) => !f.idle && f.partFlags[RA]);
    expect(replacedArm.length).toBeGreaterThan(30); // the arm is replaced, alone
    for (const f of replacedArm) {
      expect(f.flaggedParts).toEqual(['right_arm']);
      expect(f.segment?.name, `frame ${f.i}`).toBe('talk-a');
    }
    const added = addedGestureFrames(inputTrack(rec), shown.finish(), segs, restPose(segs)!);
    expect(added.reduce((a, b) => a + b, 0)).toBe(0);
  });

  it("still takes the selector's favourite when it addresses nobody", async () => {
    const { rec } = noseScratchRecording(330, { start: 60, reach: 15, hold: 90 });
    const { frames } = await scoreRecording(rec, models(library(), [2, 1]), DEFAULT_SETTINGS);
    expect(frames.some((f) => f.segment?.name === 'talk-a')).toBe(true);
  });
});

describe('AddressingGate', () => {
  const idle = segmentOf(0, 'idle-a', 60, true, (t) => standingFeatures(t));
  const wave = segmentOf(1, 'wave-b', 60, false, (t) => waving(t));
  const waveBoth = segmentOf(2, 'wave-a', 60, false, (t) => waving(t, true));
  const bow = segmentOf(3, 'bow-45-a', 60, false, bowing);
  const talk = segmentOf(4, 'talk-a', 60, false, (t) => waving(t));
  const gate = new AddressingGate([idle, wave, waveBoth, bow, talk]);
  const parts = (...qs: number[]): Uint8Array => {
    const m = new Uint8Array(PART_COUNT);
    for (const q of qs) m[q] = 1;
    return m;
  };
  const standing = Float32Array.from(standingFeatures(0));

  it('holds back a wave for the arm that would carry it while the operator stands still', () => {
    expect(gate.adds(1, parts(RA), standing)).toBe(true);
    expect(gate.allowed([0, 1, 2, 3, 4], parts(RA), standing)).toEqual([0, 3, 4]);
  });

  it('lets a segment through whose gesture the replaced parts do not carry (a bow for an arm)', () => {
    expect(gate.adds(3, parts(RA), standing)).toBe(false);
    expect(gate.adds(3, parts(TORSO), standing)).toBe(true);
    expect(gate.adds(1, parts(LA), standing)).toBe(false);
  });

  it("lets a wave through when the operator's live arm is making it", () => {
    const leftUp = standingFeatures(0);
    leftUp[J.ElbowLeft * 3 + 2] = 0.6;
    expect(gate.adds(2, parts(RA), Float32Array.from(leftUp))).toBe(false);
    expect(gate.adds(2, parts(RA), standing)).toBe(true);
  });

  it('never empties the candidates', () => {
    expect(gate.allowed([1], parts(RA), standing)).toEqual([1]);
    expect(gate.quiet([1, 2], parts(RA))).toEqual([1, 2]);
  });

  it('judges a frame as the output judge does: the live part must make the gesture at that very frame', () => {
    // The both-arms wave, the right arm replaced: the operator's left arm raised matches it.
    const leftUp = standingFeatures(0);
    leftUp[J.ElbowLeft * 3 + 2] = 0.6;
    const up = Float32Array.from(leftUp);
    expect(gate.addsAt(2, 10, parts(RA), up)).toBe(false);
    expect(gate.addsAt(2, 10, parts(RA), standing)).toBe(true);
    // A frame where the replaced part carries nothing adds nothing; nor does a segment that addresses nobody.
    expect(gate.addsAt(1, 10, parts(LA), standing)).toBe(false);
    expect(gate.addsAt(4, 10, parts(RA), standing)).toBe(false);
    expect(gate.addsAt(1, 60, parts(RA), standing)).toBe(false); // past its end
    // quiet: no segment whose frames carry a gesture on a replaced part.
    expect(gate.quiet([0, 1, 2, 3, 4], parts(RA))).toEqual([0, 3, 4]);
    expect(gate.quiet([0, 1, 2, 3, 4], parts(TORSO))).toEqual([0, 1, 2, 4]);
  });
});

/** Frames [from, to) of `rec` with the left arm as in the both-arms wave (the rest of the body unchanged). */
function raiseLeftArm(rec: { positions: Float32Array }, from: number, to: number): void {
  const arm = [J.ElbowLeft, J.WristLeft, J.HandLeft, J.HandTipLeft, J.ThumbLeft];
  for (let i = from; i < to; i++) {
    const f = standingFeatures(i / FPS);
    f[J.ElbowLeft * 3 + 2] = 0.6;
    const up = positionsOf(f);
    for (const j of arm) for (let c = 0; c < 3; c++) rec.positions[i * FEATURE_SIZE + j * 3 + c] = up[j * 3 + c]!;
  }
}

describe('selection adds no gesture while the segment plays', () => {
  it('leaves a wave the operator stops making, for a segment that addresses nobody', async () => {
    // The right arm is replaced during a nose scratch while the operator's left arm is up (as in the
    // both-arms wave) for the first 30 frames of the replacement, then down. The gate lets the wave in at the
    // pick; once the left arm is down the stored right arm would wave on alone.
    const { rec } = noseScratchRecording(330, { start: 60, reach: 15, hold: 90 });
    const positions = rec.positions.slice();
    const segs = [
      segmentOf(0, 'idle-a', 120, true, (t) => standingFeatures(t + 3)),
      segmentOf(1, 'wave-a', 120, false, (t) => waving(t, true)),
      segmentOf(2, 'talk-a', 120, false, (t) => standingFeatures(t + 5)),
    ];
    const ms = models(segs, [1, 2]);
    const probe = await scoreRecording(rec, ms, DEFAULT_SETTINGS);
    const first = probe.frames.find((f) => f.partFlags[RA])!.i;
    const liftUntil = first + 30;
    const raised = { ...rec, positions };
    raiseLeftArm(raised, 0, liftUntil);
    const shown = new OutputRecorder(raised);
    const names: (string | undefined)[] = [];
    await scoreRecording(raised, ms, DEFAULT_SETTINGS, (f) => {
      shown.add(f);
      names.push(f.partFlags[RA] && !f.idle ? f.segment?.name : undefined);
    });
    // The wave played while the operator's left arm was up, and no longer once it was down.
    expect(names.slice(first, liftUntil)).toContain('wave-a');
    const after = names.slice(liftUntil + 2).filter((n) => n !== undefined);
    expect(after.length).toBeGreaterThan(10);
    expect(
      after.every((n) => n === 'talk-a'),
      after.join(','),
    ).toBe(true);
    const added = addedGestureFrames(inputTrack(raised), shown.finish(), segs, restPose(segs)!);
    expect(added.reduce((a, b) => a + b, 0)).toBe(0);
  });
});
