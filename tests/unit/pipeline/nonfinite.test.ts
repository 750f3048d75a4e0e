/*
 * A NaN or infinite model output is an error, never a score: a NaN compares false with every threshold,
 * so read as a score it would pass as "appropriate". The trained models (models/) wrapped so that one
 * chosen window's score is not finite: the live pipeline refuses that frame with a message naming it and
 * goes on exactly as if the frame had not come; a recording fails naming the frame.
 */
import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { encodePose } from '../../../src/core/features/pose-features.js';
import { FEATURE_SIZE, J, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { loadModels } from '../../../src/models/load.js';
import { REPO_MODELS_DIR, fsModelSource } from '../../../src/models/node/fs-source.js';
import { SerialSession } from '../../../src/models/ort.js';
import type { OrtSession } from '../../../src/models/ort.js';
import { ModelOutputError } from '../../../src/models/output-check.js';
import { OnnxReliabilityModel } from '../../../src/models/reliability.js';
import { OnnxSelectorModel } from '../../../src/models/selector.js';
import type { Models, ReliabilityModel, SelectorModel } from '../../../src/models/model-types.js';
import { createPipeline, type FrameOutput, type PipelineInput, scoreRecording } from '../../../src/pipeline/index.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';
import { generate } from '../../../src/synth/generate.js';
import { outputBytes } from './pipeline-fixtures.js';

let cached: Promise<Models> | null = null;
const models = (): Promise<Models> => (cached ??= loadModels(fsModelSource(REPO_MODELS_DIR)));

const synth = generate({ scenario: 'nose-scratch', seconds: 20, seed: 1 });
const rec = synth.recording;
const scratch = synth.truth.events.find((e) => e.kind === 'nose-scratch')!;
/** The chosen frame: a tracked frame in the reach of the scratch, so flags and segments follow it. */
const BAD = (() => {
  for (let f = scratch.startFrame + 5; f < rec.frameCount; f++) if (rec.present[f]) return f;
  throw new Error('no tracked frame after the scratch starts');
})();

const inputOf = (f: number): PipelineInput =>
  rec.present[f]
    ? {
        positions: rec.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE),
        confidence: rec.confidence.subarray(f * JOINT_COUNT, (f + 1) * JOINT_COUNT),
      }
    : {};

/** Frame f's 75 pose features as the pipeline computes them from its positions. */
function featuresAt(f: number): Float32Array {
  const tmp = new Float64Array(FEATURE_SIZE);
  encodePose(rec.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE), tmp);
  return Float32Array.from(tmp);
}

/** The window of `windows` (batch x W x 75) at b ends with the pose `last`. */
function endsWith(windows: Float32Array, W: number, b: number, last: Float32Array): boolean {
  const o = (b * W + W - 1) * FEATURE_SIZE;
  for (let c = 0; c < FEATURE_SIZE; c++) if (windows[o + c] !== last[c]) return false;
  return true;
}

/** The real autoencoder, except that the window ending at frame `bad` scores `value` for `joint`. */
function poisoned(
  inner: ReliabilityModel,
  bad: number,
  value: number,
  joint: number,
): ReliabilityModel & { hits: number } {
  const last = featuresAt(bad);
  return {
    window: inner.window,
    hits: 0,
    async score(windows: Float32Array, batch: number, measured?: Uint8Array): Promise<Float32Array> {
      const out = await inner.score(windows, batch, measured);
      for (let b = 0; b < batch; b++) {
        if (!endsWith(windows, inner.window, b, last)) continue;
        out[b * JOINT_COUNT + joint] = value;
        this.hits++;
      }
      return out;
    },
  };
}

const allFinite = (a: ArrayLike<number>): boolean => Array.from(a).every(Number.isFinite);

