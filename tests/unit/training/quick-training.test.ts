import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { FEATURE_SIZE, J, JOINT_COUNT, PART_JOINTS } from '../../../src/core/skeleton/joints.js';
import { mannWhitneyAuc } from '../../../src/eval/roc.js';
import { readRecordingFile } from '../../../src/io/node/read-recording-file.js';
import { parseLabelFile } from '../../../src/labels/label-file.js';
import { loadModels } from '../../../src/models/load.js';
import { fsModelSource } from '../../../src/models/node/fs-source.js';
import type { Models } from '../../../src/models/model-types.js';
import { scoreRecording } from '../../../src/pipeline/index.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';

const root = new URL('../../../', import.meta.url).pathname;
/** A committed generated sample: a left-hand nose scratch at frames 70-206 and 489-570, idle around them. */
const SCRATCH = join(root, 'public/samples/generated/nose-scratch-left');

interface Trained {
  out: string;
  log: string;
  models: Models;
}
let trained: Trained;

// No .venv is a failure, not a skip: `npm test` creates it (models/requirements.txt), and train.mjs says how.
beforeAll(async () => {
  const work = mkdtempSync(join(tmpdir(), 'decorum-quick-'));
  const out = join(work, 'models');
  const r = spawnSync('node', ['scripts/train.mjs', '--quick', '--out', out, '--data', join(work, 'data')], {
    cwd: root,
    encoding: 'utf8',
  });
  expect(r.status, r.stdout + r.stderr).toBe(0);
  trained = { out, log: r.stdout + r.stderr, models: await loadModels(fsModelSource(out)) };
}, 300_000);

