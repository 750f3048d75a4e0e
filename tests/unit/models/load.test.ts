import { existsSync, mkdtempSync, readFileSync, writeFileSync, copyFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { contactChannelRows } from '../../../src/core/features/contact-channels.js';
import { readLabanotation } from '../../../src/training/node/labanotation-files.js';
import { recordingFeatures } from '../../../src/training/recording-features.js';
import { FEATURE_SIZE, J, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { contactHintsOf, parseModelCard } from '../../../src/models/card.js';
import { loadModels } from '../../../src/models/load.js';
import { REPO_MODELS_DIR, fsModelSource } from '../../../src/models/node/fs-source.js';
import type { Models } from '../../../src/models/model-types.js';

interface ReliabilityRef {
  shape: number[];
  windows: number[];
  scores: number[];
  proximity?: number[];
}
interface SelectorRef {
  shape: number[];
  poses: number[];
  probabilities: number[];
}

const ref = <T>(name: string): T => JSON.parse(readFileSync(join(REPO_MODELS_DIR, 'parity', name), 'utf8')) as T;
/**
 * Largest difference, relative to the reference where it is over 1: scores are float32 and reach the
 * thousands (a joint far over its threshold), where one ulp is already 1.2e-4.
 */
const maxDiff = (a: ArrayLike<number>, b: ArrayLike<number>): number => {
  expect(a.length).toBe(b.length);
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]! - b[i]!) / Math.max(1, Math.abs(b[i]!)));
  return m;
};

