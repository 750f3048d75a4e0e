import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import type { Recording } from '../../../src/core/recording/recording.js';
import {
  FEATURE_SIZE,
  J,
  JOINT_COUNT,
  JOINT_PART,
  PART_JOINTS,
  PART_NAMES,
} from '../../../src/core/skeleton/joints.js';
import type { Models, MotionSegment, SelectorModel } from '../../../src/models/model-types.js';
import {
  createPipeline,
  FLAG_BASELINE,
  FLAG_PROPOSED,
  type FrameOutput,
  LIVE_BLEND,
  scoreRecording,
} from '../../../src/pipeline/index.js';
import { STEP_IN_FLIP } from '../../../src/pipeline/guess-hold.js';
import { DEFAULT_SETTINGS, validateSettings } from '../../../src/pipeline/settings.js';
import {
  FPS,
  featuresOf,
  guidingRecording,
  injectElbowFlip,
  noseScratchRecording,
  jointStep,
  outputBytes,
  popCheck,
  positionsOf,
  standingFeatures,
  BentArmReliability,
} from './pipeline-fixtures.js';
import { emptyRecording } from '../../../src/core/recording/recording.js';
import { bridgeShortGaps } from '../../../src/core/recording/gap-bridge.js';

// ---- Test doubles of the model ports -------------------------------------------------------------------

/** Selector double: softmax of minus the L1 distance from the last output pose to each segment's middle. */
class NearestSelector implements SelectorModel {
  readonly window = 1;
  calls = 0;
  constructor(private readonly segs: MotionSegment[]) {}
  get segmentCount(): number {
    return this.segs.length;
  }
  async probabilities(poses: Float32Array): Promise<Float32Array> {
    this.calls++;
    const d = this.segs.map((s) => {
      const o = (s.length >> 1) * FEATURE_SIZE;
      let sum = 0;
      for (let c = 0; c < FEATURE_SIZE; c++) sum += Math.abs(poses[c]! - s.frames[o + c]!);
      return -sum;
    });
    const m = Math.max(...d);
    const e = d.map((v) => Math.exp(v - m));
    const z = e.reduce((a, b) => a + b, 0);
    return Float32Array.from(e, (v) => v / z);
  }
}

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

function library(): MotionSegment[] {
  return [
    segmentOf(0, 'idle-a', 120, true, (t) => standingFeatures(t + 3)),
    segmentOf(1, 'bow-15-a', 60, false, (t) => {
      const f = standingFeatures(t);
      f[J.SpineMid * 3] = f[J.SpineMid * 3]! + 0.26 * Math.sin((Math.PI * t * FPS) / 59);
      return f;
    }),
    segmentOf(2, 'clasp-a', 90, false, (t) => {
      const f = standingFeatures(t + 1);
      // Both forearms forward and in, hands together in front, the arms swaying as people's do (about
      // 0.05 rad a frame at most: in the first 10 s a blend into the library keeps to its own pace).
      f[J.WristRight * 3 + 1] = 0.9 + 0.05 * Math.sin(t * 2);
      f[J.WristLeft * 3 + 1] = -0.9 - 0.05 * Math.sin(t * 2);
      for (const j of [J.ElbowRight, J.ElbowLeft, J.WristRight, J.WristLeft, J.ThumbRight, J.ThumbLeft])
        f[j * 3]! += 0.3 * Math.sin(t * 5);
      return f;
    }),
    segmentOf(3, 'idle-b', 90, true, (t) => standingFeatures(t + 7)),
  ];
}

function models(): Models & { reliability: BentArmReliability; selector: NearestSelector } {
  const segments = library();
  return {
    reliability: new BentArmReliability(),
    selector: new NearestSelector(segments),
    library: { segments, channelScale: new Float32Array(FEATURE_SIZE).fill(0.5) },
    thresholds: { joint: new Float32Array(JOINT_COUNT).fill(1) },
    card: {},
  };
}

