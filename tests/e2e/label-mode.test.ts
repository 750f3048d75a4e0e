import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { cohensKappa } from '../../src/eval/agreement.js';
import { csvToLabels } from '../../src/labels/csv.js';
import { eafToLabels } from '../../src/labels/eaf.js';
import {
  frameMask,
  parseLabelFile,
  partMask,
  serializeLabelFile,
  type LabelFile,
} from '../../src/labels/label-file.js';
import { currentFrame, openApp, type AppSession } from './helpers/app.js';

/**
 * Label mode in the real app on a real Kinect recording (156 frames): marking by keys, parts, erasing,
 * undo/redo, autosave surviving a reload, exports that parse back, a broken import that changes nothing,
 * and two annotators' agreement. None of this needs the trained models.
 */
const root = new URL('../..', import.meta.url).pathname;
const FILE = `${root}public/samples/labanotation/Ges01_wavehand.csv`;
const KEY = 'file:Ges01_wavehand.csv:156';
let s: AppSession;
/** The page can be slow on a busy machine: poll for up to 30 s. */
const POLL = { timeout: 30_000 };

async function openRecording(page: Page): Promise<void> {
  await page.locator('[data-testid=file-input]').setInputFiles(FILE);
  await page.waitForFunction((k) => document.querySelector<HTMLElement>('#app')?.dataset.recording === k, KEY, {
    timeout: 60_000,
  });
  await page.waitForFunction(() => document.querySelector<HTMLElement>('.card-labels')?.dataset.segments !== undefined);
}

async function labelMode(page: Page): Promise<void> {
  const card = page.locator('.card-labels');
  if ((await card.getAttribute('data-enabled')) !== 'true') await page.locator('.label-toggle').click();
  await page.locator('body').click({ position: { x: 3, y: 3 } });
  if ((await page.locator('#app').getAttribute('data-playing')) === 'true') await page.keyboard.press('Space');
  await page.waitForFunction(() => document.querySelector<HTMLElement>('#app')?.dataset.playing === 'false');
}

async function ranges(page: Page): Promise<[number, number, string][]> {
  // Your own ranges: the list of other annotators' lanes below them is read-only and not these.
  return page
    .locator('.label-list:not(.label-others) li')
    .evaluateAll((lis) =>
      lis.map(
        (li) =>
          [
            Number(li.getAttribute('data-start')),
            Number(li.getAttribute('data-end')),
            li.querySelector('.label-row-parts')?.textContent ?? '',
          ] as [number, number, string],
      ),
    );
}

/** Waits until every change so far is in IndexedDB. */
async function saved(page: Page): Promise<void> {
  await page.waitForFunction(() => document.querySelector<HTMLElement>('.label-status')?.dataset.key === 'label.saved');
}

async function download(page: Page, format: 'json' | 'csv' | 'eaf'): Promise<{ name: string; text: string }> {
  const [d] = await Promise.all([page.waitForEvent('download'), page.locator(`[data-export=${format}]`).click()]);
  return { name: d.suggestedFilename(), text: readFileSync((await d.path())!, 'utf8') };
}

beforeAll(async () => {
  s = await openApp();
  s.page.setDefaultTimeout(90_000);
  await openRecording(s.page);
  await labelMode(s.page);
});

afterAll(async () => {
  await s?.close();
});

