import { cpSync, existsSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { ConsoleMessage, Request, Response } from 'playwright-core';
import { openApp, openAppAt, waitForReady, type AppSession } from './helpers/app.js';
import { decodePng, pixelStats } from './helpers/png.js';
import { freePort, ROOT } from './helpers/serve.js';
import { isSwiftShaderNote } from './helpers/chromium-lines.js';

/**
 * The store display starts offline from the browser's cache: the first start registers the service
 * worker (src/app/offline/), which precaches every file of the build; with the network gone, a reload
 * starts the app, loads the models, opens the built-in sample and draws its avatar, with no page error,
 * no console error or warning and no failed request. Without the service worker the reload has no page
 * to load and this fails. A new build deployed on the same address is what the next start online runs,
 * and once it is cached the old build's cache is gone and the offline start runs the new one.
 */
let s: AppSession;
const problems: string[] = [];

beforeAll(async () => {
  s = await openApp();
  s.page.on('console', (m: ConsoleMessage) => {
    // Chromium's software GL says a screenshot's ReadPixels stalls it: the browser's exact line, not the app's.
    if (m.type() === 'warning' && !isSwiftShaderNote(m.text())) problems.push(`console warning: ${m.text()}`);
  });
  const failed = (r: Request): void => {
    problems.push(`failed request: ${r.url()} (${r.failure()?.errorText ?? '?'})`);
  };
  const bad = (r: Response): void => {
    if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`);
  };
  s.context.on('requestfailed', failed);
  s.context.on('response', bad);
});

afterAll(async () => {
  await s?.close();
});

type Info = { version: string; files: number } | null;
const offlineReady = (page: AppSession['page']): Promise<Info> =>
  page.evaluate(
    () => (window as unknown as { decorumOffline?: { ready: Promise<Info> } }).decorumOffline?.ready ?? null,
  );

describe('offline start', () => {
  it('precaches the whole app on the first start', async () => {
    await waitForReady(s.page, 1);
    const info = await offlineReady(s.page);
    expect(info).not.toBeNull();
    const cached = await s.page.evaluate(async () => {
      const names = (await caches.keys()).filter((n) => n.startsWith('decorum-precache-'));
      const cache = await caches.open(names[0]!);
      return { names, paths: (await cache.keys()).map((r) => new URL(r.url).pathname) };
    });
    expect(cached.names).toEqual([`decorum-precache-${info!.version}`]);
    expect(cached.paths.length).toBe(info!.files);
    const has = (re: RegExp): boolean => cached.paths.some((p) => re.test(p));
    for (const re of [
      /\/index\.html$/,
      /\/assets\/index-[\w-]+\.js$/,
      /\/assets\/index-[\w-]+\.css$/,
      /\/assets\/ort-wasm[\w-]*\.wasm$/,
      /\/models\/model-card\.json$/,
      /\/models\/reliability\.onnx$/,
      /\/vendor\/mediapipe\/wasm\/vision_wasm_internal\.wasm$/,
      /\/vendor\/mediapipe\/pose_landmarker_full\.task$/,
      /\/samples\/index\.json$/,
      /\/samples\/generated\/receptionist\.json$/,
      /\/assets\/inter-latin-wght-normal-[\w-]+\.woff2$/,
    ])
      expect(has(re), String(re)).toBe(true);
    // The precache's fetches are told apart from the app's own (a test that counts the app's requests must
    // not see them): the worker fetched the sample to cache it, and the page fetched it to open it.
    expect(s.serviceWorkerRequests.some((u) => u.endsWith('/samples/generated/receptionist.json'))).toBe(true);
    expect(s.requests.some((u) => u.endsWith('/samples/generated/receptionist.json'))).toBe(true);
  });

  it('starts with the network gone: models, the built-in sample and its avatar, nothing failing', async () => {
    const page = s.page;
    await s.context.setOffline(true);
    // The network really is gone for this page.
    expect(
      await page.evaluate(() =>
        fetch('/sw.js?probe', { cache: 'no-store' }).then(
          () => 'online',
          () => 'offline',
        ),
      ),
    ).toBe('offline');
    s.errors.length = 0;
    await page.reload({ waitUntil: 'load' });
    expect(await page.evaluate(() => !!navigator.serviceWorker.controller)).toBe(true);
    // Scores for the sample's frames: the worker loaded onnxruntime-web's wasm and the models.
    await waitForReady(page, 30);
    expect(await page.locator('#app').getAttribute('data-recording')).toMatch(/^sample:/);
    await page.waitForFunction(
      () => Number(document.querySelector<HTMLElement>('#app')?.dataset.stageDraws ?? 0) > 1,
      null,
      { timeout: 60_000 },
    );
    const stats = pixelStats(decodePng(await page.locator('[data-testid=stage-canvas]').screenshot()));
    expect(stats.distinctColours).toBeGreaterThan(150);
    expect(stats.lumaStd).toBeGreaterThan(12);
    await page.screenshot({ path: '/tmp/decorum-e2e-offline-start.png' });
    // The offline status is set once the whole sample is scored (register.ts waits for the page to settle),
    // which can come after the 30 frames above on a busy machine: wait for it, do not read it at once.
    await page.waitForFunction(() => document.documentElement.dataset.offline !== undefined, null, {
      timeout: 120_000,
    });
    expect(await page.evaluate(() => document.documentElement.dataset.offline)).toBe('ready');
    expect(s.errors).toEqual([]);
    expect(problems.filter((p) => !p.includes('/sw.js?probe'))).toEqual([]);
    expect(s.offOrigin).toEqual([]);
  });
});

const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.json': 'application/json',
  '.wasm': 'application/wasm',
  '.woff2': 'font/woff2',
  '.md': 'text/markdown',
  '.txt': 'text/plain',
  '.csv': 'text/csv',
};

/** A static server whose folder the test switches: one address, two builds deployed one after the other. */
function folderServer(): { server: Server; serve(dir: string): void } {
  let dir = '';
  const server = createServer((req, res) => {
    const path = normalize(decodeURIComponent((req.url ?? '/').split('?')[0]!)).replace(/^(\.\.[/\\])+/, '');
    let file = join(dir, path);
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!existsSync(file)) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, {
      'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream',
      'Cache-Control': 'no-cache',
    });
    res.end(readFileSync(file));
  });
  return { server, serve: (d) => void (dir = d) };
}

describe('a new build', () => {
  let u: AppSession;
  let tmp = '';
  let web: ReturnType<typeof folderServer>;
  const buildMeta = (page: AppSession['page']): Promise<string | null> =>
    page.evaluate(() => document.querySelector('meta[name=decorum-build]')?.getAttribute('content') ?? null);

  beforeAll(async () => {
    // Build "b": today's build with another page and another version, as a rebuild would give.
    tmp = mkdtempSync(join(tmpdir(), 'decorum-builds-'));
    cpSync(join(ROOT, 'dist'), join(tmp, 'a'), { recursive: true });
    cpSync(join(ROOT, 'dist'), join(tmp, 'b'), { recursive: true });
    const page = readFileSync(join(tmp, 'b/index.html'), 'utf8');
    writeFileSync(
      join(tmp, 'b/index.html'),
      page.replace('</title>', '</title>\n    <meta name="decorum-build" content="b" />'),
    );
    const sw = readFileSync(join(tmp, 'b/sw.js'), 'utf8');
    expect(sw).toMatch(/"version":"\w+"/);
    writeFileSync(join(tmp, 'b/sw.js'), sw.replace(/"version":"(\w+)"/, '"version":"$1b"'));
    web = folderServer();
    web.serve(join(tmp, 'a'));
    const port = await freePort();
    await new Promise<void>((r) => web.server.listen(port, '127.0.0.1', r));
    u = await openAppAt(`http://127.0.0.1:${port}/`);
  });

  afterAll(async () => {
    await u?.close();
    await new Promise((r) => web?.server.close(r));
    if (tmp) rmSync(tmp, { recursive: true, force: true });
  });

  it('runs at the next start, replaces the cached build, and starts offline as the new one', async () => {
    const page = u.page;
    await waitForReady(page, 1);
    const a = await offlineReady(page);
    expect(a).not.toBeNull();
    expect(await buildMeta(page)).toBeNull();
    web.serve(join(tmp, 'b'));
    await page.reload({ waitUntil: 'load' });
    expect(await buildMeta(page)).toBe('b');
    await waitForReady(page, 30);
    const b = await offlineReady(page);
    expect(b?.version).toBe(`${a!.version}b`);
    expect(
      await page.evaluate(async () => (await caches.keys()).filter((n) => n.startsWith('decorum-precache-'))),
    ).toEqual([`decorum-precache-${b!.version}`]);
    await u.context.setOffline(true);
    await page.reload({ waitUntil: 'load' });
    expect(await buildMeta(page)).toBe('b');
    await waitForReady(page, 30);
    expect(u.errors).toEqual([]);
    expect(u.offOrigin).toEqual([]);
  });
});
