// Prints the sha256 of `decorum score` on every built-in sample (public/samples/index.json), with each
// method, so a change that must not change behaviour (a refactor, a move) can show the same bytes out
// before and after: `node scripts/score-fingerprint.mjs > before.txt`, change, run again, `diff`.
// Arguments after the script go to every `decorum score` (e.g. `--threads 1`: the same bytes as the default).
import { spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

const root = new URL('..', import.meta.url).pathname;
const index = JSON.parse(readFileSync(join(root, 'public/samples/index.json'), 'utf8'));
const tsx = join(root, 'node_modules/.bin/tsx');
let failed = false;
for (const sample of index.samples) {
  for (const method of ['proposed', 'baseline', 'both']) {
    // Relative to the checkout (the output names its input file), so two checkouts can be compared.
    const file = join('public/samples', sample.file);
    const r = spawnSync(
      tsx,
      [join(root, 'src/cli/decorum.ts'), 'score', file, '--method', method, ...process.argv.slice(2)],
      {
        cwd: root,
        maxBuffer: 1 << 30,
      },
    );
    if (r.status !== 0) {
      failed = true;
      console.log(`${sample.id} ${method} FAILED: ${String(r.stderr).trim().split('\n')[0]}`);
      continue;
    }
    const hash = createHash('sha256').update(r.stdout).digest('hex');
    console.log(`${hash}  ${sample.id} --method ${method} (${r.stdout.length} bytes)`);
  }
}
process.exit(failed ? 1 : 0);