// ---- Helpers ----------------------------------------------------------------------------------------

const RA = PART_NAMES.indexOf('right_arm');

async function stepAll(rec: Recording, m: Models, settings = DEFAULT_SETTINGS): Promise<FrameOutput[]> {
  const p = createPipeline(m, settings);
  const out: FrameOutput[] = [];
  for (let i = 0; i < rec.frameCount; i++) {
    out.push(
      (await p.step(
        rec.present[i]
          ? {
              positions: rec.positions.subarray(i * 75, (i + 1) * 75),
              confidence: rec.confidence.subarray(i * 25, (i + 1) * 25),
            }
          : {},
      ))!,
    ); // no lookahead in these models: every step gives its own frame
  }
  return out;
}

// ---- Tests ------------------------------------------------------------------------------------------

describe('pipeline on a nose scratch (test-double models)', () => {
  const { rec, atFace } = noseScratchRecording(330, { start: 60, reach: 15, hold: 90 });
  const [arrive, leave] = atFace;

  it('flags the scratching arm within 0.5 s, frees it within 0.5 s, and leaves the rest live', async () => {
    const { frames } = await scoreRecording(rec, models(), DEFAULT_SETTINGS);
    const flagged = frames.map((f) => f.partFlags[RA] !== 0);
    const first = flagged.indexOf(true);
    const last = flagged.lastIndexOf(true);
    expect(first).toBeGreaterThan(60);
    expect(first).toBeLessThanOrEqual(arrive + 15);
    expect(last).toBeGreaterThanOrEqual(leave - 1);
    expect(last).toBeLessThan(leave + 15);
    for (let i = first; i <= last; i++) expect(flagged[i], `frame ${i}`).toBe(true);
    for (const f of frames) {
      expect(f.flaggedParts.filter((p) => p !== 'right_arm')).toEqual([]);
      expect(f.idle).toBe(false);
      if (f.partFlags[RA]) expect(f.partFlags[RA]).toBe(FLAG_PROPOSED);
    }
  });

  it('composes the arm from the segment and everything else from the input', async () => {
    const { frames } = await scoreRecording(rec, models(), DEFAULT_SETTINGS);
    const input = featuresOf(rec);
    const flagged = frames.filter((f) => f.partFlags[RA]);
    expect(flagged.length).toBeGreaterThan(60);
    let following = 0;
    for (const f of flagged) {
      expect(f.segment).not.toBeNull();
      const seg = models().library.segments[f.segment!.index]!;
      // Live parts are the input, bit for bit, on every frame.
      for (let j = 0; j < JOINT_COUNT; j++) {
        if (JOINT_PART[j] === RA) continue;
        for (let a = 0; a < 3; a++) expect(f.features[j * 3 + a]).toBe(input[f.i * 75 + j * 3 + a]);
      }
      // Once the blend has settled the arm is the segment's frame tau.
      const err = Math.max(
        ...PART_JOINTS.right_arm.map((j) => jointStep(f.features, seg.frames, j, 0, f.segment!.tau * 75)),
      );
      if (!f.blending) {
        expect(err).toBeLessThan(1e-4);
        following++;
      }
    }
    // Settled for over a fifth of the flag: in the first 10 s a blend into the library goes no
    // faster than the library's own motion (joint-sources.ts), here about 0.05 rad a frame.
    expect(following).toBeGreaterThan(flagged.length / 5);
    // The root always follows the input.
    for (const f of frames) expect(f.root.position[1]).toBeCloseTo(rec.positions[f.i * 75 + 1]!, 6);
    // Segment playback advances one frame at a time between connections.
    for (let k = 1; k < flagged.length; k++) {
      const a = flagged[k - 1]!;
      const b = flagged[k]!;
      if (a.segment!.index === b.segment!.index && b.i === a.i + 1 && b.segment!.tau !== a.segment!.tau + 1) {
        expect(b.segment!.tau).toBeLessThan(a.segment!.tau); // only a reconnection at the segment's end jumps
        expect(a.segment!.tau).toBe(models().library.segments[a.segment!.index]!.length - 1);
      }
    }
  });

  it('does not pop: no joint turns faster across a transition than in the motions it joins', async () => {
    const m = models();
    const { frames } = await scoreRecording(rec, m, DEFAULT_SETTINGS);
    const { transitions, violations } = popCheck(frames, featuresOf(rec), m.library.segments);
    expect(violations).toEqual([]);
    expect(transitions).toBeGreaterThanOrEqual(2 * PART_JOINTS.right_arm.length);
  });

  it('is deterministic, and step-by-step equals the batched recording run bit for bit', async () => {
    const a = await scoreRecording(rec, models(), DEFAULT_SETTINGS);
    const b = await scoreRecording(rec, models(), DEFAULT_SETTINGS, undefined, { batch: 7 });
    const c = await stepAll(rec, models());
    expect(outputBytes(a.frames).equals(outputBytes(b.frames))).toBe(true);
    expect(outputBytes(a.frames).equals(outputBytes(c))).toBe(true);
    expect(JSON.stringify(a.summary)).toBe(JSON.stringify(b.summary));
    expect(a.summary.parts.right_arm).toBe(a.frames.filter((f) => f.partFlags[RA]).length);
    expect(a.summary.replacements).toBe(1);
  });

  it("applies the thresholds to the scores held over the card's holdFrames, and holds the arm that long after", async () => {
    const plain = (await scoreRecording(rec, models(), DEFAULT_SETTINGS)).frames;
    const held = models();
    held.thresholds.holdFrames = 15;
    const frames = (await scoreRecording(rec, held, DEFAULT_SETTINGS)).frames;
    for (let i = 0; i < frames.length; i++) {
      for (let j = 0; j < JOINT_COUNT; j++) {
        let want = 0;
        for (let k = Math.max(0, i - 14); k <= i; k++) want = Math.max(want, plain[k]!.scores[j]!);
        expect(frames[i]!.scores[j], `frame ${i} joint ${j}`).toBe(want);
      }
    }
    const lastOf = (f: FrameOutput[]): number => f.map((x) => x.partFlags[RA] !== 0).lastIndexOf(true);
    expect(lastOf(frames) - lastOf(plain)).toBeGreaterThanOrEqual(10);
    expect(lastOf(frames) - lastOf(plain)).toBeLessThanOrEqual(15);
  });

  it("looks the card's lookaheadFrames ahead: earlier flags, output delayed that many steps, the same bits step by step", async () => {
    const plain = (await scoreRecording(rec, models(), DEFAULT_SETTINGS)).frames;
    const ahead = models();
    ahead.thresholds.holdFrames = 15;
    ahead.thresholds.lookaheadFrames = 10;
    const frames = (await scoreRecording(rec, ahead, DEFAULT_SETTINGS)).frames;
    expect(frames.map((f) => f.i)).toEqual(plain.map((f) => f.i));
    for (let i = 0; i < frames.length; i++) {
      for (let j = 0; j < JOINT_COUNT; j++) {
        let want = 0;
        for (let k = Math.max(0, i - 14); k <= Math.min(frames.length - 1, i + 10); k++)
          want = Math.max(want, plain[k]!.scores[j]!);
        expect(frames[i]!.scores[j], `frame ${i} joint ${j}`).toBe(want);
      }
    }
    const firstOf = (f: FrameOutput[]): number => f.findIndex((x) => x.partFlags[RA] !== 0);
    expect(firstOf(plain) - firstOf(frames)).toBe(10);
    // Live: frame i comes out at step i + 10; the flush gives the last ten; bit for bit the recording run.
    const p = createPipeline(ahead, DEFAULT_SETTINGS, { initialRoot: frames[0]!.root });
    expect(p.delay).toBe(10);
    const live: FrameOutput[] = [];
    for (let i = 0; i < rec.frameCount; i++) {
      const o = await p.step({
        positions: rec.positions.subarray(i * 75, (i + 1) * 75),
        confidence: rec.confidence.subarray(i * 25, (i + 1) * 25),
      });
      if (i < 10) expect(o).toBeNull();
      else expect(o!.i).toBe(i - 10);
      if (o) live.push(o);
    }
    const tail = await p.flush();
    expect(tail.map((f) => f.i)).toEqual(Array.from({ length: 10 }, (_, k) => rec.frameCount - 10 + k));
    expect(outputBytes([...live, ...tail]).equals(outputBytes(frames))).toBe(true);
    // A lookahead of 0 is the causal hold; more than the card's is refused, naming the option.
    const causal = (await scoreRecording(rec, ahead, DEFAULT_SETTINGS, undefined, { lookahead: 0 })).frames;
    expect(firstOf(causal)).toBe(firstOf(plain));
    expect(createPipeline(ahead, DEFAULT_SETTINGS, { lookahead: 4 }).delay).toBe(4);
    for (const bad of [11, -1, 2.5]) {
      expect(() => createPipeline(ahead, DEFAULT_SETTINGS, { lookahead: bad }), String(bad)).toThrow(
        /field "lookahead"/,
      );
    }
  });

  it('streams frames to onFrame without keeping them', async () => {
    const seen: number[] = [];
    const r = await scoreRecording(rec, models(), DEFAULT_SETTINGS, (f) => void seen.push(f.i));
    expect(r.frames).toEqual([]);
    expect(seen).toEqual(Array.from({ length: rec.frameCount }, (_, i) => i));
  });

  it('batches the autoencoder windows', async () => {
    const m = models();
    await scoreRecording(rec, m, DEFAULT_SETTINGS, undefined, { batch: 100 });
    expect(m.reliability.calls).toBe(Math.ceil(rec.frameCount / 100));
    // The selector is asked only when something changes, not every frame.
    expect(m.selector.calls).toBeLessThan(10);
  });
});

