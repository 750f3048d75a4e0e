/*
 * The worker half of bench/pipeline-browser.bench.ts: the live pipeline runs in a dedicated worker in
 * the app (src/app/live/live-worker.ts), so it is measured in one. Loads the committed models from the dev
 * server's models/ (onnxruntime-web wasm, 1 thread, as the app does) and runs src/pipeline/bench.ts's
 * per-frame latency on the same generated minute as the Node bench: one frame at a time, and three
 * together (what one pose estimate at 10 fps releases).
 */
import { loadModels } from '../../src/models/load.js';
import { urlModelSource } from '../../src/models/source.js';
import { measureLatency } from '../../src/pipeline/bench.js';
import { validateSettings } from '../../src/pipeline/settings.js';
import { generate } from '../../src/synth/generate.js';
import type { BrowserPipelineResult } from './pipeline.js';

async function run(frames: number): Promise<BrowserPipelineResult> {
  const clock = (): number => performance.now();
  const t0 = clock();
  const models = await loadModels(urlModelSource(new URL('/models/', location.href).href));
  const loadMs = clock() - t0;
  // The Node bench's recording: a minute of the scripted receptionist demo with sensor noise.
  const demo = generate({ scenario: 'receptionist', seconds: 60, seed: 7 }).recording;
  const runs: BrowserPipelineResult['runs'] = [];
  const warm = Math.round(frames / 10);
  const proposed = validateSettings({});
  runs.push({ label: 'default (proposed)', ...(await measureLatency(models, proposed, demo, clock, frames, warm)) });
  runs.push({
    label: 'default (proposed), 3 frames together',
    ...(await measureLatency(models, proposed, demo, clock, frames, warm, 3)),
  });
  const both = validateSettings({ method: 'both' });
  const half = Math.round(frames / 2);
  runs.push({ label: 'method both', ...(await measureLatency(models, both, demo, clock, half, warm / 2)) });
  return { userAgent: navigator.userAgent, crossOriginIsolated, thread: 'dedicated worker', loadMs, runs };
}

self.onmessage = (e: MessageEvent<{ frames: number }>) => {
  run(e.data.frames).then(
    (result) => self.postMessage({ result }),
    (err: unknown) => self.postMessage({ error: err instanceof Error ? `${err.message}\n${err.stack}` : String(err) }),
  );
};
