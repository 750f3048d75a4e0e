/**
 * The pipeline with the trained models (models/, or the folder in DECORUM_MODELS) in onnxruntime-web, on
 * generated recordings of the paper's case: the receptionist scratching their nose.
 */
import { existsSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { PART_JOINTS, PART_NAMES } from '../../src/core/skeleton/joints.js';
import { loadModels } from '../../src/models/load.js';
import { REPO_MODELS_DIR, fsModelSource } from '../../src/models/node/fs-source.js';
import type { Models } from '../../src/models/types.js';
import type { FrameOutput } from '../../src/pipeline/pipeline.js';
import { createPipeline, firstTrackedRoot, scoreRecording } from '../../src/pipeline/pipeline.js';
import { DEFAULT_SETTINGS, validateSettings } from '../../src/pipeline/settings.js';
import { generate } from '../../src/synth/generate.js';
import type { SynthResult } from '../../src/synth/generate.js';
import { featuresOf, jointStep, popCheck } from './pipeline-fixtures.js';

const DIR = process.env.DECORUM_MODELS ?? REPO_MODELS_DIR;
const HAVE_MODELS = existsSync(`${DIR.replace(/\/?$/, '/')}model-card.json`);
const HALF_SECOND = 15;

let cached: Promise<Models> | null = null;
const models = (): Promise<Models> => (cached ??= loadModels(fsModelSource(DIR)));

/** The scripted demo: a right-hand nose scratch at about 12-16 s, with Kinect-like sensor noise. */
function receptionist(seed: number): { synth: SynthResult; arm: number; contact: [number, number]; event: [number, number] } {
  const synth = generate({ scenario: 'receptionist', seconds: 30, seed });
  const e = synth.truth.events.find((x) => x.kind === 'nose-scratch')!;
  const arm = PART_NAMES.indexOf(e.contact!.side === 'left' ? 'left_arm' : 'right_arm');
  return { synth, arm, contact: [Math.round(e.contact!.start * 30), Math.round(e.contact!.end * 30)], event: [e.startFrame, e.endFrame] };
}

function bytesOf(frames: FrameOutput[]): Buffer {
  return Buffer.concat(frames.map((f) => Buffer.concat([
    Buffer.from(f.scores.buffer), Buffer.from(f.baselineScores.buffer), Buffer.from(f.features.buffer),
    Buffer.from(f.partFlags.buffer), Buffer.from(Float64Array.from([...f.root.position, f.root.heading, f.segment?.index ?? -1, f.segment?.tau ?? -1]).buffer),
  ])));
}

describe.skipIf(!HAVE_MODELS)(`pipeline with the trained models (${DIR})`, () => {
  for (const seed of [1, 2]) {
    it(`flags the scratching arm within 0.5 s of the hand reaching the face and frees it within 0.5 s (seed ${seed})`, async () => {
      const { synth, arm, contact } = receptionist(seed);
      const { frames } = await scoreRecording(synth.recording, await models(), DEFAULT_SETTINGS);
      const flagged = frames.map((f) => f.partFlags[arm] !== 0);
      // The run of flagged frames that covers the contact.
      const first = flagged.indexOf(true, contact[0] - 2 * HALF_SECOND);
      expect(first, 'flagged at all').toBeGreaterThanOrEqual(0);
      expect(first).toBeLessThanOrEqual(contact[0] + HALF_SECOND);
      let last = first;
      while (last + 1 < frames.length && flagged[last + 1]) last++;
      expect(last + 1).toBeGreaterThanOrEqual(contact[1] - HALF_SECOND);
      expect(last + 1).toBeLessThanOrEqual(contact[1] + HALF_SECOND);
      // While the hand is at the face the arm stays replaced; the rest of the body stays live.
      for (let i = contact[0] + HALF_SECOND; i < contact[1]; i++) {
        expect(flagged[i], `frame ${i}`).toBe(true);
        expect(frames[i]!.flaggedParts, `frame ${i}`).toEqual([PART_NAMES[arm]]);
      }
    });
  }

  it('composes the scratching arm from the library segment, and the rest from the input', async () => {
    const { synth, arm, contact } = receptionist(1);
    const m = await models();
    const { frames } = await scoreRecording(synth.recording, m, DEFAULT_SETTINGS);
    const input = featuresOf(synth.recording);
    const bySegment = new Map(m.library.segments.map((s) => [s.index, s]));
    let settled = 0;
    for (let i = contact[0] + HALF_SECOND; i < contact[1]; i++) {
      const f = frames[i]!;
      expect(f.segment).not.toBeNull();
      const seg = bySegment.get(f.segment!.index)!;
      // Settled joints show the segment's frame tau; blending ones are on their way to it.
      for (const j of PART_JOINTS[PART_NAMES[arm]!]) {
        const err = jointStep(f.features, seg.frames, j, 0, f.segment!.tau * 75);
        if (f.offsets[j] === 0) {
          expect(err, `frame ${i}`).toBeLessThan(1e-4);
          settled++;
        } else expect(err).toBeCloseTo(f.offsets[j]!, 3);
      }
      // Parts that have been live for the last second are the input, bit for bit.
      PART_NAMES.forEach((p, q) => {
        if (frames.slice(Math.max(0, i - 30), i + 1).some((g) => g.partFlags[q])) return;
        for (const j of PART_JOINTS[p]) for (let a = 0; a < 3; a++) expect(f.features[j * 3 + a]).toBe(input[i * 75 + j * 3 + a]);
      });
    }
    expect(settled).toBeGreaterThan(0);
  });

  it('does not pop at any transition', async () => {
    for (const seed of [1, 2]) {
      const { synth } = receptionist(seed);
      const m = await models();
      const { frames } = await scoreRecording(synth.recording, m, DEFAULT_SETTINGS);
      const { transitions, violations } = popCheck(frames, featuresOf(synth.recording), m.library.segments);
      expect(violations).toEqual([]);
      expect(transitions).toBeGreaterThan(0);
    }
  });

  it('gives identical bytes on every run, batched or frame by frame', async () => {
    const { synth } = receptionist(3);
    const rec = synth.recording;
    const m = await models();
    const a = await scoreRecording(rec, m, DEFAULT_SETTINGS);
    const b = await scoreRecording(rec, m, DEFAULT_SETTINGS, undefined, { batch: 37 });
    const p = createPipeline(m, DEFAULT_SETTINGS, { initialRoot: firstTrackedRoot(rec) });
    const c: FrameOutput[] = [];
    for (let i = 0; i < rec.frameCount; i++) {
      c.push(await p.step(rec.present[i] ? {
        positions: rec.positions.subarray(i * 75, (i + 1) * 75), confidence: rec.confidence.subarray(i * 25, (i + 1) * 25),
      } : {}));
    }
    const ab = bytesOf(a.frames);
    expect(ab.equals(bytesOf(b.frames))).toBe(true);
    expect(ab.equals(bytesOf(c))).toBe(true);
  });

  it('the baseline leaves the well-tracked nose scratch alone', async () => {
    const synth = generate({ scenario: 'receptionist', seconds: 30, seed: 1, noise: { inferred: false, flicker: false, dropouts: false } });
    const e = synth.truth.events.find((x) => x.kind === 'nose-scratch')!;
    const { frames } = await scoreRecording(synth.recording, await models(), validateSettings({ method: 'baseline' }));
    const arm = PART_NAMES.indexOf(e.contact!.side === 'left' ? 'left_arm' : 'right_arm');
    const during = frames.slice(Math.round(e.contact!.start * 30), Math.round(e.contact!.end * 30));
    expect(during.filter((f) => f.partFlags[arm]).length / during.length).toBeLessThan(0.05);
  });
});
