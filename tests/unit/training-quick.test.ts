import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { FEATURE_SIZE, JOINT_COUNT } from '../../src/core/skeleton/joints.js';
import { loadModels } from '../../src/models/load.js';
import { fsModelSource } from '../../src/models/node/fs-source.js';

const root = new URL('../../', import.meta.url).pathname;
const hasVenv = existsSync(join(root, '.venv/bin/python'));
if (!hasVenv) console.warn('training-quick: SKIPPED, no .venv (run `npm test`, which creates it from models/requirements.txt)');

describe.skipIf(!hasVenv)('npm run train -- --quick', () => {
  it('exports data, trains, exports ONNX, evaluates and writes a card, end to end', async () => {
    const work = mkdtempSync(join(tmpdir(), 'decorum-quick-'));
    const out = join(work, 'models');
    const r = spawnSync('node', ['scripts/train.mjs', '--quick', '--out', out, '--data', join(work, 'data')], { cwd: root, encoding: 'utf8' });
    expect(r.status, r.stdout + r.stderr).toBe(0);
    for (const f of ['reliability.onnx', 'selector.onnx', 'library.bin', 'model-card.json', 'MODEL_CARD.md', 'parity/reliability.json']) {
      expect(existsSync(join(out, f)), f).toBe(true);
    }
    const models = await loadModels(fsModelSource(out));
    expect(models.card.quick).toBe(true);
    const ref = JSON.parse(readFileSync(join(out, 'parity/reliability.json'), 'utf8')) as { shape: number[]; windows: number[]; scores: number[] };
    const scores = await models.reliability.score(Float32Array.from(ref.windows), ref.shape[0]!);
    expect(scores.length).toBe(ref.shape[0]! * JOINT_COUNT);
    scores.forEach((v, i) => expect(Math.abs(v - ref.scores[i]!)).toBeLessThan(1e-4));
    const p = await models.selector.probabilities(new Float32Array(models.selector.window * FEATURE_SIZE));
    expect(p.length).toBe(models.library.segments.length);
    const ev = models.card.evaluation as { rows: unknown[]; real: { frames: number }[] };
    expect(ev.real[0]!.frames).toBeGreaterThan(0);
    expect(readFileSync(join(out, 'MODEL_CARD.md'), 'utf8')).toContain('--quick model');
  }, 300_000);
});
