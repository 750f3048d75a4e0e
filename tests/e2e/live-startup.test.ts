/*
 * The store screen's first minute, with Chromium's own fake camera (a test pattern: nobody in view) and
 * the models and the pose model held back on the way (a slow, busy start):
 * - the avatar plays its idle motion at once, before any model has arrived;
 * - the camera is running and no estimate comes back while pose estimation loads: that is no stall, so
 *   the screen never says "The camera was disconnected";
 * - in kiosk mode a replaced part is never outlined or tinted (that is for staff); elsewhere the outline
 *   is a setting, on by default, and remembered;
 * - no page error and no console error at all, MediaPipe's start-up lines included: they are the
 *   library's, and go to info / warn marked "[MediaPipe]".
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import type { BrowserContext, ConsoleMessage, Page } from 'playwright-core';
import { CHROMIUM_VIDEOFRAME, openLiveApp, waitForPhase, type LiveSession } from '../fixtures/camera/chromium.js';
import { decodePng } from './helpers/png.js';

const VIEWPORT = { width: 800, height: 500 };
/** Longer than the camera's 10 s stall limit: before the fix the screen said "disconnected" here. */
const HOLD_MS = 14_000;

/**
 * Models and pose model arrive late: at least HOLD_MS after they were asked for, and not before `until`
 * (the test says when). The phases the root element goes through are recorded.
 */
const slowStart =
  (until: Promise<void>) =>
  async (context: BrowserContext): Promise<void> => {
    await context.route(/\/models\/|pose_landmarker_full\.task$/, async (route) => {
      await Promise.all([until, new Promise((r) => setTimeout(r, HOLD_MS))]);
      await route.fallback().catch(() => undefined);
    });
    await context.addInitScript(() => {
      const w = window as unknown as { phases: string[]; navStart: number };
      w.phases = [];
      new MutationObserver(() => {
        const p = document.querySelector<HTMLElement>('#app')?.dataset.live;
        if (p && w.phases.at(-1) !== p) w.phases.push(p);
      }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-live'] });
    });
  };

/** Pixels of the replaced-part outline colour (HIGHLIGHT_COLOR, #ff9f2e) in a screenshot. */
async function orangePixels(page: Page): Promise<number> {
  const img = decodePng(await page.screenshot());
  let n = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    const r = img.data[i]!;
    const g = img.data[i + 1]!;
    const b = img.data[i + 2]!;
    if (r > 225 && g > 125 && g < 185 && b < 95) n++;
  }
  return n;
}

type Bones = {
  bones: Record<string, [number, number, number, number]>;
  highlighted: string[];
  outlined: string[];
  outlines: boolean;
};
const inspect = (page: Page): Promise<Bones> => page.evaluate(() => window.decorumLive!.inspect() as Bones);
/** Waits until the stage has been drawn `n` more times (a busy software renderer takes a second a frame). */
async function draws(page: Page, n: number): Promise<void> {
  const count = (): Promise<number> =>
    page.evaluate(() => Number(document.querySelector<HTMLElement>('#app')?.dataset.stageDraws ?? 0));
  const from = await count();
  await expect.poll(count, { timeout: 30_000, interval: 100 }).toBeGreaterThanOrEqual(from + n);
}
const maxBoneChange = (a: Bones, b: Bones): number =>
  Math.max(...Object.keys(a.bones).map((k) => Math.max(...a.bones[k]!.map((v, i) => Math.abs(v - b.bones[k]![i]!)))));