describe('pipeline methods', () => {
  const rec = guidingRecording(150);
  injectElbowFlip(rec, 60, 90);

  it('baseline flags the flipped elbow, the proposed double does not, both flags it by the baseline', async () => {
    const run = async (method: 'proposed' | 'baseline' | 'both') =>
      (await scoreRecording(rec, models(), validateSettings({ method }))).frames;
    const base = await run('baseline');
    const prop = await run('proposed');
    const both = await run('both');
    for (let i = 60; i < 90; i++) {
      expect(base[i]!.partFlags[RA], `frame ${i}`).toBe(FLAG_BASELINE);
      expect(both[i]!.partFlags[RA]! & FLAG_BASELINE).toBe(FLAG_BASELINE);
      expect(base[i]!.segment).not.toBeNull();
    }
    expect(prop.every((f) => f.partFlags[RA] === 0)).toBe(true);
    // Baseline scores are there whatever the method.
    expect(prop[70]!.baselineScores[J.ElbowRight]!).toBeGreaterThanOrEqual(1);
    expect(base.slice(100).every((f) => f.flaggedParts.length === 0)).toBe(true);
  });

  it('applies new settings from the next frame on', async () => {
    const { rec: scratch } = noseScratchRecording(240);
    const p = createPipeline(models(), DEFAULT_SETTINGS);
    let flagged = 0;
    for (let i = 0; i < scratch.frameCount; i++) {
      if (i === 50) p.setSettings(validateSettings({ thresholdScale: 10 }));
      const f = (await p.step({ positions: scratch.positions.subarray(i * 75, (i + 1) * 75) }))!;
      if (f.flaggedParts.length) flagged++;
    }
    expect(p.settings.thresholdScale).toBe(10);
    expect(flagged).toBe(0);
  });
});

