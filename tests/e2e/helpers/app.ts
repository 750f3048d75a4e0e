import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium, type BrowserContext, type ConsoleMessage, type Page } from 'playwright-core';
import { expect, inject } from 'vitest';

/**
 * One browser session against the built app (served by global-setup.ts). Every request the page or its
 * workers make is recorded; any that would leave the app's origin is aborted and listed in `offOrigin`,
 * so a test can fail on it.
 */
export interface AppSession {
  page: Page;
  context: BrowserContext;
  /** The app's base URL, e.g. http://127.0.0.1:41234/ */
  url: string;
  /** What the page and its workers asked for (the app's own requests). */
  requests: string[];
  /**
   * What the offline service worker fetched to precache the build (src/app/offline/). It starts once the
   * app has settled, or after 30 s, whatever the test is doing then, so it is kept apart from `requests`.
   */
  serviceWorkerRequests: string[];
  offOrigin: string[];
  /** Page errors and console errors, for diagnosing a failure. */
  errors: string[];
  close(): Promise<void>;
}

export const CHROMIUM_FLAGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

export interface OpenOptions {
  locale?: string;
  viewport?: { width: number; height: number };
  /** Script text run in the page before any of its own (measurements that must start at navigation). */
  init?: string;
}

/** A fresh browser on the app served for this test run (global-setup.ts). */
export function openApp(query = '', opts: OpenOptions = {}): Promise<AppSession> {
  return openAppAt(inject('appUrl'), query, opts);
}

/** A fresh browser (new user-data dir) on the app at `url` + `query`. */
export async function openAppAt(url: string, query = '', opts: OpenOptions = {}): Promise<AppSession> {
  const origin = new URL(url).origin;
  const userDir = mkdtempSync(join(tmpdir(), 'decorum-chromium-'));
  const context = await chromium.launchPersistentContext(userDir, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: CHROMIUM_FLAGS,
    viewport: opts.viewport ?? { width: 1280, height: 800 },
    locale: opts.locale ?? 'en-US',
  });
  const requests: string[] = [];
  const serviceWorkerRequests: string[] = [];
  const offOrigin: string[] = [];
  const errors: string[] = [];
  await context.route('**/*', async (route) => {
    const u = route.request().url();
    (route.request().serviceWorker() ? serviceWorkerRequests : requests).push(u);
    if (isSameOrigin(u, origin)) await route.continue();
    else {
      offOrigin.push(u);
      await route.abort('blockedbyclient');
    }
  });
  // Requests that bypass routing (e.g. from workers in some versions) are still seen here.
  context.on('request', (req) => {
    const u = req.url();
    if (!isSameOrigin(u, origin) && !offOrigin.includes(u)) offOrigin.push(u);
  });
  if (opts.init) await context.addInitScript(opts.init);
  const page = context.pages()[0] ?? (await context.newPage());
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m: ConsoleMessage) => {
    if (m.type() === 'error') errors.push(`console: ${m.text()}`);
  });
  await page.goto(url + query);
  return {
    page,
    context,
    url,
    requests,
    serviceWorkerRequests,
    offOrigin,
    errors,
    async close() {
      await context.close();
      rmSync(userDir, { recursive: true, force: true });
    },
  };
}

function isSameOrigin(u: string, origin: string): boolean {
  if (u.startsWith('data:') || u.startsWith('blob:')) return true;
  try {
    return new URL(u).origin === origin;
  } catch {
    return false;
  }
}

/** Waits until the app has a recording loaded and its scores for at least `frames` frames. */
export async function waitForReady(page: Page, frames = 1): Promise<void> {
  await page.waitForFunction(
    (n) => {
      const el = document.querySelector<HTMLElement>('#app');
      return !!el && el.dataset.recording !== undefined && Number(el.dataset.scored ?? 0) >= n;
    },
    frames,
    { timeout: 120_000 },
  );
}

/** Waits until the app has scored the whole recording (the root element's data-scoring-done). */
export async function waitForScoringDone(page: Page, timeout = 180_000): Promise<void> {
  await page.waitForFunction(() => document.querySelector<HTMLElement>('#app')?.dataset.scoringDone === 'true', null, {
    timeout,
  });
}

/** The app's current playhead frame (integer), from the root element's data attribute. */
export async function currentFrame(page: Page): Promise<number> {
  return page.evaluate(() => Number(document.querySelector<HTMLElement>('#app')?.dataset.frame ?? NaN));
}

/** Opens a file through the app's file input and waits until the whole recording is scored. */
export async function openFile(page: Page, path: string): Promise<void> {
  const name = path.split('/').pop()!;
  await page.locator('[data-testid=file-input]').setInputFiles(path);
  await page.waitForFunction(
    (n) => (document.querySelector<HTMLElement>('#app')?.dataset.recording ?? '').startsWith(`file:${n}:`),
    name,
    { timeout: 30_000 },
  );
  await waitForScoringDone(page);
}

/** Pauses playback and steps the playhead from the start to `frame` with the keyboard, as a user does. */
export async function stepToFrame(page: Page, frame: number): Promise<void> {
  await page.locator('.strip-canvas').focus();
  if ((await page.locator('#app').getAttribute('data-playing')) === 'true') await page.keyboard.press(' ');
  await expect.poll(() => page.locator('#app').getAttribute('data-playing')).toBe('false');
  await page.keyboard.press('Home');
  while ((await currentFrame(page)) < frame) await page.keyboard.press('ArrowRight');
}
