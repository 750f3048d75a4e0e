import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { currentFrame, openApp, waitForScoringDone, type AppSession } from './helpers/app.js';

/**
 * The annotator's desk at 1440x900 on the receptionist sample: the stage stays large in label mode, the
 * sample opens with the labels it ships with (a lane, the list, and Evaluate... uses them), every
 * annotator's ranges are a named lane with their parts and notes, a range's edge drags on the timeline,
 * the timeline zooms down to single frames, and the ELAN export says how ELAN opens it.
 */
let s: AppSession;
const POLL = { timeout: 60_000 };
const attr = (page: Page, name: string): Promise<string | null> => page.locator('#app').getAttribute(name);

async function labelMode(page: Page): Promise<void> {
  const card = page.locator('.card-labels');
  if ((await card.getAttribute('data-enabled')) !== 'true') await page.locator('.label-toggle').click();
  await page.locator('body').click({ position: { x: 3, y: 3 } });
  if ((await attr(page, 'data-playing')) === 'true') await page.keyboard.press('Space');
  await page.waitForFunction(() => document.querySelector<HTMLElement>('#app')?.dataset.playing === 'false');
}

const ownRanges = (page: Page): Promise<string[]> =>
  page
    .locator('.lane[data-kind=mine] .lane-range')
    .evaluateAll((els) => els.map((e) => `${e.getAttribute('data-start')}-${e.getAttribute('data-end')}`));

beforeAll(async () => {
  s = await openApp('?sample=receptionist&t=1', { viewport: { width: 1440, height: 900 } });
  s.page.setDefaultTimeout(90_000);
  await waitForScoringDone(s.page);
  await labelMode(s.page);
});

afterAll(async () => {
  await s?.close();
});

