/*
 * The store display's start: from opening the kiosk URL (`?kiosk=1&delegate=cpu`, Chromium's fake
 * camera: a test pattern, nobody in view) to the first avatar frame, on the first start (empty browser
 * profile: everything from the server), the second (the service worker answers from its cache) and a
 * third with the network gone. Also when the live view runs (camera and pose model up) and what the
 * first start waits on: the requests that finished before the first frame, and the big ones after it.
 * Numbers are printed, never asserted. `npx tsx bench/offline-start.bench.ts` or `npm run bench -- offline-start`.
 */
import type { Request } from 'playwright-core';
import { openLiveApp } from '../tests/fixtures/camera/chromium.js';
import { buildIfStale, serveDist } from '../tests/e2e/helpers/serve.js';
import { recordResult, type Json } from './result.js';

// Installed before the page's scripts on every navigation: the first stage draw and the live phases.
const INIT = `(() => {
  const marks = { firstFrame: 0, running: 0 };
  window.__start = marks;
  new MutationObserver(() => {
    const root = document.querySelector('#app');
    if (!root) return;
    if (!marks.firstFrame && Number(root.dataset.stageDraws || 0) > 0) marks.firstFrame = performance.now();
    if (!marks.running && root.dataset.live === 'running') marks.running = performance.now();
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-stage-draws', 'data-live'] });
})()`;

interface Marks {
  firstFrame: number;
  running: number;
}
/** startMs / endMs: wall clock (ms since 1970) until measure() makes them relative to the navigation. */
interface Req {
  url: string;
  startMs: number;
  endMs: number;
  bytes: number;
  fromServiceWorker: boolean;
  precache: boolean;
}

const given = process.env.DECORUM_BENCH_URL;
if (!given) buildIfStale();
const server = given ? { url: given, close: async () => {} } : await serveDist();
const QUERY = '?kiosk=1&delegate=cpu';
let reqs: Req[] = [];
const onDone = (r: Request): void => {
  void (async () => {
    const t = r.timing();
    const size = await r.sizes().catch(() => null);
    reqs.push({
      url: r.url().replace(server.url, ''),
      startMs: t.startTime,
      endMs: t.startTime + Math.max(0, t.responseEnd),
      bytes: size?.responseBodySize ?? 0,
      fromServiceWorker: !!(await r.response())?.fromServiceWorker(),
      precache: !!r.serviceWorker(),
    });
  })();
};

const s = await openLiveApp(server.url, QUERY, {
  viewport: { width: 800, height: 500 },
  beforeOpen: async (c) => {
    await c.addInitScript(INIT);
    c.on('requestfinished', onDone);
  },
});
const figures: { [k: string]: Json } = {};

async function measure(label: string, open?: () => Promise<unknown>): Promise<void> {
  if (open) {
    reqs = [];
    await open();
  }
  await s.page.waitForFunction(() => (window as unknown as { __start: Marks }).__start.firstFrame > 0, null, {
    timeout: 180_000,
    polling: 50,
  });
  await s.page
    .waitForFunction(() => (window as unknown as { __start: Marks }).__start.running > 0, null, {
      timeout: 180_000,
      polling: 100,
    })
    .catch(() => undefined);
  const m = (await s.page.evaluate(() => (window as unknown as { __start: Marks }).__start)) as Marks;
  const navAt = await s.page.evaluate(() => performance.timeOrigin);
  await new Promise((r) => setTimeout(r, 200)); // the last requestfinished handlers
  reqs = reqs
    .map((r) => ({ ...r, startMs: r.startMs - navAt, endMs: r.endMs - navAt }))
    .filter((r) => r.startMs >= -50);
  // The service worker's own requests (precaching, a navigation's network try) are not the page's.
  reqs = reqs.filter((r) => !r.precache);
  const network = reqs.filter((r) => !r.fromServiceWorker);
  const mb = network.reduce((a, r) => a + r.bytes, 0) / 1e6;
  console.log(
    `${label}: first avatar frame ${(m.firstFrame / 1000).toFixed(2)} s after navigation; live view running ${m.running ? (m.running / 1000).toFixed(2) + ' s' : 'n/a'}; ` +
      `${reqs.length} requests, ${reqs.length - network.length} answered by the service worker, ${mb.toFixed(1)} MB from the server`,
  );
  const before = reqs
    .filter((r) => r.endMs <= m.firstFrame)
    .sort((a, b) => b.endMs - a.endMs)
    .slice(0, 6);
  console.log(
    `  finished before the first frame (latest first): ${before.map((r) => `${short(r.url)} ${(r.endMs / 1000).toFixed(2)} s`).join(', ') || 'none'}`,
  );
  const big = reqs.filter((r) => r.bytes > 1e6).sort((a, b) => a.startMs - b.startMs);
  if (big.length)
    console.log(
      `  big files: ${big.map((r) => `${short(r.url)} ${(r.bytes / 1e6).toFixed(1)} MB ${(r.startMs / 1000).toFixed(2)}-${(r.endMs / 1000).toFixed(2)} s${r.fromServiceWorker ? ' (cache)' : ''}`).join(', ')}`,
    );
  figures[label] = {
    firstFrameS: m.firstFrame / 1000,
    liveRunningS: m.running ? m.running / 1000 : null,
    requests: reqs.length,
    fromServiceWorker: reqs.length - network.length,
    serverMb: mb,
  };
}

const short = (u: string): string => u.split('?')[0]!.replace(/^.*\//, '');

try {
  // openLiveApp navigated already: the requests since are the first start's.
  await measure('first start');
  const info = await s.page.evaluate(
    () => (window as unknown as { decorumOffline?: { ready: Promise<unknown> } }).decorumOffline?.ready ?? null,
  );
  const readyS = (await s.page.evaluate(() => performance.now())) / 1000;
  console.log(
    `precache complete ${readyS.toFixed(1)} s after navigation (it starts once the live view runs): ${JSON.stringify(info)}`,
  );
  figures.precacheReadyS = readyS;
  await measure('second start', () => s.page.reload({ waitUntil: 'domcontentloaded' }));
  await s.context.setOffline(true);
  await measure('offline start', () => s.page.reload({ waitUntil: 'domcontentloaded' }));
  await s.context.setOffline(false);
  if (s.errors.length) console.log(`page errors: ${s.errors.join(' | ')}`);
  recordResult('offline-start', figures, { url: given ? given : 'built dist/', query: QUERY, viewport: '800x500' });
} finally {
  await s.close();
  await server.close();
}