describe('pipeline legs', () => {
  /** Scores each leg's joints 2 (over the double's threshold of 1) while its frame is in the leg's span. */
  class ScriptedLegs extends BentArmReliability {
    frame = 0;
    constructor(private readonly spans: Record<'left_leg' | 'right_leg', readonly [number, number]>) {
      super();
    }
    override async score(windows: Float32Array, batch: number): Promise<Float32Array> {
      const out = await super.score(windows, batch);
      for (let b = 0; b < batch; b++, this.frame++) {
        for (const part of ['left_leg', 'right_leg'] as const) {
          const [from, to] = this.spans[part];
          if (this.frame >= from && this.frame < to) for (const j of PART_JOINTS[part]) out[b * JOINT_COUNT + j] = 2;
        }
      }
      return out;
    }
  }

  it('replaces the legs together: a leg leaves a replacement only with the other, and enters with it', async () => {
    const { rec } = noseScratchRecording(260, { start: 1000, reach: 15, hold: 10 }); // just standing
    const run = async (spans: ConstructorParameters<typeof ScriptedLegs>[0]) => {
      const m = { ...models(), reliability: new ScriptedLegs(spans) };
      return (await scoreRecording(rec, m, DEFAULT_SETTINGS)).frames;
    };
    const LL = PART_NAMES.indexOf('left_leg');
    const RL = PART_NAMES.indexOf('right_leg');
    // Both legs flagged from frame 100; the right leg's scores fall at 130, the left's at 170.
    const frames = await run({ left_leg: [100, 170], right_leg: [100, 130] });
    for (let i = 101; i < 170; i++) {
      expect(frames[i]!.partFlags[LL], `frame ${i}`).not.toBe(0);
      // Kept with the left (held by the left's method), so the two are never half stored, half the operator's.
      expect(frames[i]!.partFlags[RL], `frame ${i}`).toBe(frames[i]!.partFlags[LL]);
      expect(frames[i]!.flaggedJoints.some((j) => JOINT_PART[j] === RL)).toBe(i < 130);
    }
    expect(frames[200]!.partFlags[LL]).toBe(0);
    expect(frames[200]!.partFlags[RL]).toBe(0);
    // A leg flagged alone brings the other in, held by its method: its own joints flag nothing. Played
    // beside the operator's own leg, a stored one is a pose neither made.
    const alone = await run({ left_leg: [100, 170], right_leg: [0, 0] });
    expect(alone[150]!.partFlags[LL]).not.toBe(0);
    for (let i = 0; i < alone.length; i++) {
      expect(alone[i]!.partFlags[RL], `frame ${i}`).toBe(alone[i]!.partFlags[LL]);
      expect(alone[i]!.flaggedJoints.some((j) => JOINT_PART[j] === RL)).toBe(false);
    }
  });
});

