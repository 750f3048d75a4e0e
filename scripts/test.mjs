#!/usr/bin/env node
// `npm test`: every test Decorum has, on a fresh machine. Installs what it can (Chromium and ffmpeg from
// apt when run as root, the Python training venv from PyPI) and says clearly what is missing otherwise.
// Ends with one line "Decorum: N passed, N failed, N skipped, N todo". Nothing skips in silence: each run
// prints its skipped and todo counts and names those tests, and with CI=true any skipped or todo test
// fails the run (the committed models are always there; a missing model or tool is a failure, not a skip).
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
  if (
    run('python3', ['-m', 'venv', join(root, '.venv')]) !== 0 ||
    run(py, ['-m', 'pip', 'install', '-q', '-r', join(root, 'models/requirements.txt')]) !== 0
  ) {
    console.error('\nCould not install the Python training requirements (python3 with venv and pip are needed).');
    process.exit(1);
  }
}

ensureSystemPackages();
ensurePython();

const CI = Boolean(process.env.CI) && process.env.CI !== 'false' && process.env.CI !== '0';
let passed = 0;
let failed = 0;
let skipped = 0;
let todo = 0;
/** Adds a vitest JSON report to the totals; prints its counts and the tests it skipped or left todo. */
const count = (name, file) => {
  if (!existsSync(file)) return false;
  const r = JSON.parse(readFileSync(file, 'utf8'));
  const f = r.numFailedTests + (r.numTotalTestSuites && !r.success && r.numFailedTests === 0 ? 1 : 0);
  passed += r.numPassedTests;
  failed += f;
  skipped += r.numPendingTests ?? 0;
  todo += r.numTodoTests ?? 0;
  console.log(
    `\n${name}: ${r.numPassedTests} passed, ${f} failed, ${r.numPendingTests ?? 0} skipped, ${r.numTodoTests ?? 0} todo`,
  );
  for (const t of r.testResults ?? []) {
    for (const a of t.assertionResults ?? []) {
      if (a.status === 'passed' || a.status === 'failed') continue;
      console.log(`  ${a.status === 'todo' ? 'todo   ' : 'skipped'} ${t.name.replace(root, '')}: ${a.fullName}`);
    }
  }
  return true;
};

const steps = [];
steps.push(['typecheck', run('npx', ['tsc', '--noEmit', '-p', '.'])]);
// The pure core on its own: no DOM and no Node types (tsconfig.core.json, src/core/web-platform.d.ts).
steps.push(['typecheck core', run('npx', ['tsc', '--noEmit', '-p', 'tsconfig.core.json'])]);
// Format and lint (biome.jsonc): `npm run format` fixes what it can.
steps.push(['lint', run('npx', ['biome', 'ci', '--error-on-warnings', '.'])]);
steps.push([
  'unit',
  run('npx', ['vitest', 'run', '--reporter=default', '--reporter=json', `--outputFile.json=${outDir}/unit.json`]),
]);
if (!count('unit', `${outDir}/unit.json`)) failed++;
steps.push(['build', run('npx', ['vite', 'build', '--logLevel', 'warn'])]);
if (existsSync(join(root, 'vitest.e2e.config.ts'))) {
  steps.push([
    'browser',
    run('npx', [
      'vitest',
      'run',
      '--config',
      'vitest.e2e.config.ts',
      '--reporter=default',
      '--reporter=json',
      `--outputFile.json=${outDir}/e2e.json`,
    ]),
  ]);
  if (!count('browser', `${outDir}/e2e.json`)) failed++;
}
for (const [name, rc] of steps) {
  console.log(`${rc === 0 ? 'ok  ' : 'FAIL'} ${name}`);
  if (rc !== 0 && (name.startsWith('typecheck') || name === 'lint' || name === 'build')) failed++;
}
const silent = CI && skipped + todo > 0;
if (silent)
  console.log(`FAIL skips: ${skipped} skipped and ${todo} todo with CI=true (listed above); CI runs every test`);
console.log(`\nDecorum: ${passed} passed, ${failed} failed, ${skipped} skipped, ${todo} todo`);
process.exit(steps.every(([, rc]) => rc === 0) && failed === 0 && !silent ? 0 : 1);
