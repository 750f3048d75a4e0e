/**
 * The browser app, built and served as a user gets it, in headless Chromium (SwiftShader WebGL, so the
 * render numbers are a floor, not what a display with a GPU does): time to first scored frame and to
 * the whole default sample scored (worker, onnxruntime-web wasm, 1 thread), scoring throughput, the
 * render loop's frame rate while playing, and how fast a settings change re-scores.
 * Numbers are printed, never asserted.
 */
import { buildIfStale, serveDist } from '../tests/e2e/helpers/serve.js';
import { openAppAt } from '../tests/e2e/helpers/app.js';

buildIfStale();
const server = await serveDist();
const s = await openAppAt(server.url, '', { viewport: { width: 1440, height: 900 } });
const page = s.page;
try {
  const t = await page.evaluate(() => new Promise<{ first: number; done: number; frames: number }>((resolve) => {
    const root = document.querySelector<HTMLElement>('#app')!;
    let first = 0;
    const poll = (): void => {
      const now = performance.now();
      if (!first && Number(root.dataset.scored ?? 0) > 0) first = now;
      if (root.dataset.scoringDone === 'true' && root.dataset.recording) resolve({ first, done: now, frames: Number(root.dataset.scored) });
      else requestAnimationFrame(poll);
    };
    poll();
  }));
  const rec = await page.locator('#app').getAttribute('data-recording');
  console.log(`default sample ${rec}: ${t.frames} frames`);
  console.log(`  first scored frame ${(t.first / 1000).toFixed(2)} s after navigation start (page, worker, models, file)`);
  console.log(`  whole sample scored ${(t.done / 1000).toFixed(2)} s after navigation start; scoring ${(t.frames / Math.max(1e-3, (t.done - t.first) / 1000)).toFixed(0)} frames/s`);

  const fr = await page.evaluate(() => new Promise<{ fps: number; p50: number; p95: number; max: number }>((resolve) => {
    const gaps: number[] = [];
    let last = performance.now();
    const end = last + 4000;
    const step = (now: number): void => {
      gaps.push(now - last);
      last = now;
      if (now < end) requestAnimationFrame(step);
      else {
        gaps.sort((a, b) => a - b);
        const q = (p: number): number => gaps[Math.min(gaps.length - 1, Math.floor(p * gaps.length))]!;
        resolve({ fps: gaps.length / 4, p50: q(0.5), p95: q(0.95), max: gaps[gaps.length - 1]! });
      }
    };
    requestAnimationFrame(step);
  }));
  console.log(`render loop while playing: ${fr.fps.toFixed(1)} frames/s, frame interval p50 ${fr.p50.toFixed(1)} ms, p95 ${fr.p95.toFixed(1)} ms, max ${fr.max.toFixed(1)} ms`);

  for (const method of ['baseline', 'both', 'proposed']) {
    const r = await page.evaluate((m) => new Promise<{ follow: number; done: number }>((resolve) => {
      const root = document.querySelector<HTMLElement>('#app')!;
      const t0 = performance.now();
      document.querySelector<HTMLInputElement>(`#method-${m}`)!.click();
      let follow = 0;
      const startScored = Number(root.dataset.scored ?? 0);
      const poll = (): void => {
        const now = performance.now();
        const scored = Number(root.dataset.scored ?? 0);
        if (!follow && scored > Number(root.dataset.frame ?? 0) && scored !== startScored) follow = now - t0;
        if (root.dataset.scoringDone === 'true' && scored > 0 && now - t0 > 20) resolve({ follow: follow || now - t0, done: now - t0 });
        else requestAnimationFrame(poll);
      };
      requestAnimationFrame(poll);
    }), method);
    console.log(`method -> ${method}: playhead frame re-scored in ${r.follow.toFixed(0)} ms, whole sample in ${r.done.toFixed(0)} ms`);
  }
  console.log(`requests: ${s.requests.length}, outside the origin: ${s.offOrigin.length}`);
} finally {
  await s.close();
  await server.close();
}