describe('npm run train -- --quick', () => {
  it('exports data, trains, exports ONNX, evaluates and writes a card, end to end', async () => {
    const { out, models } = trained;
    for (const f of [
      'reliability.onnx',
      'selector.onnx',
      'library.bin',
      'model-card.json',
      'MODEL_CARD.md',
      'parity/reliability.json',
    ]) {
      expect(existsSync(join(out, f)), f).toBe(true);
    }
    expect(models.card.quick).toBe(true);
    const ref = JSON.parse(readFileSync(join(out, 'parity/reliability.json'), 'utf8')) as {
      shape: number[];
      windows: number[];
      scores: number[];
    };
    const scores = await models.reliability.score(Float32Array.from(ref.windows), ref.shape[0]!);
    expect(scores.length).toBe(ref.shape[0]! * JOINT_COUNT);
    scores.forEach((v, i) => expect(Math.abs(v - ref.scores[i]!)).toBeLessThan(1e-4));
    const p = await models.selector.probabilities(new Float32Array(models.selector.window * FEATURE_SIZE));
    expect(p.length).toBe(models.library.segments.length);
    const ev = models.card.evaluation as { rows: unknown[]; real: { frames: number }[] };
    expect(ev.real[0]!.frames).toBeGreaterThan(0);
    expect(readFileSync(join(out, 'MODEL_CARD.md'), 'utf8')).toContain('--quick model');
  });

  it('learned: the losses the card records (and the log printed) fell while it trained', () => {
    // The card as written (the parsed card keeps only what the app reads).
    const card = JSON.parse(readFileSync(join(trained.out, 'model-card.json'), 'utf8')) as {
      reliability: {
        training: {
          steps: number;
          best_val_loss: number;
          history: { step: number; train_loss: number; val_loss: number }[];
        };
      };
      selector: { training: { steps: number; history: { step: number; train_loss: number }[] } };
    };
    const ae = card.reliability.training;
    const h = ae.history;
    expect(h.length, 'the autoencoder was evaluated at least twice').toBeGreaterThanOrEqual(2);
    expect(h.at(-1)!.step).toBe(ae.steps);
    // The printed log is the card's history: "ae step 30/60 train 0.1234 val 0.5678".
    const printed = [...trained.log.matchAll(/ae step (\d+)\/\d+ train ([\d.]+) val ([\d.]+)/g)].map((m) => [
      Number(m[1]),
      Number(m[2]),
      Number(m[3]),
    ]);
    expect(printed).toEqual(h.map((e) => [e.step, Number(e.train_loss.toFixed(4)), Number(e.val_loss.toFixed(4))]));
    // The autoencoder's training and validation losses fell from the first evaluation to the last (the
    // kept model is the best on validation), and so did the selector's training loss.
    expect(h.at(-1)!.val_loss).toBeLessThan(h[0]!.val_loss);
    expect(h.at(-1)!.train_loss).toBeLessThan(h[0]!.train_loss);
    expect(ae.best_val_loss).toBe(Math.min(...h.map((e) => e.val_loss)));
    const sel = card.selector.training.history;
    expect(sel.length).toBeGreaterThanOrEqual(2);
    expect(sel.at(-1)!.step).toBe(card.selector.training.steps);
    expect(sel.at(-1)!.train_loss).toBeLessThan(sel[0]!.train_loss);
  });

  it('learned: its scores separate a nose scratch from the idle frames around it', async () => {
    const { models } = trained;
    const rec = await readRecordingFile(`${SCRATCH}.json`);
    const labels = parseLabelFile(readFileSync(`${SCRATCH}.labels.json`, 'utf8'));
    const { frames } = await scoreRecording(rec, models, DEFAULT_SETTINGS);
    // The left arm's score per frame: its joints' highest score over the model's thresholds.
    const arm = PART_JOINTS.left_arm;
    const thr = models.thresholds.joint;
    const armScore = frames.map((f) => Math.max(...arm.map((j) => f.scores[j]! / thr[j]!)));
    // Scratch: the middle half of each labelled scratch (the hand at the face); idle: frames a second or
    // more from any label.
    const scratch: number[] = [];
    const idle: number[] = [];
    const segs = labels.segments.filter((g) => g.parts?.includes('left_arm'));
    expect(segs.length).toBe(2);
    for (let i = 30; i < frames.length; i++) {
      if (!frames[i]!.present) continue;
      if (segs.some((g) => i >= g.start + (g.end - g.start) / 4 && i < g.end - (g.end - g.start) / 4)) scratch.push(i);
      else if (segs.every((g) => i < g.start - 30 || i >= g.end + 30)) idle.push(i);
    }
    expect(scratch.length).toBeGreaterThan(80);
    expect(idle.length).toBeGreaterThan(150);
    const median = (xs: number[]): number => [...xs].sort((a, b) => a - b)[xs.length >> 1]!;
    const separation = (score: (i: number) => number): { scratch: number; idle: number; auc: number } => {
      const both = [...scratch, ...idle];
      const truth = both.map((i) => (scratch.includes(i) ? 1 : 0));
      return {
        scratch: median(scratch.map(score)),
        idle: median(idle.map(score)),
        auc: mannWhitneyAuc(both.map(score), truth)!,
      };
    };
    // The arm as a part, and its elbow alone: a joint scored by reconstruction only (no contact channel).
    const part = separation((i) => armScore[i]!);
    const elbow = separation((i) => frames[i]!.scores[J.ElbowLeft]! / thr[J.ElbowLeft]!);
    for (const [name, v] of [
      ['left arm', part],
      ['left elbow', elbow],
    ] as const) {
      expect(v.auc, name).toBeGreaterThan(0.9);
      expect(v.scratch, name).toBeGreaterThan(3 * v.idle);
    }
    // And with its calibrated thresholds the pipeline flags the scratching arm, and not the idle one.
    const flaggedShare = (is: number[]): number =>
      is.filter((i) => frames[i]!.flaggedParts.includes('left_arm')).length / is.length;
    expect(flaggedShare(scratch)).toBeGreaterThan(0.8);
    expect(flaggedShare(idle)).toBeLessThan(0.1);
  });
});
