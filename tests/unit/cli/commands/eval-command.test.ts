import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { JOINT_COUNT, JOINT_NAMES } from '../../../../src/core/skeleton/joints.js';
import { labelsToCsv } from '../../../../src/labels/csv.js';
import { labelsToEaf } from '../../../../src/labels/eaf.js';
import { serializeLabelFile, type LabelFile } from '../../../../src/labels/label-file.js';

/** The real CLI (tsx src/cli/decorum.ts) as a user runs it, on a real Kinect recording (156 frames). */
const root = new URL('../../../..', import.meta.url).pathname;
const SAMPLE = 'public/samples/labanotation/Ges01_wavehand.csv';
const MODELS = join(root, 'models');

function cli(...args: string[]): { code: number; out: string; err: string } {
  const r = spawnSync('npx', ['tsx', 'src/cli/decorum.ts', ...args], {
    cwd: root,
    encoding: 'utf8',
    maxBuffer: 64 * 1024 * 1024,
  });
  return { code: r.status ?? -1, out: r.stdout, err: r.stderr };
}

const dir = mkdtempSync(join(tmpdir(), 'decorum-eval-'));
const LABELS: LabelFile = {
  version: 1,
  frameCount: 156,
  fps: 30,
  segments: [
    { start: 40, end: 90, label: 'inappropriate', parts: ['right_arm'], annotator: 'kim' },
    { start: 120, end: 130, label: 'inappropriate', annotator: 'lee' },
  ],
};
const labelsPath = join(dir, 'labels.json');
writeFileSync(labelsPath, serializeLabelFile(LABELS));

describe('decorum eval: bad input', () => {
  it('exits 2 with one line naming the problem', () => {
    const cases: [string[], RegExp][] = [
      [[SAMPLE], /--labels <labels\.json> is required/],
      [[SAMPLE, '--labels', labelsPath, '--method', 'both'], /--method must be one of proposed, baseline/],
      [[SAMPLE, '--labels', join(dir, 'missing.json')], /missing\.json: cannot read the labels \(ENOENT\)/],
      [[SAMPLE, '--labels', labelsPath, '--threshold', '-1'], /--threshold must be > 0/],
      [
        [SAMPLE, '--labels', labelsPath, '--lookahead', 'ten'],
        /--lookahead must be a whole number of frames, got "ten"/,
      ],
    ];
    const bad = join(dir, 'bad.json');
    writeFileSync(
      bad,
      '{"version":1,"frameCount":156,"fps":30,"segments":[{"start":5,"end":2,"label":"inappropriate"}]}',
    );
    cases.push([[SAMPLE, '--labels', bad], /bad\.json, field "segments\[0\]\.end"/]);
    const other = join(dir, 'other.json');
    writeFileSync(other, serializeLabelFile({ ...LABELS, frameCount: 200 }));
    cases.push([
      [SAMPLE, '--labels', other],
      /other\.json, field "frameCount": the labels are for 200 frames but the recording has 156/,
    ]);
    for (const [args, re] of cases) {
      const r = cli('eval', ...args);
      expect(r.code, r.err).toBe(2);
      expect(r.err.trim().split('\n')).toHaveLength(1);
      expect(r.err).toMatch(/^decorum eval: /);
      expect(r.err).toMatch(re);
    }
  }, 120_000);
});

