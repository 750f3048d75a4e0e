/*
 * Browser half of bench/pipeline-browser.bench.ts: loads the committed models from the dev server's
 * models/ (onnxruntime-web wasm, 1 thread, as the app does) and runs src/pipeline/bench.ts's per-frame
 * latency on the same generated minute as the Node bench, on the page's main thread.
 */
import { loadModels } from '../../src/models/load.js';
import { urlModelSource } from '../../src/models/source.js';
import type { LatencyStats } from '../../src/pipeline/bench.js';
import { measureLatency } from '../../src/pipeline/bench.js';
import { validateSettings } from '../../src/pipeline/settings.js';
import { generate } from '../../src/synth/generate.js';

export interface BrowserPipelineResult {
  userAgent: string;
  crossOriginIsolated: boolean;
  loadMs: number;
  runs: { label: string; frames: number; total: LatencyStats; stages: Record<string, LatencyStats> }[];
}

async function run(): Promise<BrowserPipelineResult> {
  const clock = (): number => performance.now();
  const params = new URLSearchParams(location.search);
  const frames = Number(params.get('frames') ?? 3000);
  const t0 = clock();
  const models = await loadModels(urlModelSource(new URL('/models/', location.href).href));
  const loadMs = clock() - t0;
  // The Node bench's recording: a minute of the scripted receptionist demo with sensor noise.
  const demo = generate({ scenario: 'receptionist', seconds: 60, seed: 7 }).recording;
  const runs: BrowserPipelineResult['runs'] = [];
  const proposed = await measureLatency(models, validateSettings({}), demo, clock, frames, Math.round(frames / 10));
  runs.push({ label: 'default (proposed)', ...proposed });
  const both = await measureLatency(
    models,
    validateSettings({ method: 'both' }),
    demo,
    clock,
    Math.round(frames / 2),
    Math.round(frames / 20),
  );
  runs.push({ label: 'method both', ...both });
  return { userAgent: navigator.userAgent, crossOriginIsolated, loadMs, runs };
}

(window as unknown as { __pipelineBench: Promise<BrowserPipelineResult> }).__pipelineBench = run();
