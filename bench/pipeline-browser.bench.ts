/*
 * The live pipeline's per-frame latency in headless Chromium: `npx tsx bench/pipeline-browser.bench.ts`.
 * Same measurement (src/pipeline/bench.ts measureLatency), models (models/, onnxruntime-web wasm, 1 thread)
 * and generated minute as bench/pipeline.bench.ts's Node numbers, run in a dedicated worker (where the
 * app's live pipeline runs) started by bench/browser/pipeline.html served by a vite dev server: one frame
 * at a time, and three together as one pose estimate releases them (stepMany, one autoencoder batch).
 * Prints numbers beside the goal (1 ms median, 5 ms p99 a frame), asserts nothing.
 * PIPELINE_BENCH_FRAMES=<n> measures n frames (default 3000; method both gets half).
 */
import { join } from 'node:path';
import { createServer } from 'vite';
import type { LatencyStats } from '../src/pipeline/bench.js';
import { openAppAt } from '../tests/e2e/helpers/app.js';
import { ROOT, freePort } from '../tests/e2e/helpers/serve.js';
import type { BrowserPipelineResult } from './browser/pipeline.js';
import { recordResult, type Json } from './result.js';

const fmt = (s: LatencyStats): string =>
  `median ${s.median.toFixed(3)}  p95 ${s.p95.toFixed(3)}  p99 ${s.p99.toFixed(3)}  max ${s.max.toFixed(2)} ms`;

const frames = Number(process.env.PIPELINE_BENCH_FRAMES ?? 3000);
const port = await freePort();
const server = await createServer({
  root: ROOT,
  configFile: join(ROOT, 'vite.config.ts'),
  logLevel: 'warn',
  // Cross-origin isolation gives performance.now() 5 us steps instead of 100 us; some stages take less.
  server: {
    host: '127.0.0.1',
    port,
    strictPort: true,
    open: false,
    headers: { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' },
  },
});
await server.listen();
const url = `http://127.0.0.1:${port}/`;
const s = await openAppAt(url, `bench/browser/pipeline.html?frames=${frames}`);
try {
  const r = (await s.page.evaluate('window.__pipelineBench')) as BrowserPipelineResult;
  console.log(
    `# pipeline (headless Chromium, ${r.thread}, onnxruntime-web wasm, 1 thread; goal 1 ms median, 5 ms p99)`,
  );
  console.log(
    `${r.userAgent}; cross-origin isolated: ${r.crossOriginIsolated}; models loaded in ${r.loadMs.toFixed(0)} ms`,
  );
  for (const run of r.runs) {
    console.log(`live step a frame, ${run.label}, ${run.frames} frames:  ${fmt(run.total)}`);
    if (run.group > 1) console.log(`  the group of ${run.group}: ${fmt(run.groupMs)}`);
    for (const [stage, st] of Object.entries(run.stages)) console.log(`  ${stage.padEnd(12)} ${fmt(st)}`);
  }
  if (s.offOrigin.length) console.log(`requests outside the origin (aborted): ${s.offOrigin.join(', ')}`);
  recordResult(
    'pipeline-browser',
    {
      userAgent: r.userAgent,
      crossOriginIsolated: r.crossOriginIsolated,
      thread: r.thread,
      loadMs: r.loadMs,
      runs: r.runs as unknown as Json,
    },
    { frames },
  );
} catch (e) {
  console.log(`pipeline browser bench failed: ${(e as Error).message}`);
  if (s.errors.length) console.log(s.errors.join('\n'));
  process.exitCode = 1;
} finally {
  await s.close();
  await server.close();
}