describe('a NaN or infinite reliability score (trained models)', () => {
  it('the live pipeline refuses that frame with a message naming it and goes on as if it had not come', async () => {
    const m = await models();
    const bad = poisoned(m.reliability, BAD, Number.NaN, J.HandRight);
    const p = createPipeline({ ...m, reliability: bad }, DEFAULT_SETTINGS);
    // The reference: the same models, unpoisoned, that never see frame BAD.
    const ref = createPipeline(m, DEFAULT_SETTINGS);
    const got: (FrameOutput | null)[] = [];
    const want: (FrameOutput | null)[] = [];
    for (let f = 0; f < rec.frameCount; f++) {
      if (f === BAD) {
        const err = await p.step(inputOf(f)).then(
          () => null,
          (e: unknown) => e,
        );
        expect(err).toBeInstanceOf(DecorumError);
        expect((err as Error).message).toBe(
          `frame ${BAD}, field "scores": reliability model output "scores" is NaN for joint HandRight, so the frame cannot be scored`,
        );
        // Not taken: the next frame gets its index.
        expect(p.taken).toBe(BAD);
        continue;
      }
      got.push(await p.step(inputOf(f)));
      want.push(await ref.step(inputOf(f)));
    }
    got.push(...(await p.flush()));
    want.push(...(await ref.flush()));
    // The poisoned window was asked for (a pair of it: live windows run two at a time) and refused once.
    expect(bad.hits).toBe(2);
    const out = got.filter((f): f is FrameOutput => f !== null);
    expect(out).toHaveLength(rec.frameCount - 1);
    expect(out.map((f) => f.i)).toEqual(Array.from({ length: rec.frameCount - 1 }, (_, i) => i));
    // Every frame after it is exactly what the pipeline gives when frame BAD never came: its NaN reached
    // no score, no hold, no flag and no pose (a NaN held, or read as 0, would change the frames around it).
    expect(got.map((f) => f === null)).toEqual(want.map((f) => f === null));
    expect(outputBytes(out).equals(outputBytes(want.filter((f): f is FrameOutput => f !== null)))).toBe(true);
    for (const f of out) {
      expect(allFinite(f.scores) && allFinite(f.features), `frame ${f.i}`).toBe(true);
    }
    // The comparison sees the scratch: the right arm is flagged after the refused frame.
    expect(out.some((f) => f.i >= BAD && f.flaggedParts.length > 0)).toBe(true);
  });

  it('a recording with such a frame fails naming the frame, batched or not, for NaN and for +-Infinity', async () => {
    const m = await models();
    // Untracked frames before it, so window k of a batch is not frame start + k.
    const present = rec.present.slice();
    present.fill(0, 20, 27);
    const withGap = { ...rec, present };
    for (const [value, batch] of [
      [Number.NaN, 256],
      [Number.POSITIVE_INFINITY, 16],
      [Number.NEGATIVE_INFINITY, 1],
    ] as const) {
      const bad = poisoned(m.reliability, BAD, value, J.ElbowLeft);
      const frames: FrameOutput[] = [];
      const err = await scoreRecording(
        withGap,
        { ...m, reliability: bad },
        DEFAULT_SETTINGS,
        (f) => void frames.push(f),
        { batch },
      ).then(
        () => null,
        (e: unknown) => e,
      );
      expect(err, `${value}, batch ${batch}`).toBeInstanceOf(DecorumError);
      expect((err as Error).message).toBe(
        `frame ${BAD}, field "scores": reliability model output "scores" is ${value} for joint ElbowLeft, so the frame cannot be scored`,
      );
      // Nothing at or after the bad frame came out (the frames before it streamed out as usual).
      expect(frames.every((f) => f.i < BAD)).toBe(true);
    }
  });

  it('the ONNX wrapper checks its own output: NaN, infinity or the wrong count throws naming the output, window and joint', async () => {
    const W = 30;
    let reply: (n: number) => Float32Array = (n) => new Float32Array(n * JOINT_COUNT).fill(0.25);
    const session = {
      run: async (feeds: Record<string, { dims: readonly number[] }>) => ({
        scores: { data: reply(feeds.windows!.dims[0]!) },
      }),
    } as unknown as OrtSession;
    const rel = new OnnxReliabilityModel(new SerialSession(session), W, 4);
    const windows = new Float32Array(10 * W * FEATURE_SIZE);
    expect(Array.from(await rel.score(windows, 10)).every((v) => v === 0.25)).toBe(true);
    // Runs of 4, 4, 2 windows: the NaN in the second run's third window is window 6 of the batch.
    let run = 0;
    reply = (n) => {
      const out = new Float32Array(n * JOINT_COUNT).fill(0.25);
      if (run++ === 1) out[2 * JOINT_COUNT + J.HandTipLeft] = Number.NaN;
      return out;
    };
    await expect(rel.score(windows, 10)).rejects.toThrow(
      new ModelOutputError('reliability model output "scores" is NaN for joint HandTipLeft', 'scores', 6),
    );
    await expect(rel.score(windows, 10)).resolves.toBeInstanceOf(Float32Array);
    const three = windows.subarray(0, 3 * W * FEATURE_SIZE);
    reply = (n) => new Float32Array(n * JOINT_COUNT).fill(Number.POSITIVE_INFINITY);
    await expect(rel.score(three, 3)).rejects.toThrow(
      /^field "scores": reliability model output "scores" is Infinity for joint SpineBase \(window 0 of the batch\)$/,
    );
    // Too few values would have left zeros behind.
    reply = (n) => new Float32Array(n * JOINT_COUNT - 1).fill(0.25);
    await expect(rel.score(three, 3)).rejects.toThrow(/reliability model output "scores" has 74 values for 3 x 25/);

    // In the pipeline, the wrapper's window becomes the frame: the window of frame BAD is refused.
    const m = await models();
    const last = featuresAt(BAD);
    const onnxBad = {
      run: async (feeds: Record<string, { data: Float32Array; dims: readonly number[] }>) => {
        const n = feeds.windows!.dims[0]!;
        const out = new Float32Array(n * JOINT_COUNT).fill(0.25);
        for (let b = 0; b < n; b++)
          if (endsWith(feeds.windows!.data, W, b, last)) out[b * JOINT_COUNT + J.WristRight] = Number.NaN;
        return { scores: { data: out } };
      },
    } as unknown as OrtSession;
    const wrapped = new OnnxReliabilityModel(new SerialSession(onnxBad), W, 8);
    const present = rec.present.slice();
    present.fill(0, 20, 27);
    await expect(
      scoreRecording({ ...rec, present }, { ...m, reliability: wrapped }, DEFAULT_SETTINGS, () => undefined, {
        batch: 64,
      }),
    ).rejects.toThrow(
      `frame ${BAD}, field "scores": reliability model output "scores" is NaN for joint WristRight, so the frame cannot be scored`,
    );
  });
});

