import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { currentFrame, openApp, openFile, stepToFrame, waitForReady, type AppSession } from './helpers/app.js';

/**
 * The explanation panel when the legs are replaced for the sensor's guess, not for a score: a real
 * KinectReader CSV (tests/fixtures/make-guessed-crossing.ts) in which the operator begins to cross the legs
 * while Kinect guesses the ankle behind. From its frame 50 both legs show the stored motion until the
 * detector can judge them (legs-guard.ts); the panel names the guess, says why in words, and lists no
 * joint as if a score had flagged them.
 */
const ROOT = new URL('../../', import.meta.url).pathname;
const CSV = `${ROOT}tests/fixtures/guessed-crossing.csv`;
const GUESS_FRAME = 51;
let s: AppSession;

beforeAll(async () => {
  s = await openApp('', { viewport: { width: 1440, height: 900 } });
  await waitForReady(s.page, 30);
  await openFile(s.page, CSV);
});

afterAll(async () => {
  await s?.close();
});

const item = (part: string) => s.page.locator(`[data-testid=flag-list] > li[data-part=${part}]`);

describe('explanation panel on legs replaced for the sensor’s guess', () => {
  it(`names the guess for both legs at frame ${GUESS_FRAME}, with why in words and no flagging joint`, async () => {
    const page = s.page;
    await stepToFrame(page, GUESS_FRAME);
    expect(await currentFrame(page)).toBe(GUESS_FRAME);
    for (const leg of ['left_leg', 'right_leg']) {
      expect(await item(leg).getAttribute('data-methods')).toBe('guess');
      expect(await item(leg).locator('.badge-guess').textContent()).toBe('Sensor guess');
      expect(await item(leg).locator('[data-testid=guess-why]').textContent()).toContain('only guesses a leg');
      expect(await item(leg).locator('.flag-joint').count()).toBe(0);
      expect(await page.locator(`.bm-part[data-part=${leg}]`).getAttribute('class')).toContain('flagged');
    }
    // The head, flagged by the autoencoder in the same frames, still reads as the method's.
    expect(await item('head').getAttribute('data-methods')).toBe('proposed');
    await page.screenshot({ path: '/tmp/decorum-e2e-guess.png' });
  });

  it('shows a method’s flag, not the guess, once the detector judges the legs', async () => {
    const page = s.page;
    while ((await currentFrame(page)) < 60) await page.keyboard.press('ArrowRight');
    expect(await item('left_leg').getAttribute('data-methods')).toContain('proposed');
    expect(await item('left_leg').locator('[data-testid=guess-why]').count()).toBe(0);
    // The legs contact, its threshold at the calibration's floor, reads no more than "over 1,000×"; its
    // raw numbers stay in the tooltip.
    const chip = item('left_leg').locator('[data-testid=flag-ratio]').first();
    expect(await chip.textContent()).toBe('over 1,000× threshold');
    expect(
      Number(await chip.getAttribute('data-score')) / Number(await chip.getAttribute('data-threshold')),
    ).toBeGreaterThan(1000);
    await page.screenshot({ path: '/tmp/decorum-e2e-guess-detected.png' });
  });

  it('made no request outside its origin', () => {
    expect(s.offOrigin).toEqual([]);
  });
});
