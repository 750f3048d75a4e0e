/*
 * The pipeline with the trained models (models/, or the folder in DECORUM_MODELS) in onnxruntime-web, on
 * generated recordings of the paper's case: the receptionist scratching their nose.
 */
import { describe, expect, it } from 'vitest';
import { angleBetween, multiply } from '../../../src/core/math/quat.js';
import { jointRotation } from '../../../src/core/features/pose-features.js';
import { J, PART_JOINTS, PART_NAMES } from '../../../src/core/skeleton/joints.js';
import { loadModels } from '../../../src/models/load.js';
import { REPO_MODELS_DIR, fsModelSource } from '../../../src/models/node/fs-source.js';
import type { Models } from '../../../src/models/model-types.js';
import { createPipeline, firstTrackedRoot, type FrameOutput, scoreRecording } from '../../../src/pipeline/index.js';
import { DEFAULT_SETTINGS, validateSettings } from '../../../src/pipeline/settings.js';
import { LIMB_ROOTS } from '../../../src/pipeline/compose.js';
import { generate } from '../../../src/synth/generate.js';
import type { SynthResult } from '../../../src/synth/generate.js';
import { featuresOf, jointStep, outputBytes, popCheck } from './pipeline-fixtures.js';

const DIR = process.env.DECORUM_MODELS ?? REPO_MODELS_DIR;
const HALF_SECOND = 15;

let cached: Promise<Models> | null = null;
const models = (): Promise<Models> => (cached ??= loadModels(fsModelSource(DIR)));

const WELL_TRACKED = { inferred: false, flicker: false, dropouts: false } as const;

interface Scratch {
  arm: number;
  /** Frames of the behaviour (reach, scratch, return). */
  event: [number, number];
  /**
   * The hand is at the face: the frames its fingertip is within 10 cm of the nose (the generator's
   * noise-free truth). It reaches the face at face[0] and has left it at face[1].
   */
  face: [number, number];
}

/** The nose scratches of a generated recording. */
function scratches(synth: SynthResult): Scratch[] {
  return synth.truth.events
    .filter((e) => e.kind === 'nose-scratch')
    .map((e) => {
      const side = e.contact!.side;
      const tip = side === 'left' ? J.HandTipLeft : J.HandTipRight;
      const { clean, nose } = synth.truth;
      const near = (i: number): boolean =>
        Math.hypot(...[0, 1, 2].map((k) => clean[i * 75 + tip * 3 + k]! - nose[i * 3 + k]!)) < 0.1;
      let a = -1;
      let l = -1;
      for (let i = e.startFrame; i < e.endFrame; i++) {
        if (!near(i)) continue;
        if (a < 0) a = i;
        l = i + 1;
      }
      return {
        arm: PART_NAMES.indexOf(side === 'left' ? 'left_arm' : 'right_arm'),
        event: [e.startFrame, e.endFrame],
        face: [a, l],
      };
    });
}

/** The scripted demo (a right-hand nose scratch at about 12-16 s), with Kinect-like sensor noise. */
const receptionist = (seed: number, noise: boolean | typeof WELL_TRACKED = true): SynthResult =>
  generate({ scenario: 'receptionist', seconds: 30, seed, noise });