describe('a NaN selector probability (trained models)', () => {
  it('the ONNX wrapper refuses it, naming the output and the segment', async () => {
    const K = 5;
    let probs = Float32Array.from([0.2, 0.2, Number.NaN, 0.2, 0.4]);
    const session = { run: async () => ({ probabilities: { data: probs } }) } as unknown as OrtSession;
    const sel = new OnnxSelectorModel(new SerialSession(session), 1, K);
    await expect(sel.probabilities(new Float32Array(FEATURE_SIZE))).rejects.toThrow(
      new ModelOutputError('selector model output "probabilities" is NaN for segment 2', 'probabilities', 0),
    );
    probs = Float32Array.from([0.2, 0.2, 0.2, 0.4]);
    await expect(sel.probabilities(new Float32Array(FEATURE_SIZE))).rejects.toThrow(/has 4 values for 1 x 5/);
    probs = Float32Array.from([0.2, 0.2, 0.1, 0.1, 0.4]);
    expect(Array.from(await sel.probabilities(new Float32Array(FEATURE_SIZE)))).toEqual(Array.from(probs));
  });

  it('the live pipeline throws for the frame it was composing, then composes the next frames', async () => {
    const m = await models();
    let calls = 0;
    const selector: SelectorModel = {
      window: m.selector.window,
      segmentCount: m.selector.segmentCount,
      async probabilities(poses) {
        const p = await m.selector.probabilities(poses);
        if (calls++ === 0) p[1] = Number.NaN;
        return p;
      },
    };
    const p = createPipeline({ ...m, selector }, DEFAULT_SETTINGS);
    // Someone tracked for 60 frames, then nobody: the avatar goes idle, which asks the selector.
    const errors: string[] = [];
    const out: FrameOutput[] = [];
    const n = 120;
    for (let f = 0; f < n; f++) {
      try {
        const o = await p.step(f < 60 ? inputOf(f) : {});
        if (o) out.push(o);
      } catch (e) {
        expect(e).toBeInstanceOf(DecorumError);
        errors.push((e as Error).message);
      }
    }
    out.push(...(await p.flush()));
    expect(errors).toHaveLength(1);
    const lost = Number(/^frame (\d+), /.exec(errors[0]!)?.[1]);
    expect(errors[0]).toBe(
      `frame ${lost}, field "probabilities": selector model output "probabilities" is NaN for segment 1, so no segment can be picked`,
    );
    expect(lost).toBeGreaterThanOrEqual(60);
    // Every frame was taken; only the one being composed is missing, and the next goes idle on a segment.
    expect(p.taken).toBe(n);
    expect(out.map((f) => f.i)).toEqual(Array.from({ length: n }, (_, i) => i).filter((i) => i !== lost));
    const next = out.find((f) => f.i === lost + 1)!;
    expect(next.idle && next.segment !== null && allFinite(next.features)).toBe(true);
  });
});
