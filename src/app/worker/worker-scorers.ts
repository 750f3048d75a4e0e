/// <reference lib="webworker" />
import type { ScorerPort } from '../../models/index.js';

/** At most this many: each holds its own wasm runtime (~20 MB) and a recording is scored in seconds. */
const MAX_WORKERS = 4;

/**
 * Workers the scoring worker runs the autoencoder on: one per core the browser reports, up to
 * MAX_WORKERS; none on a one-core machine (the scoring worker then runs it itself).
 */
export function scoringWorkerCount(): number {
  const cores = Number(self.navigator?.hardwareConcurrency) || 1;
  return cores < 2 ? 0 : Math.min(MAX_WORKERS, cores);
}

/** `count` browser workers for a ReliabilityPool. */
export function workerScorers(count: number): ScorerPort[] {
  return Array.from({ length: count }, () => {
    const worker = new Worker(new URL('./reliability-worker.ts', import.meta.url), { type: 'module' });
    return {
      post: (m, transfer = []) => worker.postMessage(m, transfer),
      listen(onMessage, lost) {
        worker.onmessage = (e) => onMessage(e.data);
        worker.onerror = (e) => {
          e.preventDefault();
          lost(e.message || 'the worker failed to start');
        };
      },
      close: () => worker.terminate(),
    };
  });
}
