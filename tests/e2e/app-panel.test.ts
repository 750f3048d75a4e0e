import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { currentFrame, openApp, waitForScoringDone, type AppSession } from './helpers/app.js';

/**
 * The explanation panel against the real models and pipeline, on the default sample (a generated
 * receptionist with a right-hand nose scratch; its label file says when): during the scratch the panel
 * shows the scratching arm flagged by the proposed method with a segment selected, afterwards the arm is
 * live again; a settings change re-scores and the panel follows.
 */
const ROOT = new URL('../../', import.meta.url).pathname;
interface Entry {
  id: string;
  file: string;
  labels?: string;
  default?: boolean;
}
interface Seg {
  start: number;
  end: number;
  parts?: string[];
  note?: string;
}

const index = JSON.parse(readFileSync(`${ROOT}public/samples/index.json`, 'utf8')) as { samples: Entry[] };
const sample = index.samples.find((s) => s.default) ?? index.samples[0]!;
const labels = JSON.parse(readFileSync(`${ROOT}public/samples/${sample.labels}`, 'utf8')) as {
  fps: number;
  segments: Seg[];
};
const segs = [...labels.segments].sort((a, b) => a.start - b.start);
const scratch = segs.find((s) => /nose/i.test(s.note ?? ''))!;
const arm = scratch.parts?.[0] ?? 'right_arm';
const next = segs.find((s) => s.start > scratch.end);
// Well inside the scratch (after the hand has arrived), and after it with time for the arm to come back.
const during = Math.round((scratch.start + scratch.end) / 2);
const after = Math.min(scratch.end + 45, next ? Math.round((scratch.end + next.start) / 2) : scratch.end + 45);

let s: AppSession;

beforeAll(async () => {
  s = await openApp(`?sample=${sample.id}&t=${(during / labels.fps).toFixed(2)}`, {
    viewport: { width: 1440, height: 900 },
  });
  await waitForScoringDone(s.page);
});

afterAll(async () => {
  await s?.close();
});

const flaggedParts = (): Promise<string[]> =>
  s.page
    .locator('[data-testid=flag-list] > li')
    .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.part ?? ''));

describe('explanation panel on the nose scratch', () => {
  it(`shows the scratching arm flagged and a segment selected during the scratch (frame ${during})`, async () => {
    expect(await currentFrame(s.page)).toBe(during);
    expect(await flaggedParts()).toContain(arm);
    const item = s.page.locator(`[data-testid=flag-list] > li[data-part=${arm}]`);
    expect(await item.getAttribute('data-methods')).toContain('proposed');
    expect(await item.locator('.flag-joint').count()).toBeGreaterThan(0);
    // The hand tip is scored by its face proximity: the panel says so in words.
    expect(await item.locator('[data-testid=contact-hint][data-kind=face]').first().textContent()).toBe(
      'hand at the face',
    );
    expect(await s.page.locator('[data-testid=segment]').getAttribute('data-segment')).toBeTruthy();
    expect(await s.page.locator(`.bm-part[data-part=${arm}]`).getAttribute('class')).toContain('flagged');
    expect(await s.page.locator('[data-testid=stage-status]').getAttribute('data-state')).toBe('flagged');
    // A limb root is drawn faded and says why its score never flags its limb; a knee is not.
    const hip = s.page.locator('.bm-dot[data-joint=HipLeft]');
    expect(await hip.getAttribute('class')).toContain('bm-root');
    expect(await hip.locator('title').textContent()).toContain('never flags the limb');
    expect(await s.page.locator('.bm-dot[data-joint=KneeLeft]').getAttribute('class')).not.toContain('bm-root');
    await s.page.screenshot({ path: '/tmp/decorum-e2e-nose-scratch.png' });
  });

  it(`shows the arm live again afterwards (frame ${after})`, async () => {
    await s.page.locator('.strip-canvas').focus();
    for (let f = await currentFrame(s.page); f < after; f += 10) await s.page.keyboard.press('Shift+ArrowRight');
    while ((await currentFrame(s.page)) > after) await s.page.keyboard.press('ArrowLeft');
    expect(await currentFrame(s.page)).toBe(after);
    expect(await flaggedParts()).not.toContain(arm);
    expect(await s.page.locator(`.bm-part[data-part=${arm}]`).getAttribute('class')).not.toContain('flagged');
  });

  it('re-scores when the method changes, and the panel follows', async () => {
    const page = s.page;
    await page.locator('.strip-canvas').focus();
    while ((await currentFrame(page)) > during) await page.keyboard.press('Shift+ArrowLeft');
    while ((await currentFrame(page)) < during) await page.keyboard.press('ArrowRight');
    expect(await flaggedParts()).toContain(arm);
    const t0 = Date.now();
    await page.locator('label[for=method-baseline]').click();
    // The baseline judges tracking, not manners: a well-tracked nose scratch is not its to flag.
    await expect.poll(async () => (await flaggedParts()).includes(arm), { timeout: 60_000, interval: 100 }).toBe(false);
    const followed = Date.now() - t0;
    await waitForScoringDone(page, 120_000);
    const whole = Date.now() - t0;
    console.log(`re-score after a method change: panel followed in ${followed} ms, whole recording in ${whole} ms`);
    await page.locator('label[for=method-proposed]').click();
    await expect.poll(async () => (await flaggedParts()).includes(arm), { timeout: 60_000, interval: 100 }).toBe(true);
  });

  it('made no request outside its origin', () => {
    expect(s.offOrigin).toEqual([]);
  });
});
