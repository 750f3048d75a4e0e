/*
 * Kiosk mode (?kiosk=1) with the fake camera: full screen, no controls, the camera on by itself; idle
 * motion while nobody is in view and a smooth blend when the person steps in (the clip is 2 s of an
 * empty wall, then the man slides in; Chromium loops it); a hidden page releases the camera and says
 * so, and it comes back; a refused camera permission shows a clear state and the camera starts, with no
 * reload, once it is granted.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { encodePose } from '../../src/core/features/pose-features.js';
import { angleBetween, fromRotationVector } from '../../src/core/math/quat.js';
import type { Quat } from '../../src/core/math/quat.js';
import { FEATURE_SIZE, JOINT_COUNT } from '../../src/core/skeleton/joints.js';
import { openLiveApp, waitForPhase, type LiveSession } from '../fixtures/camera/chromium.js';
import { personVideo } from '../fixtures/camera/person-video.js';
import { decodePng, pixelStats } from './helpers/png.js';

/** The 25 joint rotations of frame k of a features array. */
function fromRotations(f: ArrayLike<number>, k: number): Quat[] {
  return Array.from({ length: JOINT_COUNT }, (_, j) =>
    fromRotationVector([f[k * 75 + j * 3]!, f[k * 75 + j * 3 + 1]!, f[k * 75 + j * 3 + 2]!]),
  );
}

// A small screen keeps the software renderer of a headless machine from starving pose estimation.
const VIEWPORT = { width: 800, height: 500 };
let s: LiveSession;

beforeAll(async () => {
  s = await openLiveApp(inject('appUrl'), '?kiosk=1&delegate=cpu', { video: personVideo(), viewport: VIEWPORT });
});

afterAll(async () => {
  await s?.close();
});

