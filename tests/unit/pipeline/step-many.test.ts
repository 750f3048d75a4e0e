/*
 * Pipeline.stepMany: frames that arrive together (a pose estimate releases a few ticks at once) are
 * scored in one batch of the autoencoder, and every result is what step() one by one gives, bit for bit:
 * the trained models in onnxruntime-web, a recording with people leaving and coming back, malformed
 * frames among the good ones, and a window the model cannot score.
 */
import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { encodePose } from '../../../src/core/features/pose-features.js';
import { FEATURE_SIZE, J, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { loadModels } from '../../../src/models/load.js';
import type { Models, ReliabilityModel } from '../../../src/models/model-types.js';
import { REPO_MODELS_DIR, fsModelSource } from '../../../src/models/node/fs-source.js';
import {
  createPipeline,
  type FrameOutput,
  LIVE_BLEND,
  type PipelineInput,
  type StepResult,
} from '../../../src/pipeline/index.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';
import { generate } from '../../../src/synth/generate.js';
import { outputBytes } from './pipeline-fixtures.js';

let cached: Promise<Models> | null = null;
const models = (): Promise<Models> => (cached ??= loadModels(fsModelSource(REPO_MODELS_DIR)));

// A nose scratch (flags, a segment, blends), with a second of nobody cut in so the history clears.
const rec = generate({ scenario: 'nose-scratch', seconds: 20, seed: 3 }).recording;
const GAP = [150, 180] as const;
for (let f = GAP[0]; f < GAP[1]; f++) rec.present[f] = 0;

const inputOf = (f: number): PipelineInput =>
  rec.present[f]
    ? {
        positions: rec.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE),
        confidence: rec.confidence.subarray(f * JOINT_COUNT, (f + 1) * JOINT_COUNT),
      }
    : {};

/** Malformed inputs step() refuses: a NaN feature, the wrong count. */
const MALFORMED: PipelineInput[] = [
  { features: Float32Array.from({ length: FEATURE_SIZE }, (_, c) => (c === 10 ? Number.NaN : 0)) },
  { features: new Float32Array(12) },
];

/** The inputs: the recording, with a malformed frame after every 97th. */
const inputs: PipelineInput[] = [];
for (let f = 0; f < rec.frameCount; f++) {
  inputs.push(inputOf(f));
  if (f % 97 === 50) inputs.push(MALFORMED[f % 2]!);
}

/** step() one by one, results as stepMany gives them. */
async function oneByOne(p: ReturnType<typeof createPipeline>, xs: readonly PipelineInput[]): Promise<StepResult[]> {
  const out: StepResult[] = [];
  for (const x of xs) {
    const before = p.taken;
    try {
      out.push({ output: await p.step(x) });
    } catch (error) {
      out.push({ error, taken: p.taken > before });
    }
  }
  return out;
}

/** Group sizes as a camera releases ticks: 1 to 5, cycling. */
async function inGroups(p: ReturnType<typeof createPipeline>, xs: readonly PipelineInput[]): Promise<StepResult[]> {
  const out: StepResult[] = [];
  for (let i = 0, g = 0; i < xs.length; g++) {
    const n = 1 + (g % 5);
    out.push(...(await p.stepMany(xs.slice(i, i + n))));
    i += n;
  }
  return out;
}

const outputs = (rs: StepResult[]): FrameOutput[] => rs.flatMap((r) => ('output' in r && r.output ? [r.output] : []));
const errors = (rs: StepResult[]): string[] =>
  rs.flatMap((r, k) => (r.error === undefined ? [] : [`${k}: ${(r.error as Error).message} taken=${r.taken}`]));