describe('committed models in onnxruntime-web', () => {
  let models: Models;
  beforeAll(async () => {
    models = await loadModels(fsModelSource(REPO_MODELS_DIR));
  });

  it('reliability scores equal the PyTorch reference within 1e-4', async () => {
    const r = ref<ReliabilityRef>('reliability.json');
    const [batch, window, size] = r.shape as [number, number, number];
    expect([window, size]).toEqual([models.reliability.window, FEATURE_SIZE]);
    const scores = await models.reliability.score(Float32Array.from(r.windows), batch);
    expect(scores.length).toBe(batch * JOINT_COUNT);
    expect(maxDiff(scores, r.scores)).toBeLessThan(1e-4);
  });

  it('computes the contact channel input exactly as the training export did (one data path)', () => {
    const r = ref<ReliabilityRef>('reliability.json');
    const card = parseModelCard(readFileSync(join(REPO_MODELS_DIR, 'model-card.json'), 'utf8'));
    const names = card.reliability.inputs.map((i) => i.name);
    expect(names).toEqual(['windows', 'proximity']);
    // PyTorch scored these windows with the proximity channels TypeScript exported; the model computes
    // its own from the poses, so the scores above only match when both are the same function.
    const rows = r.shape[0]! * r.shape[1]!;
    const channels = Number(card.reliability.inputs[1]!.shape[2]);
    expect(r.proximity!.length).toBe(rows * channels);
    expect(maxDiff(contactChannelRows(Float32Array.from(r.windows), rows, channels), r.proximity!)).toBeLessThan(1e-6);
  });

  it('reusing the face proximity of overlapping windows gives the scores of computing it afresh', async () => {
    const rec = readLabanotation('Ges03_drawlines.csv');
    const rows = recordingFeatures(rec);
    const W = models.reliability.window;
    const per = W * FEATURE_SIZE;
    const windowAt = (end: number): Float32Array =>
      rows.features.slice((end - W + 1) * FEATURE_SIZE, (end + 1) * FEATURE_SIZE);
    // five consecutive windows (each shares 29 rows with the one before), and the same five with an
    // unrelated window between them, so nothing overlaps
    const ends = [60, 61, 62, 63, 64];
    const overlapping = new Float32Array(ends.length * per);
    ends.forEach((e, b) => overlapping.set(windowAt(e), b * per));
    const apart = new Float32Array(2 * ends.length * per);
    ends.forEach((e, b) => {
      apart.set(windowAt(e), 2 * b * per);
      apart.set(windowAt(150 - 7 * b), (2 * b + 1) * per);
    });
    const fresh = await loadModels(fsModelSource(REPO_MODELS_DIR));
    const a = await models.reliability.score(overlapping, ends.length);
    const b = await fresh.reliability.score(apart, 2 * ends.length);
    for (let k = 0; k < ends.length; k++) {
      expect(
        maxDiff(
          a.subarray(k * JOINT_COUNT, (k + 1) * JOINT_COUNT),
          b.subarray(2 * k * JOINT_COUNT, (2 * k + 1) * JOINT_COUNT),
        ),
      ).toBeLessThan(1e-5);
    }
    // one window per call, as the live pipeline sends them: the overlap with the previous call is reused
    for (const e of [61, 62]) {
      const one = await models.reliability.score(Float32Array.from([...windowAt(e), ...windowAt(e)]), 2);
      const k = ends.indexOf(e);
      expect(
        maxDiff(one.subarray(0, JOINT_COUNT), b.subarray(2 * k * JOINT_COUNT, (2 * k + 1) * JOINT_COUNT)),
      ).toBeLessThan(1e-5);
    }
  });

  it("batching does not change a window's scores (one at a time, and split into runs of 1)", async () => {
    const r = ref<ReliabilityRef>('reliability.json');
    const per = r.shape[1]! * FEATURE_SIZE;
    const all = Float32Array.from(r.windows);
    const single = await models.reliability.score(all.slice(per, 2 * per), 1);
    expect(maxDiff(single, r.scores.slice(JOINT_COUNT, 2 * JOINT_COUNT))).toBeLessThan(1e-4);
    const tiny = await loadModels(fsModelSource(REPO_MODELS_DIR), { maxBatch: 1 });
    // 5 windows: the reference pair repeated, so runs of 1 cross every boundary
    const five = new Float32Array(5 * per);
    for (let b = 0; b < 5; b++) five.set(all.subarray((b % 2) * per, ((b % 2) + 1) * per), b * per);
    const s5 = await tiny.reliability.score(five, 5);
    for (let b = 0; b < 5; b++) {
      expect(
        maxDiff(
          s5.subarray(b * JOINT_COUNT, (b + 1) * JOINT_COUNT),
          r.scores.slice((b % 2) * JOINT_COUNT, ((b % 2) + 1) * JOINT_COUNT),
        ),
      ).toBeLessThan(1e-4);
    }
    expect((await models.reliability.score(new Float32Array(0), 0)).length).toBe(0);
  });

  it('selector probabilities equal the PyTorch reference within 1e-4 and sum to 1', async () => {
    const r = ref<SelectorRef>('selector.json');
    const [batch, window] = r.shape as [number, number];
    expect(window).toBe(models.selector.window);
    const per = window * FEATURE_SIZE;
    const K = models.selector.segmentCount;
    for (let b = 0; b < batch; b++) {
      const p = await models.selector.probabilities(Float32Array.from(r.poses.slice(b * per, (b + 1) * per)));
      expect(p.length).toBe(K);
      expect(maxDiff(p, r.probabilities.slice(b * K, (b + 1) * K))).toBeLessThan(1e-4);
      expect(Math.abs(p.reduce((x, y) => x + y, 0) - 1)).toBeLessThan(1e-4);
    }
  });

  it('overlapping calls are serialised, not rejected', async () => {
    const r = ref<ReliabilityRef>('reliability.json');
    const w = Float32Array.from(r.windows);
    const results = await Promise.all([1, 2, 3].map(() => models.reliability.score(w, r.shape[0]!)));
    for (const s of results) expect(maxDiff(s, r.scores)).toBeLessThan(1e-4);
  });

  it('library, thresholds and card agree in shape', () => {
    const { library, thresholds, card } = models;
    expect(library.segments.length).toBe(models.selector.segmentCount);
    expect(library.segments.length).toBe(27);
    expect(new Set(library.segments.map((s) => s.name)).size).toBe(library.segments.length);
    expect(library.segments.some((s) => s.idle)).toBe(true);
    library.segments.forEach((s, i) => {
      expect(s.index).toBe(i);
      expect(s.frames.length).toBe(s.length * FEATURE_SIZE);
      expect(s.length).toBeGreaterThanOrEqual(30);
      expect(s.name).toMatch(/^[a-z0-9-]+-[a-z0-9]+$/);
    });
    expect(library.channelScale.length).toBe(FEATURE_SIZE);
    expect(Array.from(library.channelScale).every((v) => v > 0)).toBe(true);
    expect(thresholds.joint.length).toBe(JOINT_COUNT);
    expect(Array.from(thresholds.joint).every((v) => v > 0 && Number.isFinite(v))).toBe(true);
    expect(card.quick).toBe(false);
  });

  it('rejects windows of the wrong size', async () => {
    await expect(models.reliability.score(new Float32Array(10), 1)).rejects.toThrow(RangeError);
    await expect(models.selector.probabilities(new Float32Array(FEATURE_SIZE + 1))).rejects.toThrow(RangeError);
  });
});