describe('pipeline idle fallback', () => {
  it("keeps the idle motion's hand for a hand guessed as someone steps in, and blends to it once measured", async () => {
    const { rec } = noseScratchRecording(240, { start: 1000, reach: 15, hold: 10 }); // just standing
    for (let i = 0; i < 100; i++) rec.present[i] = 0;
    // The sensor guesses the right hand upside down for the first 10 frames (mirrored about the wrist).
    for (let i = 100; i < 110; i++) {
      const p = rec.positions.subarray(i * 75, (i + 1) * 75);
      for (const j of [J.HandRight, J.HandTipRight, J.ThumbRight]) {
        for (let a = 0; a < 3; a++) p[j * 3 + a] = 2 * p[J.WristRight * 3 + a]! - p[j * 3 + a]!;
        rec.confidence[i * JOINT_COUNT + j] = 0.5;
      }
    }
    const { frames } = await scoreRecording(rec, models(), DEFAULT_SETTINGS);
    const input = featuresOf(rec);
    // The hand and thumb as the idle motion last showed them while guessed: each turned over, half a turn
    // from it. The tip's own rotation (from the hand) is straight along it, as the idle's: within
    // STEP_IN_FLIP, so it is not held, and shows no different.
    for (let i = 100; i < 110; i++) {
      for (const j of [J.HandRight, J.ThumbRight])
        expect(jointStep(frames[i]!.features, frames[99]!.features, j), `frame ${i}`).toBeLessThan(1e-6);
      expect(jointStep(input, frames[99]!.features, J.HandTipRight, i * 75)).toBeLessThan(STEP_IN_FLIP);
      expect(jointStep(frames[i]!.features, frames[99]!.features, J.HandTipRight), `frame ${i}`).toBeLessThan(1e-5);
    }
    // The guess was half a turn away; measured, the hand blends over, no faster than a live jump allows.
    expect(jointStep(frames[109]!.features, input, J.HandRight, 0, 105 * 75)).toBeGreaterThan(2);
    for (let i = 110; i < 240; i++)
      expect(jointStep(frames[i]!.features, frames[i - 1]!.features, J.HandRight)).toBeLessThan(0.2);
    expect(jointStep(frames[239]!.features, input, J.HandRight, 0, 239 * 75)).toBeLessThan(1e-4);
  });

  it('blends into idle motion when nobody is tracked and back when the person returns', async () => {
    const { rec } = noseScratchRecording(300, { start: 1000, reach: 15, hold: 10 }); // no scratch: just standing
    for (let i = 100; i < 200; i++) rec.present[i] = 0;
    const m = models();
    const { frames } = await scoreRecording(rec, m, DEFAULT_SETTINGS);
    const input = featuresOf(rec);
    for (let i = 100; i < 200; i++) {
      const f = frames[i]!;
      expect(f.idle).toBe(true);
      expect(f.present).toBe(false);
      expect(f.segment).not.toBeNull();
      expect(m.library.segments[f.segment!.index]!.idle).toBe(true);
      // Never a T-pose: the arms stay down.
      expect(
        Math.hypot(f.features[J.ElbowLeft * 3]!, f.features[J.ElbowLeft * 3 + 1]!, f.features[J.ElbowLeft * 3 + 2]!),
      ).toBeGreaterThan(1);
      // The root holds where the person was.
      expect(f.root.position).toEqual(frames[99]!.root.position);
    }
    // Still moving (idle motion, not a freeze).
    expect(Array.from(frames[150]!.features)).not.toEqual(Array.from(frames[160]!.features));
    // After the blend, the idle segment is shown as it is.
    const f = frames[170]!;
    const seg = m.library.segments[f.segment!.index]!;
    for (let j = 0; j < JOINT_COUNT; j++)
      expect(jointStep(f.features, seg.frames, j, 0, f.segment!.tau * 75)).toBeLessThan(1e-4);
    // Back to the input once the person returns and the blend has settled.
    expect(frames[200]!.idle).toBe(false);
    expect(frames[200]!.segment).toBeNull();
    const g = frames[260]!;
    for (let c = 0; c < FEATURE_SIZE; c++) expect(g.features[c]).toBe(input[260 * 75 + c]);
    // No jump on either edge.
    for (const t of [100, 200]) {
      for (let j = 0; j < JOINT_COUNT; j++)
        expect(jointStep(frames[t]!.features, frames[t - 1]!.features, j)).toBeLessThan(0.05);
    }
  });

  it('plays a gap of nobody of up to 1 s as the motion between the bodies (as live), a longer one as idle motion', async () => {
    const { rec } = noseScratchRecording(300, { start: 1000, reach: 15, hold: 10 }); // just standing
    for (let i = 100; i < 125; i++) rec.present[i] = 0; // body to body 26 frames: bridged
    for (let i = 200; i < 230; i++) rec.present[i] = 0; // 31 frames: nobody
    const { frames, summary } = await scoreRecording(rec, models(), DEFAULT_SETTINGS);
    expect(summary.bridged).toBe(25);
    expect(summary.present).toBe(270);
    const bridged = featuresOf(bridgeShortGaps(rec));
    for (let i = 100; i < 125; i++) {
      const f = frames[i]!;
      expect(f.present, `frame ${i}`).toBe(true);
      expect(f.idle, `frame ${i}`).toBe(false);
      expect(f.segment).toBeNull();
      for (let c = 0; c < FEATURE_SIZE; c++) expect(f.features[c]).toBe(bridged[i * 75 + c]);
    }
    for (let i = 200; i < 230; i++) expect(frames[i]!.idle, `frame ${i}`).toBe(true);
  });

  it('starts in idle motion when the first frames have no body', async () => {
    const p = createPipeline(models(), DEFAULT_SETTINGS);
    const f = (await p.step({}))!;
    expect(f.idle).toBe(true);
    expect(f.segment).toEqual({ index: 0, name: 'idle-a', tau: 0 });
    expect(Array.from(f.features)).toEqual(Array.from(models().library.segments[0]!.frames.subarray(0, 75)));
  });

  it('treats a frame with lost tracking (mean confidence under the setting) as nobody', async () => {
    const p = createPipeline(models(), DEFAULT_SETTINGS);
    const pos = noseScratchRecording(1).rec.positions;
    const f = (await p.step({ positions: pos, confidence: new Float32Array(25).fill(0.1) }))!;
    expect(f.present).toBe(false);
    expect(f.idle).toBe(true);
  });
});