describe('kiosk start-up (models and pose model held back)', () => {
  let s: LiveSession;
  const library: string[] = [];
  let release = (): void => {};
  const released = new Promise<void>((r) => {
    release = r;
  });

  beforeAll(async () => {
    s = await openLiveApp(inject('appUrl'), '?kiosk=1&delegate=cpu', {
      viewport: VIEWPORT,
      beforeOpen: slowStart(released),
    });
    s.page.on('console', (m: ConsoleMessage) => {
      if (m.text().startsWith('[MediaPipe]')) library.push(`${m.type()}: ${m.text()}`);
    });
  });

  afterAll(async () => {
    await s?.close();
  });

  it("plays the avatar's idle motion at once, before any model has arrived", async () => {
    const page = s.page;
    await page.waitForFunction(() => window.decorumLive?.inspect() != null, null, { timeout: 30_000 });
    await draws(page, 1);
    const a = await inspect(page);
    await draws(page, 2);
    const b = await inspect(page);
    // Nothing came from the pipeline yet: the live window is empty, the models are still on the way.
    expect(await page.evaluate(() => window.decorumLive!.live.window!.length)).toBe(0);
    expect(maxBoneChange(a, b)).toBeGreaterThan(0.002);
    release();
    await page.screenshot({ path: '/tmp/decorum-e2e-kiosk-start.png' });
    const at = await page.evaluate(() => performance.now());
    console.log(
      `kiosk: avatar seen in idle motion ${(at / 1000).toFixed(1)} s after navigation (models still held back)`,
    );
  });

  it('never outlines or tints a replaced part on the kiosk screen', async () => {
    const page = s.page;
    const before = await orangePixels(page);
    await page.evaluate(() => window.decorumLive!.highlight(['right_arm', 'left_arm']));
    await draws(page, 2);
    const info = await inspect(page);
    expect(info.highlighted).toEqual(['right_arm', 'left_arm']);
    expect(info.outlines).toBe(false);
    expect(info.outlined).toEqual([]);
    expect((await orangePixels(page)) - before).toBeLessThan(20);
    await page.evaluate(() => window.decorumLive!.highlight([]));
  });

  it('says nothing about a disconnected camera while pose estimation loads, then runs', async () => {
    const page = s.page;
    release();
    await waitForPhase(page, 'running', 180_000);
    const phases = await page.evaluate(() => (window as unknown as { phases: string[] }).phases);
    console.log(`kiosk phases: ${phases.join(' -> ')}`);
    expect(phases).toContain('loading');
    expect(phases).not.toContain('lost');
    // A few seconds of estimates (the test pattern: nobody), still fine.
    await page.waitForTimeout(4000);
    expect(await page.evaluate(() => (window as unknown as { phases: string[] }).phases.includes('lost'))).toBe(false);
    expect(await page.locator('[data-testid=live-banner]').isHidden()).toBe(true);
  });

  it("keeps the console's error channel clean: MediaPipe's own lines are marked and not errors", () => {
    console.log(`MediaPipe lines:\n  ${library.join('\n  ')}`);
    expect(library.some((l) => /^info: \[MediaPipe\] INFO: Created TensorFlow Lite XNNPACK delegate/.test(l))).toBe(
      true,
    );
    expect(library.filter((l) => l.startsWith('error'))).toEqual([]);
    // The one line the app does not cause, matched exactly: Chromium's MediaStreamTrackProcessor
    // leaves a frame of its own unclosed when a processor's track ends (CHROMIUM_VIDEOFRAME in
    // tests/fixtures/camera/chromium.ts; shown with none of our code by tests/fixtures/camera/videoframe-leak/).
    expect(s.errors.filter((e) => e !== CHROMIUM_VIDEOFRAME)).toEqual([]);
    expect(s.offOrigin).toEqual([]);
  });
});

describe('live view outside kiosk: the outline is a setting', () => {
  it('outlines replaced parts by default, stops when switched off, and remembers it', async () => {
    // The models never arrive here: no scored frame ever sets the stage's highlight but the test.
    const s = await openLiveApp(inject('appUrl'), '?live=1&delegate=cpu', {
      viewport: { width: 1280, height: 800 },
      beforeOpen: slowStart(new Promise(() => {})),
    });
    try {
      const page = s.page;
      await page.waitForFunction(() => window.decorumLive?.inspect() != null, null, { timeout: 30_000 });
      const toggle = page.locator('[data-testid=outline-toggle]');
      expect(await toggle.isChecked()).toBe(true);
      await draws(page, 1);
      const before = await orangePixels(page);
      await page.evaluate(() => window.decorumLive!.highlight(['right_arm']));
      await draws(page, 2);
      expect((await inspect(page)).outlined).toEqual(['right_arm']);
      expect((await orangePixels(page)) - before).toBeGreaterThan(80);
      await toggle.click();
      await draws(page, 2);
      expect((await inspect(page)).outlined).toEqual([]);
      expect((await orangePixels(page)) - before).toBeLessThan(20);
      await page.reload();
      await page.waitForFunction(() => window.decorumLive?.inspect() != null, null, { timeout: 30_000 });
      expect(await page.locator('[data-testid=outline-toggle]').isChecked()).toBe(false);
      expect((await inspect(page)).outlines).toBe(false);
      expect(s.errors).toEqual([]);
    } finally {
      await s.close();
    }
  });
});
