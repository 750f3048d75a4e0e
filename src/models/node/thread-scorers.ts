import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { availableParallelism } from 'node:os';
import { Worker } from 'node:worker_threads';
import type { ScorerPort } from '../reliability-protocol.js';

const ENTRY = new URL(`./reliability-thread${import.meta.url.endsWith('.ts') ? '.ts' : '.js'}`, import.meta.url);

/** Threads the CLI scores on by default: one per core, as the autoencoder is most of the work. */
export function defaultScoreThreads(): number {
  return availableParallelism();
}

/** tsx's ESM register API, found through its package's exports (its CommonJS twin cannot import it). */
function tsxEsmApi(): string {
  const manifest = createRequire(import.meta.url).resolve('tsx/package.json');
  const pkg = JSON.parse(readFileSync(manifest, 'utf8')) as {
    exports: { './esm/api': { import: { default: string } } };
  };
  return pathToFileURL(join(dirname(manifest), pkg.exports['./esm/api'].import.default)).href;
}

/**
 * `count` worker threads for a ReliabilityPool. Run from TypeScript sources (tsx, vitest), a thread
 * registers tsx before it imports its entry: Node 20 does not hand a process's loader hooks to its
 * threads. A thread holds the process open only while it has calls pending, so a CLI run ends by itself.
 */
export function threadScorers(count: number): ScorerPort[] {
  return Array.from({ length: count }, () => {
    const worker = ENTRY.pathname.endsWith('.ts')
      ? new Worker(
          `import(${JSON.stringify(tsxEsmApi())})` +
            `.then((tsx) => { tsx.register(); return import(${JSON.stringify(ENTRY.href)}); })`,
          { eval: true },
        )
      : new Worker(ENTRY);
    return {
      post: (m, transfer) => worker.postMessage(m, transfer),
      listen(onMessage, lost) {
        worker.on('message', onMessage);
        worker.on('error', (e) => lost(e.message));
        worker.on('exit', (code) => lost(`the thread exited (code ${code})`));
      },
      busy: (busy) => (busy ? worker.ref() : worker.unref()),
      close: () => void worker.terminate(),
    };
  });
}
