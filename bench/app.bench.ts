/*
 * The browser app, built and served as a user gets it, in headless Chromium (SwiftShader WebGL, so the
 * render numbers are a floor, not what a display with a GPU does): time to first scored frame and to
 * the whole default sample scored (worker, onnxruntime-web wasm, 1 thread), scoring throughput, the
 * render loop's frame rate while playing, and how fast a settings change re-scores.
 * Numbers are printed, never asserted. DECORUM_BENCH_URL=<url> measures an app you serve yourself.
 */
import { buildIfStale, serveDist } from '../tests/e2e/helpers/serve.js';
import { openAppAt } from '../tests/e2e/helpers/app.js';
import { recordResult, type Json } from './result.js';

// In-page code is passed as text: tsx would otherwise wrap named functions in helpers the page lacks.
// Installed before the page's scripts: notes when the first frame is scored and when the sample is done.
const INIT = `window.__bench = new Promise((resolve) => {
  let first = 0;
  const poll = () => {
    const root = document.querySelector('#app');
    const now = performance.now();
    if (root && !first && Number(root.dataset.scored || 0) > 0) first = now;
    if (root && root.dataset.scoringDone === 'true' && root.dataset.recording) resolve({ first, done: now, frames: Number(root.dataset.scored) });
    else setTimeout(poll, 5);
  };
  poll();
})`;
const WAIT_SCORED = 'window.__bench';

const FRAME_RATE = `new Promise((resolve) => {
  const gaps = [];
  let last = performance.now();
  const end = last + 4000;
  const step = (now) => {
    gaps.push(now - last);
    last = now;
    if (now < end) { requestAnimationFrame(step); return; }
    gaps.sort((a, b) => a - b);
    const q = (p) => gaps[Math.min(gaps.length - 1, Math.floor(p * gaps.length))];
    resolve({ fps: gaps.length / 4, p50: q(0.5), p95: q(0.95), max: gaps[gaps.length - 1] });
  };
  requestAnimationFrame(step);
})`;

const RESCORE = (method: string): string => `new Promise((resolve) => {
  const root = document.querySelector('#app');
  const t0 = performance.now();
  document.querySelector('#method-${method}').click();
  let follow = 0;
  const poll = () => {
    const now = performance.now();
    const scored = Number(root.dataset.scored || 0);
    if (!follow && root.dataset.scoringDone !== 'true' && scored > Number(root.dataset.frame || 0)) follow = now - t0;
    if (root.dataset.scoringDone === 'true') resolve({ follow: follow || now - t0, done: now - t0 });
    else setTimeout(poll, 2);
  };
  setTimeout(poll, 2);
})`;

const given = process.env.DECORUM_BENCH_URL;
if (!given) buildIfStale();
const server = given ? { url: given, close: async () => {} } : await serveDist();
const s = await openAppAt(server.url, '', { viewport: { width: 1440, height: 900 }, init: INIT });
const page = s.page;
const figures: { [k: string]: Json } = {};
try {
  const t = (await page.evaluate(WAIT_SCORED)) as { first: number; done: number; frames: number };
  const rec = await page.locator('#app').getAttribute('data-recording');
  console.log(`default sample ${rec}: ${t.frames} frames`);
  console.log(`  first scored frame ${(t.first / 1000).toFixed(2)} s after navigation (page, worker, models, file)`);
  console.log(
    `  whole sample scored ${(t.done / 1000).toFixed(2)} s after navigation: ${(t.frames / Math.max(1e-3, (t.done - t.first) / 1000)).toFixed(0)} frames/s`,
  );
  Object.assign(figures, {
    sample: rec,
    frames: t.frames,
    firstScoredS: t.first / 1000,
    wholeSampleScoredS: t.done / 1000,
    scoringFramesPerS: t.frames / Math.max(1e-3, (t.done - t.first) / 1000),
  });
  const fr = (await page.evaluate(FRAME_RATE)) as { fps: number; p50: number; p95: number; max: number };
  console.log(
    `render loop while playing: ${fr.fps.toFixed(1)} frames/s; frame interval p50 ${fr.p50.toFixed(1)} ms, p95 ${fr.p95.toFixed(1)} ms, max ${fr.max.toFixed(1)} ms`,
  );
  for (const method of ['baseline', 'both', 'proposed']) {
    const r = (await page.evaluate(RESCORE(method))) as { follow: number; done: number };
    figures[`rescore_${method}`] = { playheadMs: r.follow, wholeSampleMs: r.done };
    console.log(
      `method -> ${method}: playhead frame re-scored after ${r.follow.toFixed(0)} ms, whole sample after ${r.done.toFixed(0)} ms (autoencoder scores cached)`,
    );
  }
  figures.renderLoop = { fps: fr.fps, intervalMsP50: fr.p50, intervalMsP95: fr.p95, intervalMsMax: fr.max };
  figures.requests = s.requests.length;
  figures.offOrigin = s.offOrigin.length;
  console.log(`requests: ${s.requests.length}, outside the origin: ${s.offOrigin.length}`);
  recordResult('app', figures, { viewport: '1440x900', url: given ?? 'built dist/' });
} finally {
  await s.close();
  await server.close();
}
