import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { JOINT_NAMES } from '../../../../src/core/skeleton/joints.js';
import { serializeLabelFile } from '../../../../src/labels/label-file.js';

/** `decorum calibrate` as a user runs it, on a real Kinect recording, with the committed models. */
const root = new URL('../../../..', import.meta.url).pathname;
const SAMPLE = 'public/samples/labanotation/Ges03_drawlines.csv';

function cli(...args: string[]): { code: number; out: string; err: string } {
  const r = spawnSync('npx', ['tsx', 'src/cli/decorum.ts', ...args], {
    cwd: root,
    encoding: 'utf8',
    maxBuffer: 64 * 1024 * 1024,
  });
  return { code: r.status ?? -1, out: r.stdout, err: r.stderr };
}

const dir = mkdtempSync(join(tmpdir(), 'decorum-calibrate-'));
// A strict start (every threshold x0.1), so this take has many frames over threshold to calibrate away.
const strict = join(dir, 'strict.json');
writeFileSync(strict, JSON.stringify({ thresholdScale: 0.1, minDwellFrames: 4 }));

interface ScoreOut {
  thresholds: { proposed: Record<string, number> };
  frames: { present: boolean; scores: number[] | null }[];
}
const overShare = (o: ScoreOut): number => {
  const thr = JOINT_NAMES.map((n) => o.thresholds.proposed[n]!);
  const present = o.frames.filter((f) => f.present && f.scores);
  return present.filter((f) => f.scores!.some((v, j) => v >= thr[j]!)).length / present.length;
};

// The committed models are always there: missing ones fail, never skip.
describe('decorum calibrate', () => {
  it('writes settings in which the take is at most --rate flagged, keeping the rest of the settings', () => {
    const out = join(dir, 'me.json');
    const r = cli('calibrate', SAMPLE, '--settings', strict, '--rate', '0.05', '-o', out);
    expect(r.code, r.err).toBe(0);
    const m =
      /^calibrated on (\d+) frames: ([\d.]+)% flagged with the model's thresholds, ([\d.]+)% after; raised (.+); wrote /.exec(
        r.err,
      );
    expect(m, r.err).not.toBeNull();
    const s = JSON.parse(readFileSync(out, 'utf8')) as {
      thresholds: number[];
      thresholdScale: number;
      minDwellFrames: number;
    };
    expect(s.thresholds).toHaveLength(25);
    expect(s.thresholdScale).toBe(0.1);
    expect(s.minDwellFrames).toBe(4);

    const before = JSON.parse(cli('score', SAMPLE, '--settings', strict, '--no-pose').out) as ScoreOut;
    const after = JSON.parse(cli('score', SAMPLE, '--settings', out, '--no-pose').out) as ScoreOut;
    // The summary's numbers are the take's: its tracked frames, the share over threshold before and after.
    expect(Number(m![1])).toBe(before.frames.filter((f) => f.present && f.scores).length);
    expect(m![2]).toBe((overShare(before) * 100).toFixed(1));
    expect(m![3]).toBe((overShare(after) * 100).toFixed(1));
    expect(overShare(before)).toBeGreaterThan(0.05);
    expect(overShare(after)).toBeLessThanOrEqual(0.05);
    // Raised: exactly the joints the summary names, each by the factor it prints; every other joint keeps
    // the threshold it had (thresholdScale stays on top: the file holds threshold / 0.1).
    const raised = new Map(
      m![4]!.split(', ').map((x) => {
        const [name, factor] = x.split(' x');
        return [name!, Number(factor)] as const;
      }),
    );
    expect(raised.size).toBeGreaterThan(0);
    for (const [j, n] of JOINT_NAMES.entries()) {
      const was = before.thresholds.proposed[n]!;
      const now = after.thresholds.proposed[n]!;
      expect(Math.abs(s.thresholds[j]! * 0.1 - now) / now, n).toBeLessThan(1e-6);
      const factor = raised.get(n);
      if (factor === undefined) expect(Math.abs(now - was) / was, `${n} not raised`).toBeLessThan(1e-6);
      else {
        expect(factor, n).toBeGreaterThan(1);
        expect(Math.abs(now / was - factor), `${n} raised x${factor}`).toBeLessThanOrEqual(0.005 + 1e-9);
      }
    }
  });

  it('keeps the thresholds as they were when the take already passes (nothing raised)', () => {
    const out = join(dir, 'as-is.json');
    const r = cli('calibrate', SAMPLE, '-o', out);
    expect(r.code, r.err).toBe(0);
    const score = JSON.parse(cli('score', SAMPLE, '--no-pose').out) as ScoreOut;
    const share = (overShare(score) * 100).toFixed(1);
    expect(Number(share)).toBeLessThanOrEqual(2);
    const frames = score.frames.filter((f) => f.present && f.scores).length;
    expect(r.err.trim()).toBe(
      `calibrated on ${frames} frames: ${share}% flagged with the model's thresholds, ${share}% after; no threshold needed raising; wrote ${out}`,
    );
    // The model's own thresholds, bit for bit (the defaults' thresholdScale is 1).
    const card = JSON.parse(readFileSync(join(root, 'models', 'model-card.json'), 'utf8')) as {
      thresholds: { joint: number[] };
    };
    const s = JSON.parse(readFileSync(out, 'utf8')) as { thresholds: number[]; thresholdScale: number };
    expect(s.thresholdScale).toBe(1);
    expect(s.thresholds).toEqual(Array.from(Float32Array.from(card.thresholds.joint)));
  });

  it('leaves labelled frames out, and refuses a take that is too short or bad usage', () => {
    const labels = join(dir, 'labels.json');
    // Everything but the first 100 frames labelled inappropriate: too little appropriate motion is left.
    writeFileSync(
      labels,
      serializeLabelFile({
        version: 1,
        frameCount: 218,
        fps: 30,
        segments: [{ start: 100, end: 218, label: 'inappropriate' }],
      }),
    );
    const short = cli('calibrate', SAMPLE, '--labels', labels);
    expect(short.code).toBe(2);
    expect(short.err).toMatch(
      /^decorum calibrate: public\/samples\/labanotation\/Ges03_drawlines\.csv: calibration needs at least 150 tracked appropriate frames \(5 s\), got 100$/m,
    );
    expect(short.err.trim().split('\n')).toHaveLength(1);

    const exists = join(dir, 'exists.json');
    writeFileSync(exists, '{}');
    expect(cli('calibrate', SAMPLE, '-o', exists).err).toMatch(/exists \(use --force/);
    expect(cli('calibrate', SAMPLE, '--rate', '1.5').err).toMatch(/--rate must be in \[0, 1\)/);
    expect(cli('calibrate').err).toMatch(/exactly one recording/);
    expect(cli('calibrate', join(dir, 'missing.csv')).code).toBe(2);
  });
});