describe('Pipeline.stepMany (trained models)', () => {
  it('gives every frame what step() one by one gives, bit for bit, malformed frames refused in place', async () => {
    const m = await models();
    for (const lookahead of [undefined, 0]) {
      const options = { liveBlend: LIVE_BLEND, lookahead };
      const a = createPipeline(m, DEFAULT_SETTINGS, options);
      const b = createPipeline(m, DEFAULT_SETTINGS, options);
      const want = await oneByOne(a, inputs);
      const got = await inGroups(b, inputs);
      expect(got).toHaveLength(inputs.length);
      expect(errors(got)).toEqual(errors(want));
      expect(errors(got)).toHaveLength(inputs.length - rec.frameCount);
      const held = (r: StepResult): boolean => 'output' in r && r.output === null;
      expect(got.map(held)).toEqual(want.map(held));
      want.push(...(await a.flush()).map((output) => ({ output })));
      got.push(...(await b.flush()).map((output) => ({ output })));
      const out = outputs(got);
      expect(out.map((f) => f.i)).toEqual(Array.from({ length: rec.frameCount }, (_, i) => i));
      expect(outputBytes(out).equals(outputBytes(outputs(want)))).toBe(true);
      // The comparison sees what matters: flags, a segment and the gap's idle frames.
      expect(out.some((f) => f.flaggedParts.length > 0 && f.segment)).toBe(true);
      expect(out[GAP[0] + 5]!.present).toBe(false);
    }
  });

  it('runs one autoencoder batch for the frames of a group', async () => {
    const m = await models();
    const calls: number[] = [];
    const counting: ReliabilityModel = {
      window: m.reliability.window,
      score: (w, batch, measured) => {
        calls.push(batch);
        return m.reliability.score(w, batch, measured);
      },
    };
    const p = createPipeline({ ...m, reliability: counting }, DEFAULT_SETTINGS);
    await p.stepMany([0, 1, 2].map(inputOf));
    await p.stepMany([3].map(inputOf));
    await p.stepMany([4, 5, MALFORMED[0]!, 6].map((x) => (typeof x === 'number' ? inputOf(x) : x)));
    // Three frames in one batch; a lone frame as its pair; a malformed frame takes no window.
    expect(calls).toEqual([3, 2, 3]);
    expect(p.taken).toBe(7);
  });

  it('refuses a window the model cannot score as step() does, and goes on with the group', async () => {
    const m = await models();
    const BAD = 40;
    // The window ending at frame BAD (its last pose: frame BAD's features) scores NaN for the right hand,
    // in whatever batch it comes.
    const tmp = new Float64Array(FEATURE_SIZE);
    encodePose(rec.positions.subarray(BAD * FEATURE_SIZE, (BAD + 1) * FEATURE_SIZE), tmp);
    const last = Float32Array.from(tmp);
    const per = m.reliability.window * FEATURE_SIZE;
    let hits = 0;
    const poisoned: ReliabilityModel = {
      window: m.reliability.window,
      async score(w, batch, measured) {
        const out = await m.reliability.score(w, batch, measured);
        for (let k = 0; k < batch; k++) {
          const end = w.subarray((k + 1) * per - FEATURE_SIZE, (k + 1) * per);
          if (end.every((v, c) => v === last[c])) {
            out[k * JOINT_COUNT + J.HandRight] = Number.NaN;
            hits++;
          }
        }
        return out;
      },
    };
    const a = createPipeline({ ...m, reliability: poisoned }, DEFAULT_SETTINGS);
    const b = createPipeline({ ...m, reliability: poisoned }, DEFAULT_SETTINGS);
    const xs = Array.from({ length: 80 }, (_, f) => inputOf(f));
    const want = await oneByOne(a, xs);
    hits = 0;
    const got = await inGroups(b, xs);
    // Once in its group's batch, then alone (as a pair) when the group goes frame by frame.
    expect(hits).toBe(3);
    expect(errors(want)).toHaveLength(1);
    expect(errors(got)).toEqual(errors(want));
    const refused = got[BAD]!;
    expect(refused.error).toBeInstanceOf(DecorumError);
    expect((refused.error as Error).message).toMatch(
      new RegExp(`^frame ${BAD}, field "scores": .*NaN for joint HandRight`),
    );
    expect(outputBytes(outputs(got)).equals(outputBytes(outputs(want)))).toBe(true);
    expect(b.taken).toBe(a.taken);
  });
});
