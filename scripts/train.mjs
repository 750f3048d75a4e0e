#!/usr/bin/env node
// `npm run train`: the models end to end with fixed seeds -> models/ (the committed files).
//   1. export the training data (TypeScript: generator + real recordings -> encodePose -> float32 files)
//   2. train both networks in PyTorch, export ONNX (opset 17), the segment library and parity references
//   3. evaluate on the held-out test split with onnxruntime-web, write the evaluation into
//      model-card.json and render MODEL_CARD.md
// `npm run train -- --quick` trains a tiny model the same way into a temporary folder (never over the
// committed models) for CI. `--out DIR` and `--data DIR` choose the folders.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

const root = new URL('..', import.meta.url).pathname;
const args = process.argv.slice(2);
const quick = args.includes('--quick');
const opt = (name) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : undefined;
};
const work = quick ? mkdtempSync(join(tmpdir(), 'decorum-train-')) : null;
const out = resolve(opt('--out') ?? (quick ? join(work, 'models') : join(root, 'models')));
const data = resolve(opt('--data') ?? (quick ? join(work, 'data') : join(root, 'models/build/data')));
const python = join(root, '.venv/bin/python');
if (!existsSync(python)) {
  console.error(
    'No Python training environment: create it with\n  python3 -m venv .venv && .venv/bin/pip install -r models/requirements.txt',
  );
  process.exit(1);
}
const tsx = join(root, 'node_modules/.bin/tsx');
const flag = quick ? ['--quick'] : [];

function step(name, cmd, argv) {
  const t0 = process.hrtime.bigint();
  console.log(`\n== ${name}: ${cmd} ${argv.join(' ')}`);
  const r = spawnSync(cmd, argv, { stdio: 'inherit', cwd: root });
  const s = Number(process.hrtime.bigint() - t0) / 1e9;
  if (r.status !== 0) {
    console.error(`train: step "${name}" failed (exit ${r.status ?? r.signal})`);
    process.exit(1);
  }
  console.log(`== ${name} done in ${s.toFixed(1)} s`);
}

step('export data', tsx, ['src/training/node/export-dataset.ts', '--out', data, ...flag]);
step('train', python, ['models/train/train.py', '--data', data, '--out', out, ...flag]);
step('evaluate', tsx, ['src/training/node/evaluate-models.ts', '--models', out, '--data', data, ...flag]);
console.log(`\ntrain: models in ${out}`);
