#!/usr/bin/env node
// `npm test`: every test Decorum has, on a fresh machine. Installs what it can (Chromium and ffmpeg from
// apt when run as root, the Python training venv from PyPI) and says clearly what is missing otherwise.
// Ends with one line "Decorum: N passed, N failed".
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';

const root = new URL('..', import.meta.url).pathname;
const outDir = join(root, 'test-results');
rmSync(outDir, { recursive: true, force: true });
mkdirSync(outDir, { recursive: true });

function run(cmd, args, opts = {}) {
  console.log(`\n$ ${cmd} ${args.join(' ')}`);
  const r = spawnSync(cmd, args, { stdio: 'inherit', cwd: root, ...opts });
  return r.status ?? 1;
}

function ensureSystemPackages() {
  const missing = [];
  if (!existsSync('/usr/bin/chromium')) missing.push('chromium');
  if (!existsSync('/usr/bin/ffmpeg')) missing.push('ffmpeg');
  if (!missing.length) return;
  const isRoot = process.getuid?.() === 0;
  if (isRoot && existsSync('/usr/bin/apt-get')) {
    console.log(`Installing ${missing.join(', ')} from apt (browser tests need them) ...`);
    run('apt-get', ['update', '-qq']);
    if (run('apt-get', ['install', '-y', '-qq', ...missing]) === 0) return;
  }
  console.error(
    `\nDecorum's browser tests need Debian's ${missing.join(' and ')}.\n` +
      `Install with:  sudo apt-get install -y ${missing.join(' ')}\n`,
  );
  process.exit(1);
}

function ensurePython() {
  const py = join(root, '.venv/bin/python');
  const ok = existsSync(py) && spawnSync(py, ['-c', 'import torch, onnx, numpy'], { stdio: 'ignore' }).status === 0;
  if (ok) return;
  console.log('Creating the Python training environment in .venv (models/requirements.txt) ...');
  if (run('python3', ['-m', 'venv', join(root, '.venv')]) !== 0 ||
      run(py, ['-m', 'pip', 'install', '-q', '-r', join(root, 'models/requirements.txt')]) !== 0) {
    console.error('\nCould not install the Python training requirements (python3 with venv and pip are needed).');
    process.exit(1);
  }
}

ensureSystemPackages();
ensurePython();

let passed = 0;
let failed = 0;
const count = (file) => {
  if (!existsSync(file)) return false;
  const r = JSON.parse(readFileSync(file, 'utf8'));
  passed += r.numPassedTests;
  failed += r.numFailedTests + (r.numTotalTestSuites && !r.success && r.numFailedTests === 0 ? 1 : 0);
  return true;
};

const steps = [];
steps.push(['typecheck', run('npx', ['tsc', '--noEmit', '-p', '.'])]);
steps.push(['unit', run('npx', ['vitest', 'run', '--reporter=default', '--reporter=json', `--outputFile.json=${outDir}/unit.json`])]);
if (!count(`${outDir}/unit.json`)) failed++;
steps.push(['build', run('npx', ['vite', 'build', '--logLevel', 'warn'])]);
if (existsSync(join(root, 'vitest.e2e.config.ts'))) {
  steps.push(['browser', run('npx', ['vitest', 'run', '--config', 'vitest.e2e.config.ts', '--reporter=default', '--reporter=json', `--outputFile.json=${outDir}/e2e.json`])]);
  if (!count(`${outDir}/e2e.json`)) failed++;
}
for (const [name, rc] of steps) {
  console.log(`${rc === 0 ? 'ok  ' : 'FAIL'} ${name}`);
  if (rc !== 0 && (name === 'typecheck' || name === 'build')) failed++;
}
console.log(`\nDecorum: ${passed} passed, ${failed} failed`);
process.exit(steps.every(([, rc]) => rc === 0) && failed === 0 ? 0 : 1);
