import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { currentFrame, openApp, type AppSession } from './helpers/app.js';

/**
 * The corrected motion, judged, as the user sees it: on the default sample the panel names the clip's
 * worst output moment (from the judge's per-frame output score, computed in the worker) and its button
 * seeks there. Fails on any page or console error.
 */
let s: AppSession;

beforeAll(async () => {
  s = await openApp('?sample=receptionist&t=0', { viewport: { width: 1440, height: 900 } });
  await s.page.waitForFunction(
    () => document.querySelector<HTMLElement>('[data-testid=output-panel]')?.dataset.ready === 'true',
    null,
    { timeout: 240_000 },
  );
});

afterAll(async () => {
  await s?.close();
});

describe('output panel', () => {
  it('names the worst moment of the corrected motion and seeks to it', async () => {
    const page = s.page;
    const panel = page.locator('[data-testid=output-panel]');
    const worst = Number(await panel.getAttribute('data-worst-frame'));
    expect(Number.isInteger(worst)).toBe(true);
    expect(await currentFrame(page)).not.toBe(worst);
    expect(await page.locator('[data-testid=output-worst]').textContent()).toMatch(/^Worst moment: \d+:\d\d\.\d, /);
    // The measures behind it, as `decorum score` prints them.
    expect(await panel.locator('[data-testid=output-measures] tr[data-measure]').count()).toBe(5);
    // The evaluation view reports the same measures beside its confusion matrices.
    expect(await page.locator('[data-testid=eval-output] [data-testid=output-measures] tr[data-measure]').count()).toBe(
      5,
    );
    const button = page.locator('[data-testid=output-worst-seek]');
    expect(await button.isVisible()).toBe(true);
    await button.click();
    await expect.poll(() => currentFrame(page), { timeout: 10_000, interval: 50 }).toBe(worst);
    await page.screenshot({ path: '/tmp/decorum-e2e-output-worst.png' });
    expect(s.errors).toEqual([]);
  });

  it('draws the output score in its own timeline lane, and the lane names the measure under the pointer', async () => {
    const page = s.page;
    const strip = page.locator('.strip-canvas');
    const worst = Number(await page.locator('[data-testid=output-panel]').getAttribute('data-worst-frame'));
    await expect.poll(() => strip.getAttribute('data-output-lane'), { timeout: 10_000 }).toBe(String(worst));
    const box = (await strip.boundingBox())!;
    const gutter = Number(await strip.getAttribute('data-gutter'));
    const right = Number(await strip.getAttribute('data-pad-right'));
    const y = Number(await strip.getAttribute('data-output-lane-y'));
    const frames = Number(await strip.getAttribute('data-frames'));
    expect(frames).toBeGreaterThan(worst);
    const x = gutter + ((worst + 0.5) / frames) * (box.width - gutter - right);
    await page.mouse.move(box.x + x, box.y + y);
    await expect
      .poll(() => page.locator('.strip-readout').textContent(), { timeout: 5_000 })
      .toMatch(/ · Output \d+\.\d\d: /);
    await strip.screenshot({ path: '/tmp/decorum-e2e-output-lane.png' });
    expect(s.errors).toEqual([]);
  });

  it('says it in Japanese, and the evaluation view shows the measures beside the confusion matrix', async () => {
    const page = s.page;
    await page.locator('[data-testid=lang-select]').selectOption('ja');
    expect(await page.locator('[data-testid=output-worst]').textContent()).toMatch(/^最も悪い瞬間: \d+:\d\d\.\d、/);
    await page.locator('[data-testid=lang-select]').selectOption('en');
    await page.locator('[data-testid=eval-open]').click();
    const box = page.locator('[data-testid=eval-output]');
    expect(await box.getAttribute('data-ready')).toBe('true');
    expect(await box.locator('tr[data-measure=addedGestures] td.num').textContent()).toMatch(/^\d+$/);
    await page.screenshot({ path: '/tmp/decorum-e2e-output-eval.png' });
    expect(s.errors).toEqual([]);
  });
});
