/*
 * Browser half of bench/pipeline-browser.bench.ts: starts bench/browser/pipeline-worker.ts (the live
 * pipeline runs in a worker in the app) and puts its numbers in window.__pipelineBench.
 */
import type { LatencyStats } from '../../src/pipeline/bench.js';

export interface BrowserPipelineResult {
  userAgent: string;
  crossOriginIsolated: boolean;
  /** Where the pipeline ran. */
  thread: string;
  loadMs: number;
  runs: {
    label: string;
    frames: number;
    group: number;
    total: LatencyStats;
    groupMs: LatencyStats;
    stages: Record<string, LatencyStats>;
  }[];
}

function run(): Promise<BrowserPipelineResult> {
  const frames = Number(new URLSearchParams(location.search).get('frames') ?? 3000);
  const worker = new Worker(new URL('./pipeline-worker.ts', import.meta.url), { type: 'module' });
  return new Promise((resolve, reject) => {
    worker.onmessage = (e: MessageEvent<{ result?: BrowserPipelineResult; error?: string }>) => {
      worker.terminate();
      if (e.data.result) resolve(e.data.result);
      else reject(new Error(e.data.error ?? 'no result'));
    };
    worker.onerror = (e) => reject(new Error(`pipeline bench worker: ${e.message}`));
    worker.postMessage({ frames });
  });
}

(window as unknown as { __pipelineBench: Promise<BrowserPipelineResult> }).__pipelineBench = run();
