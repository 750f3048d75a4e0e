/*
 * `npm run bench [-- <name>...]`: imports every bench/*.bench.ts (or those whose file name contains one
 * of the given names), one after another; each prints its own numbers when imported and writes them to
 * bench/results/<name>.json through bench/result.ts. Add a benchmark by adding a file; nothing to
 * register. For heap numbers run `npx tsx --expose-gc bench/run.ts`. Arguments that start with `-`
 * are the benches' own (e.g. `npm run bench -- kiosk-soak --minutes=2`), not names.
 */
import { readdirSync } from 'node:fs';

const dir = new URL('./', import.meta.url);
const wanted = process.argv.slice(2).filter((a) => !a.startsWith('-'));
const files = readdirSync(dir)
  .filter((f) => f.endsWith('.bench.ts') && (!wanted.length || wanted.some((w) => f.includes(w))))
  .sort();
if (!files.length) {
  console.error(`no bench/*.bench.ts matches ${wanted.join(', ')}`);
  process.exit(2);
}
for (const f of files) {
  console.log(`\n=== ${f}`);
  const t0 = performance.now();
  await import(new URL(f, dir).href);
  console.log(`=== ${f}: ${((performance.now() - t0) / 1000).toFixed(1)} s`);
}
