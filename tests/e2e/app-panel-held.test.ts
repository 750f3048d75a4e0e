import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { currentFrame, openApp, waitForScoringDone, type AppSession } from './helpers/app.js';

/**
 * The explanation panel on parts a method still holds replaced while none of their joints is over its
 * threshold. In the generated cross-legs sample the operator is lost for 0.9 s (6.70-7.57 s) while the legs
 * are crossed: the gap is bridged, nothing in it is measured, so no score flags anything, and from frame 215
 * to 220 the legs stay replaced under the method that flagged them. The panel says why in words, and lists
 * no joint as the reason: a limb root never flags, and nothing there scores.
 */
const HELD_FRAME = 216;
let s: AppSession;

beforeAll(async () => {
  s = await openApp(`?sample=cross-legs&t=${(HELD_FRAME / 30).toFixed(3)}`, { viewport: { width: 1440, height: 900 } });
  await waitForScoringDone(s.page);
});

afterAll(async () => {
  await s?.close();
});

const item = (part: string) => s.page.locator(`[data-testid=flag-list] > li[data-part=${part}]`);

describe('explanation panel on legs held replaced', () => {
  it(`says why both legs are still replaced at frame ${HELD_FRAME}, and names no joint over its threshold`, async () => {
    const page = s.page;
    expect(await currentFrame(page)).toBe(HELD_FRAME);
    for (const leg of ['left_leg', 'right_leg']) {
      expect(await item(leg).getAttribute('data-methods')).toContain('proposed');
      expect(await item(leg).locator('[data-testid=held-why]').textContent()).toContain('crossed legs stay replaced');
      expect(await item(leg).locator('.flag-joint').count()).toBe(0);
    }
    await page.screenshot({ path: '/tmp/decorum-e2e-held.png' });
  });

  it('says nothing of a hold for a part whose joints flag it', async () => {
    const page = s.page;
    // 1 s earlier the crossing itself is flagged: its joints are over their thresholds.
    while ((await currentFrame(page)) > HELD_FRAME - 30) await page.keyboard.press('ArrowLeft');
    const parts = await page.locator('[data-testid=flag-list] > li').count();
    expect(parts).toBeGreaterThan(0);
    expect(await page.locator('[data-testid=flag-list] [data-testid=held-why]').count()).toBe(0);
  });

  it('made no request outside its origin', () => {
    expect(s.offOrigin).toEqual([]);
  });
});