/**
 * What a webcam gives a kiosk: nobody, then a person steps in whose first estimates are wild (a wrist
 * flipped for a frame), a stall (the estimate held for 12 frames, then it catches up with a forearm
 * flipped by 1.2 rad, which stays), the person leaves and comes back.
 */
function webcamStepIn(): { rec: Recording; glitch: number; stall: [number, number] } {
  const n = 270;
  const rec = emptyRecording(n, {
    format: 'test',
    source: 'test',
    bodiesSeen: ['1'],
    bodyChosen: '1',
    sourceFps: FPS,
    resampled: false,
    warnings: [],
  });
  const glitch = 62;
  const stall: [number, number] = [90, 102];
  for (let i = 0; i < n; i++) {
    const here = (i >= 60 && i < 150) || i >= 210;
    if (!here) continue;
    const t = i >= stall[0] && i < stall[1] ? stall[0] / FPS : i / FPS;
    const f = standingFeatures(t);
    if (i === glitch) f[J.WristLeft * 3] = f[J.WristLeft * 3]! + 1.3;
    if (i >= stall[1] && i < 150) f[J.ElbowLeft * 3 + 1] = f[J.ElbowLeft * 3 + 1]! + 1.2;
    rec.positions.set(positionsOf(f), i * FEATURE_SIZE);
    rec.confidence.fill(1, i * JOINT_COUNT, (i + 1) * JOINT_COUNT);
    rec.present[i] = 1;
  }
  return { rec, glitch, stall };
}