describe('bad model files', () => {
  const cardText = readFileSync(join(REPO_MODELS_DIR, 'model-card.json'), 'utf8');

  it('a card with another joint order or a broken library table is refused with the field named', () => {
    const card = JSON.parse(cardText) as { jointNames: string[]; library: { segments: { offset: number }[] } };
    const swapped = structuredClone(card);
    [swapped.jointNames[0], swapped.jointNames[1]] = [swapped.jointNames[1]!, swapped.jointNames[0]!];
    expect(() => parseModelCard(JSON.stringify(swapped))).toThrow(/jointNames/);
    const gap = structuredClone(card);
    gap.library.segments[1]!.offset += 1;
    expect(() => parseModelCard(JSON.stringify(gap))).toThrow(DecorumError);
    expect(() => parseModelCard('{nope')).toThrow(/not JSON/);
  });

  it('names what each contact-scored joint means (the explanation\'s "hand at the face", "legs crossed")', () => {
    const card = JSON.parse(cardText) as { proximity: { scoredWith: string[]; kinds?: string[] } };
    const hints = contactHintsOf(card as unknown as Record<string, unknown>);
    expect(hints).toHaveLength(JOINT_COUNT);
    expect(hints[J.HandTipLeft]).toBe('face');
    expect(hints[J.HandTipRight]).toBe('face');
    expect(hints.filter((k) => k !== null)).toHaveLength(card.proximity.scoredWith.length);
    // A card from before the kinds: its channels were the face ones.
    expect(contactHintsOf({ proximity: { scoredWith: ['HandTipLeft', 'HandTipRight'] } })[J.HandTipRight]).toBe('face');
    const six = contactHintsOf({
      proximity: {
        scoredWith: ['HandTipLeft', 'HandTipRight', 'ThumbLeft', 'ThumbRight', 'FootLeft', 'FootRight'],
        kinds: ['face', 'face', 'rest', 'rest', 'legs', 'legs'],
      },
    });
    expect([six[J.ThumbLeft], six[J.FootRight], six[J.ElbowLeft]]).toEqual(['rest', 'legs', null]);
    // Unknown names and kinds, or no list at all: no hint, no error.
    const odd = contactHintsOf({
      proximity: { scoredWith: ['HandTipRight', 'Nose', 7], kinds: ['face', 'face', 'face'] },
    });
    expect(odd.filter((k) => k !== null)).toEqual(['face']);
    expect(
      contactHintsOf({ proximity: { scoredWith: ['HandTipRight'], kinds: ['toes'] } }).every((k) => k === null),
    ).toBe(true);
    expect(contactHintsOf({}).every((k) => k === null)).toBe(true);
    expect(contactHintsOf({ proximity: { scoredWith: 'HandTipRight' } }).every((k) => k === null)).toBe(true);
  });

  it('reads the score hold with the thresholds: a whole number of frames, 1 when an older card has none', () => {
    const card = JSON.parse(cardText) as { thresholds: { holdFrames?: unknown } };
    expect(parseModelCard(cardText).thresholds.holdFrames).toBe(card.thresholds.holdFrames);
    const old = structuredClone(card);
    delete old.thresholds.holdFrames;
    expect(parseModelCard(JSON.stringify(old)).thresholds.holdFrames).toBe(1);
    for (const bad of [0, 2.5, -3, 'ten', 1000]) {
      const c = structuredClone(card);
      c.thresholds.holdFrames = bad;
      expect(() => parseModelCard(JSON.stringify(c)), String(bad)).toThrow(/thresholds\.holdFrames/);
    }
  });

  it('reads the lookahead with the thresholds: a whole number of frames, 0 when an older card has none', () => {
    const card = JSON.parse(cardText) as { thresholds: { lookaheadFrames?: unknown } };
    expect(parseModelCard(cardText).thresholds.lookaheadFrames).toBe(card.thresholds.lookaheadFrames ?? 0);
    const old = structuredClone(card);
    delete old.thresholds.lookaheadFrames;
    expect(parseModelCard(JSON.stringify(old)).thresholds.lookaheadFrames).toBe(0);
    for (const bad of [-1, 2.5, 'ten', 1000, null]) {
      const c = structuredClone(card);
      c.thresholds.lookaheadFrames = bad;
      expect(() => parseModelCard(JSON.stringify(c)), String(bad)).toThrow(/thresholds\.lookaheadFrames/);
    }
  });

  it('a model file that does not match the card hash is refused', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'decorum-models-'));
    for (const f of ['model-card.json', 'reliability.onnx', 'selector.onnx', 'library.bin'])
      copyFileSync(join(REPO_MODELS_DIR, f), join(dir, f));
    const lib = readFileSync(join(dir, 'library.bin'));
    lib[10] = lib[10]! ^ 0xff;
    writeFileSync(join(dir, 'library.bin'), lib);
    await expect(loadModels(fsModelSource(dir))).rejects.toThrow(/library\.bin.*sha256/);
    expect(existsSync(join(dir, 'library.bin'))).toBe(true);
  });
});
