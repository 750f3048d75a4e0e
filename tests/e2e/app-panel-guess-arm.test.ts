import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { currentFrame, openApp, openFile, stepToFrame, waitForReady, type AppSession } from './helpers/app.js';

/**
 * The explanation panel when an arm is replaced for the sensor's guess as shown: a KinectReader CSV
 * (tests/fixtures/make-guessed-hand.ts, a development yawn) in which the right hand rises to the mouth
 * while Kinect only infers its tip. The detector leaves the guessed tip out and does not flag the arm;
 * shown, the tip is at the mouth, so the arm plays the stored motion (src/pipeline/shown-guard.ts,
 * window-masks.ts). The panel names the guess, says why in words, and lists no joint as if a score had
 * flagged it.
 */
const ROOT = new URL('../../', import.meta.url).pathname;
const CSV = `${ROOT}tests/fixtures/guessed-hand.csv`;
const GUESS_FRAME = 62;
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

describe('explanation panel on an arm replaced for the sensor’s guess as shown', () => {
  it(`names the guess for the right arm at frame ${GUESS_FRAME}, with why in words and no flagging joint`, async () => {
    const page = s.page;
    await stepToFrame(page, GUESS_FRAME);
    expect(await currentFrame(page)).toBe(GUESS_FRAME);
    const arm = item('right_arm');
    expect(await arm.getAttribute('data-methods')).toBe('guess');
    expect(await arm.locator('.badge-guess').textContent()).toBe('Sensor guess');
    expect(await arm.locator('[data-testid=guess-why]').textContent()).toContain('only guesses part of this arm');
    expect(await arm.locator('.flag-joint').count()).toBe(0);
    expect(await page.locator('.bm-part[data-part=right_arm]').getAttribute('class')).toContain('flagged');
    // Nothing else is replaced for it.
    expect(await item('left_arm').count()).toBe(0);
    await page.screenshot({ path: '/tmp/decorum-e2e-guess-arm.png' });
  });

  it('made no request outside its origin', () => {
    expect(s.offOrigin).toEqual([]);
  });
});