const largestStep = (frames: FrameOutput[], from = 1, to = frames.length): { step: number; at: number } => {
  let step = 0;
  let at = -1;
  for (let t = Math.max(1, from); t < to; t++) {
    for (let j = 0; j < JOINT_COUNT; j++) {
      const s = jointStep(frames[t]!.features, frames[t - 1]!.features, j);
      if (s > step) [step, at] = [s, t];
    }
  }
  return { step, at };
};

describe('pipeline live blending (liveBlend): input that jumps, people who come and go', () => {
  it('never moves a joint more than the jump limit in a frame: step-in, glitch, stall, leaving, return', async () => {
    const { rec, glitch, stall } = webcamStepIn();
    // Off (recordings): the shown live joints are the input, glitches included: the fixture pops.
    const raw = await stepAll(rec, models());
    expect(largestStep(raw, glitch, glitch + 2).step).toBeGreaterThan(0.5);
    expect(largestStep(raw, stall[1], stall[1] + 1).step).toBeGreaterThan(1);
    // On (the live view): bounded everywhere, the step-in, both glitches and both edges of leaving.
    const p = createPipeline(models(), DEFAULT_SETTINGS, { liveBlend: LIVE_BLEND });
    const live: FrameOutput[] = [];
    for (let i = 0; i < rec.frameCount; i++) {
      live.push(
        (await p.step(
          rec.present[i]
            ? {
                positions: rec.positions.subarray(i * 75, (i + 1) * 75),
                confidence: rec.confidence.subarray(i * 25, (i + 1) * 25),
              }
            : {},
        ))!,
      );
    }
    const worst = largestStep(live);
    expect(worst.step, `frame ${worst.at}`).toBeLessThanOrEqual(LIVE_BLEND.inputJump + 1e-6);
    expect(live[59]!.idle && !live[60]!.idle && live[150]!.idle && !live[210]!.idle).toBe(true);
    // Timed, and it still follows him: within a second of the flip, of leaving and of stepping back in
    // the avatar shows the input (the flipped forearm, then the idle motion, then him again).
    const input = featuresOf(rec);
    for (const i of [stall[1] + 30, 140, 240, 269]) {
      for (let j = 0; j < JOINT_COUNT; j++)
        expect(jointStep(live[i]!.features, input, j, 0, i * 75), `frame ${i} joint ${j}`).toBeLessThan(1e-3);
    }
    const idle = live[180]!;
    const seg = models().library.segments[idle.segment!.index]!;
    for (let j = 0; j < JOINT_COUNT; j++)
      expect(jointStep(idle.features, seg.frames, j, 0, idle.segment!.tau * 75)).toBeLessThan(1e-3);
    // Off, the same step-in crawls at the motions' own speed: still far from him a second later.
    expect(
      Math.max(...Array.from({ length: JOINT_COUNT }, (_, j) => jointStep(raw[240]!.features, input, j, 0, 240 * 75))),
    ).toBeGreaterThan(0.1);
    // Only the shown pose changes: scores and flags see the raw input.
    for (let i = 0; i < rec.frameCount; i++) {
      expect(Array.from(live[i]!.scores)).toEqual(Array.from(raw[i]!.scores));
      expect(Array.from(live[i]!.partFlags)).toEqual(Array.from(raw[i]!.partFlags));
    }
    // Batched with the same option: the same bits.
    const { frames } = await scoreRecording(rec, models(), DEFAULT_SETTINGS, undefined, {
      liveBlend: LIVE_BLEND,
      initialRoot: { position: [0, 0, 0], heading: 0 },
    });
    expect(outputBytes(frames).equals(outputBytes(live))).toBe(true);
  });

  it('refuses a limit that is not a positive number', () => {
    expect(() => createPipeline(models(), DEFAULT_SETTINGS, { liveBlend: { inputJump: 0, frames: 15 } })).toThrow(
      DecorumError,
    );
    expect(() =>
      createPipeline(models(), DEFAULT_SETTINGS, { liveBlend: { inputJump: 0.35, frames: Number.NaN } }),
    ).toThrow(DecorumError);
  });
});

describe('pipeline input checks', () => {
  it('throws DecorumError naming the frame and field for malformed input', async () => {
    const p = createPipeline(models(), DEFAULT_SETTINGS);
    const bad = new Float32Array(75);
    bad[10] = Number.NaN;
    await expect(p.step({ features: bad })).rejects.toThrow(DecorumError);
    await expect(p.step({ features: new Float32Array(12) })).rejects.toThrow(/frame 0, field "features"/);
    // The pipeline carries on after a bad frame.
    const ok = (await p.step({ features: Float32Array.from(standingFeatures(0)) }))!;
    expect(ok.present).toBe(true);
    expect(ok.i).toBe(0);
  });
});