// The committed models are always there: missing ones fail here (loadModels names the file), never skip.
describe(`pipeline with the trained models (${DIR})`, () => {
  it('flags the scratching arm within 0.5 s of the hand reaching the face and frees it within 0.5 s of the arm being back', async () => {
    const m = await models();
    const cases = [
      receptionist(1),
      receptionist(2),
      receptionist(3),
      generate({ scenario: 'nose-scratch', seconds: 30, seed: 1 }),
    ];
    let checked = 0;
    for (const synth of cases) {
      const { frames } = await scoreRecording(synth.recording, m, DEFAULT_SETTINGS);
      for (const { arm, event, face } of scratches(synth)) {
        const flagged = frames.map((f) => f.partFlags[arm] !== 0);
        const first = flagged.indexOf(true, event[0] - HALF_SECOND);
        const where = `${synth.recording.info.source} frames ${face[0]}-${face[1]}`;
        expect(first, where).toBeGreaterThanOrEqual(event[0] - HALF_SECOND);
        expect(Math.abs(first - face[0]), where).toBeLessThanOrEqual(HALF_SECOND);
        let end = first;
        while (end < frames.length && flagged[end]) end++;
        // Replaced throughout, on the way back too (the score hold), and live again no later than half a
        // second after the arm is back at rest (the end of the labelled span).
        expect(end, where).toBeGreaterThanOrEqual(face[1]);
        expect(end - event[1], where).toBeLessThanOrEqual(HALF_SECOND);
        checked++;
      }
    }
    expect(checked).toBeGreaterThanOrEqual(7);
  });

  it('keeps every other part live while a well-tracked arm scratches', async () => {
    for (const seed of [1, 2, 3]) {
      const synth = receptionist(seed, WELL_TRACKED);
      const { frames } = await scoreRecording(synth.recording, await models(), DEFAULT_SETTINGS);
      for (const { arm, event } of scratches(synth)) {
        for (let i = event[0]; i < event[1] + HALF_SECOND; i++) {
          expect(
            frames[i]!.flaggedParts.filter((p) => p !== PART_NAMES[arm]),
            `seed ${seed} frame ${i}`,
          ).toEqual([]);
        }
      }
    }
  });

  it('composes the scratching arm from the library segment, and the rest from the input', async () => {
    const synth = receptionist(1);
    const { arm, face } = scratches(synth)[0]!;
    const m = await models();
    const { frames } = await scoreRecording(synth.recording, m, DEFAULT_SETTINGS);
    const input = featuresOf(synth.recording);
    const bySegment = new Map(m.library.segments.map((s) => [s.index, s]));
    let settled = 0;
    for (let i = face[0] + HALF_SECOND; i < face[1]; i++) {
      const f = frames[i]!;
      expect(f.segment).not.toBeNull();
      const seg = bySegment.get(f.segment!.index)!;
      // Settled joints show the segment's frame tau; blending ones are on their way to it. The limb root
      // (the clavicle) stays the operator's, and the upper arm points where the segment's does in the
      // body's frame (compose.ts LimbRoots).
      const limb = LIMB_ROOTS.find((l) => l.part === arm)!;
      for (let a = 0; a < 3; a++)
        expect(f.features[limb.root * 3 + a]).toBe(frames[face[0] + HALF_SECOND]!.features[limb.root * 3 + a]);
      for (const j of PART_JOINTS[PART_NAMES[arm]!]) {
        if (j === limb.root) continue;
        const err =
          j === limb.child
            ? angleBetween(
                multiply(jointRotation(f.features, 0, limb.root), jointRotation(f.features, 0, j)),
                multiply(
                  jointRotation(seg.frames, f.segment!.tau * 75, limb.root),
                  jointRotation(seg.frames, f.segment!.tau * 75, j),
                ),
              )
            : jointStep(f.features, seg.frames, j, 0, f.segment!.tau * 75);
        if (f.offsets[j] === 0) {
          expect(err, `frame ${i}`).toBeLessThan(1e-4);
          settled++;
        } else expect(err).toBeCloseTo(f.offsets[j]!, 3);
      }
      // Parts that have been live for the last second are the input, bit for bit.
      PART_NAMES.forEach((p, q) => {
        if (frames.slice(Math.max(0, i - 30), i + 1).some((g) => g.partFlags[q])) return;
        for (const j of PART_JOINTS[p])
          for (let a = 0; a < 3; a++) expect(f.features[j * 3 + a]).toBe(input[i * 75 + j * 3 + a]);
      });
    }
    expect(settled).toBeGreaterThan(0);
  });

  it('does not pop at any transition', async () => {
    for (const seed of [1, 2]) {
      const synth = receptionist(seed);
      const m = await models();
      const { frames } = await scoreRecording(synth.recording, m, DEFAULT_SETTINGS);
      const { transitions, violations } = popCheck(frames, featuresOf(synth.recording), m.library.segments);
      expect(violations).toEqual([]);
      expect(transitions).toBeGreaterThan(0);
    }
  });

  it('gives identical bytes on every run, batched or frame by frame', async () => {
    const rec = receptionist(3).recording;
    const m = await models();
    const a = await scoreRecording(rec, m, DEFAULT_SETTINGS);
    const b = await scoreRecording(rec, m, DEFAULT_SETTINGS, undefined, { batch: 37 });
    const p = createPipeline(m, DEFAULT_SETTINGS, { initialRoot: firstTrackedRoot(rec) });
    const c: FrameOutput[] = [];
    for (let i = 0; i < rec.frameCount; i++) {
      const o = await p.step(
        rec.present[i]
          ? {
              positions: rec.positions.subarray(i * 75, (i + 1) * 75),
              confidence: rec.confidence.subarray(i * 25, (i + 1) * 25),
            }
          : {},
      );
      // The trained card looks ahead: frame i comes out delay steps later, the last ones at the flush.
      expect(o === null, `step ${i}`).toBe(i < p.delay);
      if (o) c.push(o);
    }
    c.push(...(await p.flush()));
    expect(p.delay).toBe(m.thresholds.lookaheadFrames);
    expect(c.map((f) => f.i)).toEqual(Array.from({ length: rec.frameCount }, (_, i) => i));
    const ab = outputBytes(a.frames);
    expect(ab.equals(outputBytes(b.frames))).toBe(true);
    expect(ab.equals(outputBytes(c))).toBe(true);
  });

  it('the baseline leaves the well-tracked nose scratch alone', async () => {
    const synth = receptionist(1, WELL_TRACKED);
    const { arm, face } = scratches(synth)[0]!;
    const { frames } = await scoreRecording(synth.recording, await models(), validateSettings({ method: 'baseline' }));
    const during = frames.slice(face[0], face[1]);
    expect(during.filter((f) => f.partFlags[arm]).length / during.length).toBeLessThan(0.05);
  });
});