describe('kiosk', () => {
  it('comes up full screen with no controls, and the camera starts by itself', async () => {
    await waitForPhase(s.page, 'running');
    const page = s.page;
    const visibleControls = await page.locator('button:visible, select:visible, input:visible, a:visible').count();
    expect(visibleControls).toBe(0);
    const box = await page.locator('[data-testid=stage-canvas]').boundingBox();
    expect(box).toEqual({ x: 0, y: 0, width: VIEWPORT.width, height: VIEWPORT.height });
    expect(await page.locator('.topbar').isVisible()).toBe(false);
    expect(await page.locator('[data-testid=live-stats]').isVisible()).toBe(false);
    // The avatar is drawn (not a blank page).
    await expect
      .poll(async () => pixelStats(decodePng(await page.screenshot())).distinctColours, { timeout: 30_000 })
      .toBeGreaterThan(150);
    await page.screenshot({ path: '/tmp/decorum-e2e-kiosk.png' });
  });

  // The pops this once measured (1.1-1.6 rad a frame) were webcam estimates jumping while he was in
  // view (a held estimate catching up after a stall, a flipped wrist); the live pipeline's LIVE_BLEND
  // now blends over them, and times the step-in blend (tests/unit/pipeline/run.test.ts).
  it('plays idle motion while nobody is in view and blends to the person who steps in', async () => {
    // Wait for a step-in: a run of frames without anyone, then frames with him.
    const found = await s.page.waitForFunction(
      () => {
        const w = window.decorumLive!.live.window!;
        for (let f = 15; f + 45 < w.length; f++) {
          let before = true;
          for (let k = f - 15; k < f; k++) before &&= w.recording.present[k] === 0;
          let after = true;
          for (let k = f; k < f + 45; k++) after &&= w.recording.present[k] === 1;
          if (before && after) return f;
        }
        return false;
      },
      null,
      { timeout: 200_000, polling: 500 },
    );
    const at = (await found.jsonValue()) as number;
    const w = await s.page.evaluate((f) => {
      const win = window.decorumLive!.live.window!;
      const from = f - 15;
      const to = f + 45;
      return {
        idle: Array.from(win.track.idle.subarray(from, to)),
        features: Array.from(win.track.features.subarray(from * 75, to * 75)),
        input: Array.from(win.recording.positions.subarray(from * 75, to * 75)),
      };
    }, at);
    // Nobody: the pipeline's idle fallback drives the avatar; with him in view it follows him.
    expect(w.idle.slice(0, 15).every((v) => v === 1)).toBe(true);
    expect(w.idle.slice(15, 45).some((v) => v === 0)).toBe(true);
    // The idle motion moves (it is motion, not a frozen pose).
    let idleMotion = 0;
    for (let k = 1; k < 15; k++)
      for (let c = 0; c < FEATURE_SIZE; c++)
        idleMotion = Math.max(idleMotion, Math.abs(w.features[k * 75 + c]! - w.features[(k - 1) * 75 + c]!));
    expect(idleMotion).toBeGreaterThan(0);
    // The step-in is a blend, not a jump: no feature changes by more than 0.5 rad in one frame.
    const steps: number[] = [];
    for (let k = 1; k < 60; k++) {
      const a = fromRotations(w.features, k - 1);
      const b = fromRotations(w.features, k);
      steps.push(Math.max(...a.map((q, j) => angleBetween(q, b[j]!))));
    }
    // ... and it closes in on him: the mean joint angle between the avatar and his pose shrinks.
    const gapAt = (k: number): number => {
      const f = new Float64Array(FEATURE_SIZE);
      encodePose(w.input.slice(k * 75, (k + 1) * 75), f);
      const person = fromRotations(Array.from(f), 0);
      const shown = fromRotations(w.features, k);
      return person.reduce((sum, q, j) => sum + angleBetween(q, shown[j]!), 0) / JOINT_COUNT;
    };
    const gaps = [15, 30, 45, 59].map(gapAt);
    console.log(
      `step-in: largest joint step ${Math.max(...steps).toFixed(3)} rad; mean gap to him ${gaps.map((g) => g.toFixed(3)).join(' -> ')} rad`,
    );
    expect(Math.max(...steps)).toBeLessThan(0.5);
    expect(gaps[3]!).toBeLessThan(gaps[0]! * 0.8);
  });

  it('releases the camera while the page is hidden, says so, and takes it back when visible', async () => {
    const page = s.page;
    const setVisibility = (state: 'hidden' | 'visible'): Promise<void> =>
      page.evaluate((v) => {
        Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => v });
        Object.defineProperty(document, 'hidden', { configurable: true, get: () => v === 'hidden' });
        document.dispatchEvent(new Event('visibilitychange'));
      }, state);
    await setVisibility('hidden');
    await waitForPhase(page, 'hidden', 10_000);
    expect(await page.locator('[data-testid=live-banner-text]').textContent()).toMatch(
      /Paused while the page is hidden/,
    );
    await setVisibility('visible');
    await waitForPhase(page, /running|loading/, 30_000);
    expect(await page.locator('[data-testid=live-banner]').isHidden()).toBe(true);
  });

  it("stops MediaPipe's usage logger in the worker (it posts after a minute): nothing reaches the network", async () => {
    // MediaPipe Tasks flushes usage logs to a Google endpoint every 60 s; the worker's guard refuses it.
    await expect
      .poll(() => s.page.evaluate(() => window.decorumLive!.stats().blockedRequests), {
        timeout: 150_000,
        interval: 2000,
      })
      .toBeGreaterThan(0);
    expect(s.offOrigin).toEqual([]);
  });
});

describe('kiosk without camera permission', () => {
  it('says the camera is blocked, and starts it without a reload once it is allowed', async () => {
    const d = await openLiveApp(inject('appUrl'), '?kiosk=1&delegate=cpu', {
      video: personVideo(),
      viewport: VIEWPORT,
      camera: 'prompt-denied',
    });
    try {
      await waitForPhase(d.page, 'denied', 60_000);
      expect(await d.page.locator('[data-testid=live-banner-text]').textContent()).toMatch(/Camera access is blocked/);
      await d.page.evaluate(() => {
        (window as unknown as { notReloaded: boolean }).notReloaded = true;
      });
      await d.context.grantPermissions(['camera'], { origin: d.origin });
      await waitForPhase(d.page, /running|loading/, 60_000);
      expect(await d.page.evaluate(() => (window as unknown as { notReloaded?: boolean }).notReloaded)).toBe(true);
    } finally {
      await d.close();
    }
  });
});
