/*
 * The browser app, built and served as a user gets it, in headless Chromium (SwiftShader WebGL, so the
 * render numbers are a floor, not what a display with a GPU does): time to first scored frame and to
 * the whole default sample scored (worker, onnxruntime-web wasm on a pool of workers), scoring throughput
 * on it and on a 10-minute recording opened through the file input, the
 * render loop's frame rate while playing, and how fast a settings change re-scores.
 * Numbers are printed, never asserted. DECORUM_BENCH_URL=<url> measures an app you serve yourself.
 */
import { buildIfStale, serveDist } from '../tests/e2e/helpers/serve.js';
import { openAppAt } from '../tests/e2e/helpers/app.js';
import { recordResult, type Json } from './result.js';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { writerFor } from '../src/io/index.js';
import { generate } from '../src/synth/generate.js';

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

// Resolves once a newly opened recording is wholly scored: when its first frame and its last were.
const OPEN_LONG = `new Promise((resolve) => {
  const root = document.querySelector('#app');
  const before = root.dataset.recording;
  const t0 = performance.now();
  let first = 0;
  let busy = false;
  const poll = () => {
    const now = performance.now();
    if (root.dataset.recording !== before) {
      if (root.dataset.scoringDone !== 'true') busy = true;
      if (!first && busy && Number(root.dataset.scored || 0) > 0) first = now;
      if (busy && root.dataset.scoringDone === 'true') {
        resolve({ first: first - t0, done: now - t0, frames: Number(root.dataset.scored), threads: root.dataset.scoringThreads });
        return;
      }
    }
    setTimeout(poll, 5);
  };
  poll();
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
  // With the pool the first chunk may come only once several batches are scored: a short sample is then
  // done at once, and its throughput is no figure (the 10-minute file below is).
  const span = (t.done - t.first) / 1000;
  const sampleFps = span >= 0.05 ? t.frames / span : null;
  console.log(
    `  whole sample scored ${(t.done / 1000).toFixed(2)} s after navigation: ${sampleFps ? `${sampleFps.toFixed(0)} frames/s` : 'with its first frames'}`,
  );
  Object.assign(figures, {
    sample: rec,
    frames: t.frames,
    firstScoredS: t.first / 1000,
    wholeSampleScoredS: t.done / 1000,
    scoringFramesPerS: sampleFps,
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
  // A 10-minute recording through the file input: the worker's throughput where it counts.
  const long = join(mkdtempSync(join(tmpdir(), 'decorum-app-bench-')), 'day-600s.csv');
  writeFileSync(
    long,
    [...writerFor(long)!.write(generate({ scenario: 'day', seconds: 600, seed: 11 }).recording)].join(''),
  );
  const opened = page.evaluate(OPEN_LONG);
  await page.locator('[data-testid=file-input]').setInputFiles(long);
  const lt = (await opened) as { first: number; done: number; frames: number; threads: string };
  const longFps = lt.frames / Math.max(1e-3, (lt.done - lt.first) / 1000);
  console.log(
    `10-minute day (${lt.frames} frames, KinectReader CSV) through the file input: first frame scored ${(lt.first / 1000).toFixed(2)} s after choosing it, ` +
      `all scored ${(lt.done / 1000).toFixed(2)} s: ${longFps.toFixed(0)} frames/s on ${lt.threads} worker(s) (goal 3,000)`,
  );
  figures.longRecording = {
    frames: lt.frames,
    firstScoredS: lt.first / 1000,
    allScoredS: lt.done / 1000,
    scoringFramesPerS: longFps,
    scoringThreads: Number(lt.threads),
  };
  figures.renderLoop = { fps: fr.fps, intervalMsP50: fr.p50, intervalMsP95: fr.p95, intervalMsMax: fr.max };
  figures.requests = s.requests.length;
  figures.offOrigin = s.offOrigin.length;
  console.log(`requests: ${s.requests.length}, outside the origin: ${s.offOrigin.length}`);
  recordResult('app', figures, { viewport: '1440x900', url: given ?? 'built dist/' });
} finally {
  await s.close();
  await server.close();
}