// The committed models are always there: missing ones fail, never skip.
describe('decorum eval: against the committed models', () => {
  it('counts exactly what the per-frame scores of `decorum score` give, and writes the ROC', () => {
    const rocPath = join(dir, 'roc.csv');
    const r = cli('eval', SAMPLE, '--labels', labelsPath, '--roc', rocPath);
    expect(r.code, r.err).toBe(0);
    const ev = JSON.parse(r.out) as Record<string, number | null>;
    const sc = JSON.parse(cli('score', SAMPLE, '--no-pose').out) as {
      thresholds: { proposed: Record<string, number> };
      frames: { present: boolean; scores: number[] | null }[];
    };
    // By hand: frame score = max_j score_j / threshold_j, flagged at >= 1; labelled 40-89 and 120-129.
    const thr = JOINT_NAMES.map((n) => sc.thresholds.proposed[n]!);
    const c = { tp: 0, fp: 0, tn: 0, fn: 0 };
    let skipped = 0;
    sc.frames.forEach((f, i) => {
      if (!f.present || !f.scores) {
        skipped++;
        return;
      }
      let m = -Infinity;
      for (let j = 0; j < JOINT_COUNT; j++) m = Math.max(m, Math.fround(f.scores[j]!) / Math.fround(thr[j]!));
      const bad = (i >= 40 && i < 90) || (i >= 120 && i < 130);
      const flagged = m >= 1;
      if (bad && flagged) c.tp++;
      else if (flagged) c.fp++;
      else if (bad) c.fn++;
      else c.tn++;
    });
    // `score` rounds scores to 1e-5: allow a frame or two right at the threshold to differ.
    for (const k of ['tp', 'fp', 'tn', 'fn'] as const)
      expect(Math.abs((ev[k] as number) - c[k])).toBeLessThanOrEqual(2);
    expect(ev.frames).toBe(156 - skipped);
    expect(ev.skipped).toBe(skipped);
    expect(ev.threshold).toBe(1);
    expect(ev.recall).toBeCloseTo((ev.tp as number) / ((ev.tp as number) + (ev.fn as number)), 12);
    const roc = readFileSync(rocPath, 'utf8').trim().split('\n');
    expect(roc[0]).toBe('threshold,fpr,tpr,precision,tp,fp,tn,fn');
    expect(roc[1]).toMatch(/^inf,0,0,/);
    expect(roc.at(-1)).toMatch(/,1,1,/);
  }, 180_000);

  it('gives the same numbers from JSON, CSV and .eaf labels, and narrows to one annotator', () => {
    const csv = join(dir, 'labels.csv');
    const eaf = join(dir, 'labels.eaf');
    writeFileSync(csv, labelsToCsv(LABELS));
    writeFileSync(eaf, labelsToEaf(LABELS));
    const outs = [labelsPath, csv, eaf].map((p) =>
      JSON.parse(cli('eval', SAMPLE, '--labels', p, '--method', 'baseline').out),
    );
    expect(outs[1]).toEqual(outs[0]);
    expect(outs[2]).toEqual(outs[0]);
    expect(outs[0].method).toBe('baseline');
    const kim = JSON.parse(cli('eval', SAMPLE, '--labels', labelsPath, '--annotator', 'kim').out);
    expect(kim.tp + kim.fn).toBe(50);
  }, 180_000);

  it("scores with less lookahead on request (never higher: a narrower window of the same scores), and refuses more than the model's", () => {
    const card = JSON.parse(readFileSync(join(MODELS, 'model-card.json'), 'utf8')) as {
      thresholds: { lookaheadFrames?: number };
    };
    const calibrated = card.thresholds.lookaheadFrames ?? 0;
    type Out = { frames: { scores: number[] | null }[] };
    const full = JSON.parse(cli('score', SAMPLE, '--no-pose').out) as Out;
    const causal = JSON.parse(cli('score', SAMPLE, '--no-pose', '--lookahead', '0').out) as Out;
    let lower = 0;
    full.frames.forEach((f, i) => {
      const c = causal.frames[i]!;
      if (!f.scores) return expect(c.scores).toBeNull();
      f.scores.forEach((v, j) => {
        expect(c.scores![j]!, `frame ${i} joint ${j}`).toBeLessThanOrEqual(v);
        if (c.scores![j]! < v) lower++;
      });
    });
    if (calibrated > 0) expect(lower).toBeGreaterThan(0);
    const r = cli('eval', SAMPLE, '--labels', labelsPath, '--lookahead', String(calibrated + 1));
    expect(r.code).toBe(2);
    expect(r.err).toMatch(new RegExp(`field "lookahead": must be a whole number of frames from 0 to ${calibrated}`));
  }, 180_000);
});
