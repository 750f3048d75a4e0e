import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { parseLabelFile } from '../../src/labels/label-file.js';
import { parseSettings } from '../../src/pipeline/settings.js';
import { currentFrame, openApp, waitForScoringDone, type AppSession } from './helpers/app.js';

/**
 * The evaluation view against the CLI: labels painted while playing, exported, and `decorum eval` on the
 * export gives the numbers the view shows; a threshold picked in the view becomes the pipeline setting,
 * and the exported settings give the CLI the same operating point. Needs the trained models, which are
 * committed: a built app without them fails here, it never skips.
 */
const root = new URL('../..', import.meta.url).pathname;
const FILE = `${root}public/samples/labanotation/Ges01_wavehand.csv`;
const KEY = 'file:Ges01_wavehand.csv:156';
const FIELDS = [
  'tp',
  'fp',
  'tn',
  'fn',
  'recall',
  'precision',
  'accuracy',
  'auc',
  'threshold',
  'frames',
  'skipped',
] as const;
const dir = mkdtempSync(join(tmpdir(), 'decorum-label-eval-'));
let s: AppSession;

function cli(...args: string[]): Record<string, unknown> {
  const r = spawnSync('npx', ['tsx', 'src/cli/decorum.ts', ...args], { cwd: root, encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`decorum ${args.join(' ')}: exit ${r.status}: ${r.stderr}`);
  return JSON.parse(r.stdout) as Record<string, unknown>;
}

const pick = (o: Record<string, unknown>) => Object.fromEntries(FIELDS.map((k) => [k, o[k]]));

async function viewNumbers(page: Page): Promise<Record<string, Record<string, unknown>>> {
  await page.waitForFunction(
    () => document.querySelector<HTMLElement>('[data-testid=eval-dialog]')?.dataset.ready === 'true',
    null,
    { timeout: 120_000 },
  );
  return JSON.parse((await page.locator('[data-testid=eval-dialog]').getAttribute('data-eval'))!) as Record<
    string,
    Record<string, unknown>
  >;
}

async function download(page: Page, selector: string, name: string): Promise<string> {
  const [d] = await Promise.all([page.waitForEvent('download'), page.locator(selector).click()]);
  const path = join(dir, name);
  writeFileSync(path, readFileSync((await d.path())!));
  return path;
}

beforeAll(async () => {
  s = await openApp();
  s.page.setDefaultTimeout(90_000);
  const res = await s.page.request.get(`${s.url}models/model-card.json`);
  expect(
    res.ok(),
    `the built app serves no models/model-card.json (HTTP ${res.status()}): rebuild with the committed models`,
  ).toBe(true);
  await s.page.locator('[data-testid=file-input]').setInputFiles(FILE);
  await s.page.waitForFunction((k) => document.querySelector<HTMLElement>('#app')?.dataset.recording === k, KEY, {
    timeout: 60_000,
  });
  await waitForScoringDone(s.page);
  if ((await s.page.locator('.card-labels').getAttribute('data-enabled')) !== 'true')
    await s.page.locator('.label-toggle').click();
});

afterAll(async () => {
  await s?.close();
});

describe('evaluation view', () => {
  it('paints a range while playing with L held', async () => {
    const page = s.page;
    await page.locator('body').click({ position: { x: 3, y: 3 } });
    if ((await page.locator('#app').getAttribute('data-playing')) === 'true') await page.keyboard.press('Space');
    await page.keyboard.press('Home');
    await page.keyboard.press('Space');
    await page.waitForFunction(() => document.querySelector<HTMLElement>('#app')?.dataset.playing === 'true');
    const down = await currentFrame(page);
    await page.keyboard.down('l');
    await page.waitForFunction(
      (f) => Number(document.querySelector<HTMLElement>('#app')?.dataset.frame) >= f + 30,
      down,
      { timeout: 60_000 },
    );
    const up = await currentFrame(page);
    await page.keyboard.up('l');
    await page.keyboard.press('Space');
    const [start, end] = await page
      .locator('.label-list li')
      .first()
      .evaluate((li) => [Number(li.getAttribute('data-start')), Number(li.getAttribute('data-end'))]);
    // The range covers what played while L was held (playback may move on a little between reads).
    expect(start).toBeGreaterThanOrEqual(down);
    expect(start).toBeLessThan(down + 10);
    expect(end).toBeGreaterThan(up);
    expect(await page.locator('.label-list li').count()).toBe(1);
    // A second range by steps, for the right arm.
    await page.keyboard.press('End');
    for (let k = 0; k < 4; k++) await page.keyboard.press('Shift+d'); // 115
    await page.keyboard.down('l');
    for (let k = 0; k < 2; k++) await page.keyboard.press('Shift+f'); // 135
    await page.keyboard.up('l');
    await page.keyboard.press('4');
    expect(await page.locator('.label-list li').count()).toBe(2);
  });

  it('shows the numbers `decorum eval` prints for the exported labels, for both methods', async () => {
    const page = s.page;
    const labelsPath = await download(page, '[data-export=json]', 'labels.json');
    expect(parseLabelFile(readFileSync(labelsPath, 'utf8')).segments).toHaveLength(2);
    await page.locator('[data-testid=eval-open]').click();
    const view = await viewNumbers(page);
    await page.screenshot({ path: '/tmp/decorum-e2e-evaluation.png' });
    expect(pick(cli('eval', FILE, '--labels', labelsPath))).toEqual(pick(view.proposed!));
    expect(pick(cli('eval', FILE, '--labels', labelsPath, '--method', 'baseline'))).toEqual(pick(view.baseline!));
    expect(view.proposed!.auc).not.toBeNull();
  });

  it('makes a picked threshold the pipeline setting, exported for the CLI', async () => {
    const page = s.page;
    const dialog = page.locator('[data-testid=eval-dialog]');
    await dialog.locator('select[aria-label="Pick by"]').selectOption('recall');
    await dialog.locator('input[type=number]').fill('0.5');
    await dialog.getByRole('button', { name: 'Pick', exact: true }).click();
    const picked = Number(await dialog.locator('.eval-pick-result').getAttribute('data-threshold'));
    expect(picked).toBeGreaterThan(0);
    await dialog.getByRole('button', { name: 'Use as setting' }).click();
    await waitForScoringDone(page);
    const view = await viewNumbers(page);
    expect(view.proposed!.threshold).toBeCloseTo(picked, 9);
    expect(view.proposed!.recall as number).toBeGreaterThanOrEqual(0.5);
    const settingsPath = await download(
      page,
      '[data-testid=eval-dialog] button:has-text("Export settings")',
      'settings.json',
    );
    const settings = parseSettings(readFileSync(settingsPath, 'utf8'));
    expect(settings.thresholdScale * settings.hysteresisEnter).toBeCloseTo(picked, 9);
    const labelsPath = join(dir, 'labels.json');
    expect(pick(cli('eval', FILE, '--labels', labelsPath, '--settings', settingsPath))).toEqual(pick(view.proposed!));
    await page.screenshot({ path: '/tmp/decorum-e2e-evaluation-picked.png' });
  });

  it('calibrates the thresholds to the operator of a take, and says when the take is too short', async () => {
    const page = s.page;
    const dialog = page.locator('[data-testid=eval-dialog]');
    const out = dialog.locator('[data-testid=eval-calibrated]');
    // This take is 156 frames and two ranges are labelled: too little appropriate motion is left.
    await dialog.locator('[data-testid=eval-calibrate]').click();
    await expect
      .poll(() => out.textContent())
      .toMatch(
        /^Only [\d.]+ s of tracked motion \(frames labelled inappropriate left out\); calibration needs at least 5 s\.$/,
      );
    await dialog.locator('[data-testid=eval-close]').click();

    // A longer take with no labels, under the low threshold picked above: the operator's own motion is flagged.
    await page
      .locator('[data-testid=file-input]')
      .setInputFiles(`${root}public/samples/labanotation/KinectReader_sample_joints.csv`);
    await page.waitForFunction(
      () =>
        document
          .querySelector<HTMLElement>('#app')
          ?.dataset.recording?.startsWith('file:KinectReader_sample_joints.csv') === true,
      null,
      { timeout: 60_000 },
    );
    await waitForScoringDone(page);
    await page.locator('[data-testid=eval-open]').click();
    await dialog.locator('[data-testid=eval-calibrate]').click();
    await expect
      .poll(() => out.textContent())
      .toMatch(/^Calibrated on \d+ frames: [\d.]+% were flagged, [\d.]+% now\. Raised: [A-Za-z]+ ×[\d.]+/);
    const [, after] = /, ([\d.]+)% now/.exec((await out.textContent())!)!;
    expect(Number(after)).toBeLessThanOrEqual(2);
    await page.screenshot({ path: '/tmp/decorum-e2e-evaluation-calibrated.png' });
    const settingsPath = await download(
      page,
      '[data-testid=eval-dialog] button:has-text("Export settings")',
      'calibrated.json',
    );
    const settings = parseSettings(readFileSync(settingsPath, 'utf8'));
    expect(settings.thresholds).toHaveLength(25);
    await dialog.locator('[data-testid=eval-close]').click();
    const own = page.locator('[data-testid=own-thresholds]');
    await expect.poll(() => own.isVisible()).toBe(true);
    // The browser keeps them: a kiosk that reloads still runs with this operator's thresholds.
    await page.reload();
    await expect.poll(() => own.isVisible(), { timeout: 90_000 }).toBe(true);
    await own.locator('[data-testid=use-model-thresholds]').click();
    await expect.poll(() => own.isVisible()).toBe(false);
    expect(await page.evaluate(() => localStorage.getItem('decorum.operator'))).toBeNull();
  });
});