describe('label mode', () => {
  it('marks ranges by keys, edits parts, erases, and undoes and redoes every step', async () => {
    const page = s.page;
    await page.keyboard.press('Home');
    await page.keyboard.press('Shift+F'); // frame 10
    expect(await currentFrame(page)).toBe(10);
    await page.keyboard.down('l');
    await page.keyboard.press('Shift+F');
    await page.keyboard.press('Shift+F'); // 30
    await page.keyboard.up('l');
    expect(await ranges(page)).toEqual([[10, 31, 'Whole body']]);
    await page.keyboard.press('4'); // right arm, on the range under the playhead
    expect(await ranges(page)).toEqual([[10, 31, 'Right arm']]);
    await page.screenshot({ path: '/tmp/decorum-e2e-label-marked.png' });
    // Hold E and step back over 28..26: erased.
    await page.keyboard.press('d');
    await page.keyboard.press('d'); // 28
    await page.keyboard.down('e');
    await page.keyboard.press('d');
    await page.keyboard.press('d'); // 26
    await page.keyboard.up('e');
    expect(await ranges(page)).toEqual([
      [10, 26, 'Right arm'],
      [29, 31, 'Right arm'],
    ]);
    await page.keyboard.press('Control+z');
    expect(await ranges(page)).toEqual([[10, 31, 'Right arm']]);
    await page.keyboard.press('Control+z');
    expect(await ranges(page)).toEqual([[10, 31, 'Whole body']]);
    await page.keyboard.press('Control+z');
    expect(await ranges(page)).toEqual([]);
    expect(await page.locator('.label-list li').count()).toBe(0);
    await page.keyboard.press('Control+Shift+z');
    await page.keyboard.press('Control+Shift+z');
    await page.keyboard.press('Control+Shift+z');
    expect(await ranges(page)).toEqual([
      [10, 26, 'Right arm'],
      [29, 31, 'Right arm'],
    ]);
    // A second range with a note, typed after N.
    await page.keyboard.press('End');
    await page.keyboard.press('Shift+d'); // 145
    await page.keyboard.down('l');
    await page.keyboard.press('f');
    await page.keyboard.up('l');
    await page.keyboard.press('n');
    await page.keyboard.type('scratches, "nose"');
    await page.keyboard.press('Enter');
    expect(await ranges(page)).toEqual([
      [10, 26, 'Right arm'],
      [29, 31, 'Right arm'],
      [145, 147, 'Whole body'],
    ]);
    expect(await page.locator('.label-list li').last().locator('.label-row-note').textContent()).toBe(
      'scratches, "nose"',
    );
    await saved(page);
  });

  it('keeps the labels across a reload', async () => {
    const page = s.page;
    const before = await ranges(page);
    await page.reload();
    await openRecording(page);
    await labelMode(page);
    expect(await ranges(page)).toEqual(before);
    expect(await page.locator('.card-labels').getAttribute('data-enabled')).toBe('true');
    await page.screenshot({ path: '/tmp/decorum-e2e-label-reloaded.png' });
  });

  it('exports JSON, CSV and .eaf that parse back to the same labels', async () => {
    const page = s.page;
    const json = await download(page, 'json');
    expect(json.name).toBe('Ges01_wavehand.labels.json');
    const labels = parseLabelFile(json.text, json.name);
    expect(labels.frameCount).toBe(156);
    expect(labels.segments.map((x) => [x.start, x.end, x.parts ?? null, x.note ?? null])).toEqual([
      [10, 26, ['right_arm'], null],
      [29, 31, ['right_arm'], null],
      [145, 147, null, 'scratches, "nose"'],
    ]);
    const csv = await download(page, 'csv');
    const eaf = await download(page, 'eaf');
    expect(eaf.text).toContain('<ANNOTATION_DOCUMENT');
    for (const back of [csvToLabels(csv.text, csv.name, { frameCount: 156 }), eafToLabels(eaf.text, eaf.name).labels]) {
      expect([...frameMask(back)]).toEqual([...frameMask(labels)]);
      expect([...partMask(back)]).toEqual([...partMask(labels)]);
      expect(back.segments.find((x) => x.start === 145)?.note).toBe('scratches, "nose"');
    }
  });

  it('refuses a malformed label file with a clear error and loses nothing', async () => {
    const page = s.page;
    const before = await ranges(page);
    const input = page.locator('.card-labels input[type=file]');
    const bad: [string, string, RegExp][] = [
      [
        'broken.json',
        '{"version":1,"frameCount":156,"fps":30,"segments":[{"start":50,"end":20,"label":"inappropriate"}]}',
        /broken\.json, field "segments\[0\]\.end"/,
      ],
      [
        'other.json',
        serializeLabelFile({ version: 1, frameCount: 99, fps: 30, segments: [] }),
        /other\.json, field "frameCount": the labels are for 99 frames but the recording has 156/,
      ],
      ['cut.eaf', '<ANNOTATION_DOCUMENT><HEADER>\n<TIME_ORDER>', /cut\.eaf, line 2: not well-formed XML/],
      ['rows.csv', 'frame,label\n0,appropriate\n1,maybe\n', /rows\.csv, line 3, field "label"/],
    ];
    for (const [name, text, re] of bad) {
      await input.setInputFiles({ name, mimeType: 'application/octet-stream', buffer: Buffer.from(text) });
      await expect.poll(() => page.locator('[data-testid=error-message]').textContent(), POLL).toMatch(re);
      expect(await page.locator('[data-testid=error]').isVisible()).toBe(true);
      const msg = (await page.locator('[data-testid=error-message]').textContent()) ?? '';
      expect(msg).toContain('Your labels are unchanged.');
      expect(await ranges(page)).toEqual(before);
    }
    await page.screenshot({ path: '/tmp/decorum-e2e-label-error.png' });
    await page.keyboard.press('Escape');
    // Nothing was saved over them either.
    await page.reload();
    await openRecording(page);
    await labelMode(page);
    expect(await ranges(page)).toEqual(before);
  });

  it("compares two annotators: Cohen's kappa and where they disagree", async () => {
    const page = s.page;
    // Annotator "ann" labels 20..59; "bo" (imported) labelled 40..79.
    await page.locator('#label-annotator').fill('ann');
    await page.locator('#label-annotator').press('Enter');
    await expect.poll(() => page.locator('.card-labels').getAttribute('data-annotator'), POLL).toBe('ann');
    await expect.poll(() => ranges(page), POLL).toEqual([]);
    await page.locator('body').click({ position: { x: 3, y: 3 } });
    await page.keyboard.press('Home');
    await page.keyboard.press('Shift+F');
    await page.keyboard.press('Shift+F'); // 20
    await page.keyboard.down('l');
    for (let k = 0; k < 3; k++) await page.keyboard.press('Shift+F');
    for (let k = 0; k < 9; k++) await page.keyboard.press('f'); // 59
    await page.keyboard.up('l');
    expect(await ranges(page)).toEqual([[20, 60, 'Whole body']]);
    const bo: LabelFile = {
      version: 1,
      frameCount: 156,
      fps: 30,
      segments: [{ start: 40, end: 80, label: 'inappropriate', annotator: 'bo' }],
    };
    await page
      .locator('.card-labels input[type=file]')
      .setInputFiles({ name: 'bo.json', mimeType: 'application/json', buffer: Buffer.from(serializeLabelFile(bo)) });
    await expect
      .poll(() => page.locator('.label-message').textContent(), POLL)
      .toMatch(/Labels of bo are stored for comparison|holds labels by bo/);
    expect(await ranges(page)).toEqual([[20, 60, 'Whole body']]); // ann's labels stay
    await page.locator('[data-testid=eval-open]').click();
    const dialog = page.locator('[data-testid=eval-dialog]');
    await expect
      .poll(() => dialog.locator('select[aria-label="Compare with"] option').allTextContents(), POLL)
      .toContain('bo');
    await dialog.locator('select[aria-label="Compare with"]').selectOption('bo');
    const a = new Uint8Array(156).fill(1, 20, 60);
    const b = new Uint8Array(156).fill(1, 40, 80);
    const expected = cohensKappa(a, b).kappa!;
    await expect.poll(async () => Number(await dialog.getAttribute('data-kappa')), POLL).toBeCloseTo(expected, 9);
    const spans = await dialog
      .locator('.eval-disagree button')
      .evaluateAll((bs) =>
        bs.map((x) => [
          Number(x.getAttribute('data-start')),
          Number(x.getAttribute('data-end')),
          x.getAttribute('data-marked'),
        ]),
      );
    expect(spans).toEqual([
      [20, 40, 'a'],
      [60, 80, 'b'],
    ]);
    await page.screenshot({ path: '/tmp/decorum-e2e-label-kappa.png' });
    await dialog.locator('[data-testid=eval-close]').click();
  });
});