describe("the annotator's desk", () => {
  it('keeps the stage large in label mode', async () => {
    const stage = (await s.page.locator('.stage-area').boundingBox())!;
    expect(stage.height).toBeGreaterThan(380);
    // The label tools are on screen without scrolling the page.
    const card = (await s.page.locator('.card-labels').boundingBox())!;
    expect(card.y).toBeLessThan(200);
    await s.page.screenshot({ path: '/tmp/decorum-e2e-label-desk.png' });
  });

  it('opens a built-in sample with the labels it ships with, and evaluates against them', async () => {
    const page = s.page;
    const lane = page.locator('.lane[data-kind=sample]');
    await expect.poll(() => lane.locator('.lane-range').count(), POLL).toBe(2);
    expect(await lane.locator('.lane-name').textContent()).toBe('synth (sample)');
    const title = await lane.locator('.lane-range').first().getAttribute('title');
    expect(title).toBe('synth (sample) · 0:12.0–0:16.0 · Right arm · nose scratching, right hand');
    // In the list too, with whose they are.
    const row = page.locator('[data-testid=label-others] li').first();
    expect(await row.textContent()).toContain('nose scratching, right hand');
    await page.locator('[data-testid=eval-open]').click();
    const dialog = page.locator('[data-testid=eval-dialog]');
    await expect.poll(() => dialog.getAttribute('data-ready'), POLL).toBe('true');
    expect(await dialog.getAttribute('data-against')).toBe('sample');
    expect(await dialog.locator('.eval-status').textContent()).toMatch(
      /^Against the labels the sample ships with \(synth\): 241 of 1200 frames/,
    );
    const data = JSON.parse((await dialog.getAttribute('data-eval'))!) as Record<string, { recall: number | null }>;
    expect(data.proposed!.recall).toBeGreaterThan(0.5);
    await page.locator('[data-testid=eval-close]').click();
  });

  it('shows your ranges as a named lane with their parts and notes', async () => {
    const page = s.page;
    await page.keyboard.press('Home');
    for (let i = 0; i < 3; i++) await page.keyboard.press('Shift+F'); // 30
    await page.keyboard.press('4'); // right arm for the next marks
    await page.keyboard.down('l');
    for (let i = 0; i < 3; i++) await page.keyboard.press('Shift+F'); // 60
    await page.keyboard.up('l');
    expect(await ownRanges(page)).toEqual(['30-61']);
    await page.keyboard.press('Shift+D');
    await page.keyboard.press('n');
    await page.keyboard.type('touches hair');
    await page.keyboard.press('Enter');
    const mine = page.locator('.lane[data-kind=mine]');
    expect(await mine.locator('.lane-name').textContent()).toBe('You');
    await expect
      .poll(() => mine.locator('.lane-range').getAttribute('title'))
      .toBe('You · 0:01.0–0:02.0 · Right arm · touches hair');
    expect(await page.locator('.label-list li .label-row-note').first().textContent()).toBe('touches hair');
    // Your own labels are now the ones evaluated.
    await page.locator('[data-testid=eval-open]').click();
    await expect.poll(() => page.locator('[data-testid=eval-dialog]').getAttribute('data-against')).toBe('mine');
    await page.locator('[data-testid=eval-close]').click();
  });

  it("drags a range's edge on the timeline, one undo step", async () => {
    const page = s.page;
    const box = page.locator('.lane[data-kind=mine] .lane-range').first();
    const end = (await box.locator('.lane-edge[data-edge=end]').boundingBox())!;
    const pxPerFrame = await page.evaluate(() => {
      const lanes = document.querySelector<HTMLElement>('[data-testid=label-lanes]')!;
      return parseFloat(lanes.style.getPropertyValue('--lane-w')) / 1199;
    });
    const y = end.y + end.height / 2;
    await page.mouse.move(end.x + end.width / 2, y);
    await page.mouse.down();
    await page.mouse.move(end.x + end.width / 2 + 20 * pxPerFrame, y, { steps: 4 });
    await page.mouse.up();
    await expect.poll(() => ownRanges(page)).toEqual(['30-81']);
    // The start edge stops one frame short of the end.
    const start = (await page.locator('.lane[data-kind=mine] .lane-edge[data-edge=start]').boundingBox())!;
    await page.mouse.move(start.x + 2, y);
    await page.mouse.down();
    await page.mouse.move(start.x + 400, y, { steps: 4 });
    await page.mouse.up();
    await expect.poll(() => ownRanges(page)).toEqual(['80-81']);
    await page.keyboard.press('Control+z');
    await expect.poll(() => ownRanges(page)).toEqual(['30-81']);
    await page.keyboard.press('Control+z');
    await expect.poll(() => ownRanges(page)).toEqual(['30-61']);
  });

  it('zooms the timeline with + and - and the wheel, down to single frames', async () => {
    const page = s.page;
    const canvas = page.locator('.strip-canvas');
    await page.locator('body').click({ position: { x: 3, y: 3 } });
    await page.keyboard.press('Home');
    for (let i = 0; i < 30; i++) await page.keyboard.press('Shift+F');
    for (let i = 0; i < 3; i++) await page.keyboard.press('f'); // 303
    for (let i = 0; i < 20; i++) await page.keyboard.press('+');
    await expect.poll(() => canvas.getAttribute('data-window')).toMatch(/^\d+(\.\d+)?:6$/);
    const [start, span] = (await canvas.getAttribute('data-window'))!.split(':').map(Number) as [number, number];
    expect(start).toBeLessThanOrEqual(303);
    expect(start + span).toBeGreaterThanOrEqual(303);
    // A frame is a block you can point at: clicking the middle of a frame's place goes to that frame.
    const cb = (await canvas.boundingBox())!;
    const x0 = cb.x + 92;
    const w = cb.width - 92 - 10;
    const target = Math.ceil(start) + 2;
    await page.mouse.click(x0 + ((target - start) / span) * w, cb.y + 30);
    expect(await currentFrame(page)).toBe(target);
    await page.screenshot({ path: '/tmp/decorum-e2e-label-zoomed.png' });
    await page.keyboard.press('0');
    await expect.poll(() => canvas.getAttribute('data-window')).toBe('0:1199');
    await page.mouse.move(cb.x + cb.width / 2, cb.y + 60);
    await page.mouse.wheel(0, -300);
    await expect.poll(async () => Number((await canvas.getAttribute('data-window'))!.split(':')[1])).toBeLessThan(400);
    await page.keyboard.press('-');
    await page.keyboard.press('0');
  });

  it('exports an .eaf that names no media ELAN cannot play and says how to open it', async () => {
    const page = s.page;
    const [d] = await Promise.all([page.waitForEvent('download'), page.locator('[data-export=eaf]').click()]);
    const text = readFileSync((await d.path())!, 'utf8');
    expect(text).not.toContain('MEDIA_DESCRIPTOR');
    expect(text).toMatch(/<!--[\s\S]*receptionist\.json[\s\S]*not a video[\s\S]*Linked Files[\s\S]*-->/);
  });

  it('had no page or console error and made no request outside its origin', () => {
    expect(s.errors).toEqual([]);
    expect(s.offOrigin).toEqual([]);
  });
});
