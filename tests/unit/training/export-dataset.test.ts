import { createHash } from 'node:crypto';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { encodePose } from '../../../src/core/features/pose-features.js';
import { FEATURE_SIZE, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { loadItem, mirrorResult, planDataset } from '../../../src/training/dataset-plan.js';
import { generate } from '../../../src/synth/generate.js';
import { liftHips } from '../../../src/training/skeleton-variety.js';
import { J } from '../../../src/core/skeleton/joints.js';
import { exportDataset } from '../../../src/training/node/export-dataset.js';
import { readLabanotation } from '../../../src/training/node/labanotation-files.js';
import { recordingFeatures } from '../../../src/training/recording-features.js';

describe('recordingFeatures', () => {
  it('encodes tracked frames with encodePose and holds the last tracked pose through gaps', () => {
    const rec = readLabanotation('Ges01_wavehand.csv');
    for (const f of [0, 1, 2, 50, 51, 52, rec.frameCount - 1]) rec.present[f] = 0;
    const rows = recordingFeatures(rec);
    const expected = new Float64Array(FEATURE_SIZE);
    const row = (f: number): Float32Array => rows.features.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE);
    encodePose(rec.positions.subarray(10 * JOINT_COUNT * 3, 11 * JOINT_COUNT * 3), expected);
    expect(Array.from(row(10))).toEqual(Array.from(Float32Array.from(expected)));
    expect(Array.from(row(0))).toEqual(Array.from(row(3))); // before any: the first tracked pose
    expect(Array.from(row(51))).toEqual(Array.from(row(49)));
    expect(Array.from(row(rec.frameCount - 1))).toEqual(Array.from(row(rec.frameCount - 2)));
    expect(rows.tracked[51]).toBe(0);
    expect(rows.tracked[53]).toBe(1);
  });
});

describe('exportDataset', () => {
  it('writes float32 files whose shapes and sha256 match the manifest, recordings back to back', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'decorum-export-'));
    const m = await exportDataset(dir, { quick: true });
    for (const split of Object.values(m.splits)) {
      for (const entry of [split.features, split.parts, split.tracked, split.clean, split.activity]) {
        const bytes = readFileSync(join(dir, entry.file));
        expect(bytes.length).toBe(entry.shape.reduce((a, b) => a * b, 1) * 4);
        expect(createHash('sha256').update(bytes).digest('hex')).toBe(entry.sha256);
      }
      let at = 0;
      for (const r of split.recordings) {
        expect(r.start).toBe(at);
        at += r.frames;
      }
      expect(at).toBe(split.frames);
    }
    const manifest = JSON.parse(readFileSync(join(dir, 'manifest.json'), 'utf8')) as typeof m;
    expect(manifest.splits.test.features.sha256).toBe(m.splits.test.features.sha256);
    // Python builds the contact scoring and the card from these, not from a copy of its own.
    expect(manifest.contact.channels).toBe(m.splits.test.proximity.shape[1]);
    expect(manifest.contact.scoredWith).toEqual([
      'HandTipLeft',
      'HandTipRight',
      'ThumbLeft',
      'ThumbRight',
      'FootLeft',
      'FootRight',
    ]);
    expect(manifest.contact.kinds).toEqual(['face', 'face', 'rest', 'rest', 'legs', 'legs']);
    expect(manifest.contact.description).toContain('contact-channels.ts');
  });

  it('keeps every seed and every real recording in one split only', () => {
    for (const quick of [false, true]) {
      const plan = planDataset(quick);
      const owner = new Map<string, string>();
      for (const item of plan) {
        const keys = item.source === 'labanotation' ? [`file:${item.file}`] : [`seed:${item.seed}`];
        for (const k of keys) {
          expect(owner.get(k) ?? item.split, k).toBe(item.split);
          owner.set(k, item.split);
        }
      }
      expect(new Set(plan.map((i) => i.split))).toEqual(new Set(['train', 'validation', 'test']));
    }
  });
});

describe('training variety', () => {
  it('a mirror image swaps sides: the left hand goes where the right hand was, labels follow, twice is the original', () => {
    const r = generate({ scenario: 'nose-scratch', seconds: 10, seed: 7, hand: 'right', view: 'sensor' });
    const m = mirrorResult(r);
    const f = 100;
    const at = (p: Float32Array, j: number) =>
      Array.from(p.subarray((f * JOINT_COUNT + j) * 3, (f * JOINT_COUNT + j) * 3 + 3));
    const [x, y, z] = at(r.recording.positions, J.HandRight);
    expect(at(m.recording.positions, J.HandLeft)).toEqual([-x!, y, z]);
    expect(r.labels.segments.every((s) => s.parts?.includes('right_arm'))).toBe(true);
    expect(m.labels.segments.every((s) => s.parts?.includes('left_arm') && !s.parts.includes('right_arm'))).toBe(true);
    expect(Array.from(mirrorResult(m).recording.positions)).toEqual(Array.from(r.recording.positions));
  });

  it('lifting the hips moves only the hip joints, by the share asked of their drop below SpineBase', () => {
    const { recording: rec } = generate({ scenario: 'idle', seconds: 2, seed: 3, noise: false });
    const lifted = liftHips(rec.positions, rec.frameCount, 1);
    const y = (p: Float32Array, j: number) => p[(10 * JOINT_COUNT + j) * 3 + 1]!;
    expect(Math.abs(y(lifted, J.HipLeft) - y(lifted, J.SpineBase))).toBeLessThan(0.02);
    expect(y(rec.positions, J.SpineBase) - y(rec.positions, J.HipLeft)).toBeGreaterThan(0.03);
    for (const j of [J.SpineBase, J.KneeLeft, J.HandRight]) expect(y(lifted, j)).toBe(y(rec.positions, j));
  });

  it('every planned item loads deterministically (same seed, same features)', async () => {
    const item = planDataset(true).find((i) => i.mirror && i.source === 'synth')!;
    const a = await loadItem(item, readLabanotation);
    const b = await loadItem(item, readLabanotation);
    expect(Array.from(a.rows.features.subarray(0, 750))).toEqual(Array.from(b.rows.features.subarray(0, 750)));
    expect(a.parts.length).toBe(a.rows.frames * 6);
  });
});
