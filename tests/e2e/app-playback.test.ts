import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { currentFrame, openApp, waitForReady, type AppSession } from './helpers/app.js';
import { decodePng, pixelStats } from './helpers/png.js';

/**
 * The app on its default sample: it plays, the avatar is drawn, the keyboard drives playback, the
 * language switches, the URL keeps the place across a reload, and nothing leaves the origin.
 */
let s: AppSession;

beforeAll(async () => {
  s = await openApp();
  await waitForReady(s.page, 60);
});

afterAll(async () => {
  await s?.close();
});

describe('app playback', () => {
  it('opens on its default sample and plays', async () => {
    const key = await s.page.locator('#app').getAttribute('data-recording');
    expect(key).toMatch(/^sample:/);
    await s.page.waitForFunction(() => document.querySelector<HTMLElement>('#app')?.dataset.playing === 'true');
    const a = await currentFrame(s.page);
    await s.page.waitForTimeout(1500);
    const b = await currentFrame(s.page);
    expect(b).not.toBe(a);
    // The panel explains the current frame once it is scored.
    await expect
      .poll(() => s.page.locator('[data-testid=flags-summary]').getAttribute('data-state'))
      .toMatch(/live|flagged|idle/);
  });

  it('draws the avatar: the canvas is not blank', async () => {
    await s.page.waitForFunction(
      () => Number(document.querySelector<HTMLElement>('#app')?.dataset.stageDraws ?? 0) > 1,
    );
    const shot = await s.page.locator('[data-testid=stage-canvas]').screenshot();
    const stats = pixelStats(decodePng(shot));
    // A blank or single-colour canvas has a handful of colours and no contrast; the lit avatar, floor and
    // shadow give hundreds of colours and strong luminance variation.
    expect(stats.distinctColours).toBeGreaterThan(150);
    expect(stats.lumaStd).toBeGreaterThan(12);
    await s.page.screenshot({ path: '/tmp/decorum-e2e-playing.png' });
  });

  it('is driven by the keyboard: Space pauses, arrows step, Tab reaches the controls with visible focus', async () => {
    const page = s.page;
    await page.locator('body').click({ position: { x: 5, y: 5 } });
    if ((await page.locator('#app').getAttribute('data-playing')) === 'true') await page.keyboard.press('Space');
    await expect.poll(() => page.locator('#app').getAttribute('data-playing')).toBe('false');
    const f = await currentFrame(page);
    await page.keyboard.press('ArrowRight');
    expect(await currentFrame(page)).toBe(f + 1);
    await page.keyboard.press('Shift+ArrowLeft');
    expect(await currentFrame(page)).toBe(Math.max(0, f + 1 - 10));
    // The timeline is a slider: focus it and move with arrows.
    await page.locator('.strip-canvas').focus();
    const g = await currentFrame(page);
    await page.keyboard.press('ArrowRight');
    expect(await currentFrame(page)).toBe(g + 1);
    expect(await page.locator('.strip-canvas').getAttribute('aria-valuenow')).toBe(String(g + 1));
    // Tab order reaches the play button, and focus is visible on it.
    await page.locator('[data-action=next]').focus();
    await page.keyboard.press('Shift+Tab');
    const focused = await page.evaluate(() => document.activeElement?.getAttribute('data-action'));
    expect(focused).toBe('play');
    const outline = await page.evaluate(() => getComputedStyle(document.activeElement!).outlineStyle);
    expect(outline).not.toBe('none');
    await page.keyboard.press('Enter');
    await expect.poll(() => page.locator('#app').getAttribute('data-playing')).toBe('true');
  });

  it('switches to Japanese and back, every string from the dictionary', async () => {
    const page = s.page;
    await page.locator('[data-testid=lang-select]').selectOption('ja');
    await expect.poll(() => page.locator('#app').getAttribute('data-locale')).toBe('ja');
    expect(await page.locator('html').getAttribute('lang')).toBe('ja');
    expect(await page.locator('#bm-h').textContent()).toBe('ボディマップ');
    const label = await page.locator('[data-action=play]').getAttribute('aria-label');
    expect(['再生', '一時停止']).toContain(label);
    await page.screenshot({ path: '/tmp/decorum-e2e-ja.png' });
    await page.locator('[data-testid=lang-select]').selectOption('en');
    expect(await page.locator('#bm-h').textContent()).toBe('Body map');
  });

  it('keeps the sample and time in the URL, and a reload comes back there', async () => {
    const page = s.page;
    await page.keyboard.press('Escape');
    if ((await page.locator('#app').getAttribute('data-playing')) === 'true')
      await page.locator('[data-action=play]').click();
    await expect.poll(() => page.locator('#app').getAttribute('data-playing')).toBe('false');
    await page.locator('.strip-canvas').focus();
    await page.keyboard.press('Home');
    for (let i = 0; i < 3; i++) await page.keyboard.press('PageUp'); // 3 s
    const frame = await currentFrame(page);
    expect(frame).toBe(90);
    await expect.poll(() => new URL(page.url()).searchParams.get('t'), { timeout: 5000 }).toBe('3.00');
    const sample = new URL(page.url()).searchParams.get('sample');
    expect(sample).toBeTruthy();
    await page.reload();
    await waitForReady(page, 1);
    expect(new URL(page.url()).searchParams.get('sample')).toBe(sample);
    expect(await currentFrame(page)).toBe(90);
  });

  it('made no request outside its origin', () => {
    expect(s.offOrigin).toEqual([]);
    expect(s.requests.length).toBeGreaterThan(3);
  });
});
