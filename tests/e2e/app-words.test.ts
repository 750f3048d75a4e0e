import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { SEGMENT_PALETTE } from '../../src/app/panel/colour.js';
import { currentFrame, openApp, waitForScoringDone, type AppSession } from './helpers/app.js';

/**
 * The words and numbers everyone reads, in English and Japanese, on the default sample (a receptionist
 * whose right hand scratches the nose; its label file says when): how far over its threshold a joint is
 * (the raw numbers kept for experts), times at round numbers, a recorded file's status that does not say
 * "live", the timeline's hover readout and play state across a sample switch, segment colours of their
 * own; in Japanese the error banner's location in Japanese, the ROC chart in the app's own font, no stray
 * space in "右腕を置き換え中" and the timeline's part names apart. Any page or console error fails it.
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
const sample = index.samples.find((x) => x.default) ?? index.samples[0]!;
const other = index.samples.find((x) => x.id !== sample.id && x.file.endsWith('.csv'))!;
const labels = JSON.parse(readFileSync(`${ROOT}public/samples/${sample.labels}`, 'utf8')) as {
  fps: number;
  segments: Seg[];
};
const segs = [...labels.segments].sort((a, b) => a.start - b.start);
const scratch = segs.find((x) => /nose/i.test(x.note ?? ''))!;
const during = Math.round((scratch.start + scratch.end) / 2);
const next = segs.find((x) => x.start > scratch.end);
const after = Math.min(scratch.end + 45, next ? Math.round((scratch.end + next.start) / 2) : scratch.end + 45);
const at = `?sample=${sample.id}&t=${(during / labels.fps).toFixed(2)}`;

const attr = (page: Page, name: string): Promise<string | null> => page.locator('#app').getAttribute(name);
async function seekTo(page: Page, frame: number): Promise<void> {
  await page.locator('.strip-canvas').focus();
  await page.keyboard.press('Home');
  for (let k = 0; k < Math.floor(frame / 30); k++) await page.keyboard.press('PageUp');
  while ((await currentFrame(page)) < frame) await page.keyboard.press('ArrowRight');
  expect(await currentFrame(page)).toBe(frame);
}

describe('in English', () => {
  let s: AppSession;
  beforeAll(async () => {
    s = await openApp(at, { viewport: { width: 1440, height: 900 } });
    await waitForScoringDone(s.page);
  });
  afterAll(async () => {
    await s?.close();
  });

  it('says how far over its threshold a joint is, and keeps the raw numbers for experts', async () => {
    const page = s.page;
    expect(await currentFrame(page)).toBe(during);
    const chips = page.locator('[data-testid=flag-list] [data-testid=flag-ratio]');
    expect(await chips.count()).toBeGreaterThan(0);
    for (const chip of await chips.all()) {
      const text = (await chip.textContent())!;
      const [, ratio] = /^([\d,.]+|∞)× threshold$/.exec(text) ?? [];
      expect(ratio, text).toBeTruthy();
      const score = Number(await chip.getAttribute('data-score'));
      const threshold = Number(await chip.getAttribute('data-threshold'));
      const want = score / threshold;
      expect(Number(ratio!.replace(/,/g, ''))).toBeCloseTo(want, want >= 99.95 ? -0.3 : 1);
      // The tooltip has the raw numbers, as they were shown before.
      expect(await chip.getAttribute('title')).toContain(
        `score ${score.toFixed(2)}, threshold ${threshold.toFixed(2)}`,
      );
    }
    const raw = page.locator('[data-testid=flag-raw]');
    expect(await raw.isVisible()).toBe(true);
    expect(await raw.locator('table').isVisible()).toBe(false);
    await raw.locator('summary').click();
    const rows = raw.locator('tbody tr');
    expect(await rows.count()).toBe(await chips.count());
    expect(await rows.first().locator('td').nth(1).textContent()).toMatch(/^\d+\.\d\d$/);
    await page.locator('.side').screenshot({ path: '/tmp/decorum-e2e-words-panel-en.png' });
    await page.screenshot({ path: '/tmp/decorum-e2e-words-en.png' });
    // It stays open while the frame changes (the panel re-renders every frame).
    await page.locator('.strip-canvas').focus();
    await page.keyboard.press('ArrowRight');
    expect(await raw.getAttribute('open')).not.toBeNull();
  });

  it('gives the segment a colour of its own, none of the method colours', async () => {
    await seekTo(s.page, during);
    const bg = await s.page
      .locator('[data-testid=segment] .segment-name .swatch')
      .evaluate((el) => getComputedStyle(el).backgroundColor);
    const hex = (c: string): string =>
      `#${c
        .match(/\d+/g)!
        .slice(0, 3)
        .map((v) => Number(v).toString(16).padStart(2, '0'))
        .join('')}`;
    expect(SEGMENT_PALETTE).toContain(hex(bg));
  });

  it('writes times at round numbers as times: 0:10.0, never 0:010.0', async () => {
    await seekTo(s.page, 299); // 9.967 s
    expect(await s.page.locator('[data-testid=time] .time-now').textContent()).toBe('0:10.0');
    await seekTo(s.page, 599); // 19.967 s
    expect(await s.page.locator('[data-testid=time] .time-now').textContent()).toBe('0:20.0');
  });

  it('does not call a recorded file live', async () => {
    await seekTo(s.page, after);
    const status = s.page.locator('[data-testid=stage-status]');
    await expect.poll(() => status.getAttribute('data-state')).toBe('live');
    expect(await status.textContent()).toBe('Following the person');
  });

  it('clears the timeline readout and keeps the play state when the sample changes', async () => {
    const page = s.page;
    const box = (await page.locator('.strip-canvas').boundingBox())!;
    const readout = page.locator('.strip-readout');
    // Over the heat map (above the output lane): time, joint, how far over its threshold.
    const lane = Number(await page.locator('.strip-canvas').getAttribute('data-output-lane-y'));
    await page.mouse.move(box.x + box.width / 2, box.y + lane - 20);
    await expect
      .poll(() => readout.textContent())
      .toMatch(/^\d:\d\d\.\d · .+ [\d.,]+× threshold \(score [\d.]+ \/ threshold [\d.]+\)$/);
    expect(await attr(page, 'data-playing')).toBe('false');
    await page.locator('[data-testid=sample-select]').selectOption(other.id);
    await expect.poll(() => attr(page, 'data-recording'), { timeout: 60_000 }).toBe(`sample:${other.id}`);
    expect(await readout.textContent()).toBe('');
    // Paused stays paused.
    await page.waitForTimeout(1500);
    expect(await attr(page, 'data-playing')).toBe('false');
    // Playing stays playing.
    await page.locator('[data-action=play]').click();
    await expect.poll(() => attr(page, 'data-playing')).toBe('true');
    await page.locator('[data-testid=sample-select]').selectOption(sample.id);
    await expect.poll(() => attr(page, 'data-recording'), { timeout: 60_000 }).toBe(`sample:${sample.id}`);
    await expect.poll(() => attr(page, 'data-playing')).toBe('true');
  });

  it('had no page or console error and made no request outside its origin', () => {
    expect(s.errors).toEqual([]);
    expect(s.offOrigin).toEqual([]);
  });
});

describe('in Japanese', () => {
  let s: AppSession;
  beforeAll(async () => {
    s = await openApp(at, { viewport: { width: 1440, height: 900 }, locale: 'ja-JP' });
    await waitForScoringDone(s.page);
  });
  afterAll(async () => {
    await s?.close();
  });

  it('says what is replaced without a stray space, and how far over in Japanese', async () => {
    const page = s.page;
    expect(await attr(page, 'data-locale')).toBe('ja');
    // The scratching arm (and whatever else is flagged then), listed with 、 and no space before を.
    const summary = (await page.locator('[data-testid=flags-summary]').textContent())!;
    expect(summary).toMatch(/^[^ ,]*右腕[^ ,]*を置き換え中$/);
    await expect
      .poll(() => page.locator('[data-testid=stage-status]').textContent())
      .toMatch(/^\S*右腕\S*を置き換え中$/);
    expect(await page.locator('[data-testid=flag-ratio]').first().textContent()).toMatch(/^しきい値の[\d.,]+倍$/);
    await page.locator('[data-testid=flag-raw] summary').click();
    await page.locator('.side').screenshot({ path: '/tmp/decorum-e2e-words-panel-ja.png' });
  });

  it("keeps the timeline's part names apart", async () => {
    const gaps = await s.page.evaluate(async () => {
      const strip = document.querySelector<HTMLCanvasElement>('.strip-canvas')!;
      const font = strip.dataset.laneFont;
      const pitch = Number(strip.dataset.lanePitch);
      if (!font || !pitch) return null;
      const names = ['頭', '胴体', '左腕', '右腕', '左脚', '右脚'];
      await document.fonts.load(font, names.join(''));
      const ctx = document.createElement('canvas').getContext('2d')!;
      ctx.font = font;
      ctx.textBaseline = 'middle';
      // Each name is centred in its lane: the room left between two neighbours' ink.
      return names.map((n) => {
        const m = ctx.measureText(n);
        return pitch - (m.actualBoundingBoxAscent + m.actualBoundingBoxDescent);
      });
    });
    expect(gaps, 'the strip says which font and lane pitch it draws part names in').not.toBeNull();
    console.log(`room between the timeline's Japanese part names: ${gaps!.map((g) => g.toFixed(1)).join(', ')} px`);
    for (const g of gaps!) expect(g).toBeGreaterThanOrEqual(2);
    await s.page.locator('.strip').screenshot({ path: '/tmp/decorum-e2e-words-strip-ja.png' });
  });

  it("shows a broken file's location in Japanese and labels the reader's English", async () => {
    const page = s.page;
    const joints = Array.from({ length: 32 }, (_, j) => `[${j * 10},${-800 + j},2400]`).join(',');
    const frame = (i: number): string =>
      `{"bodies":[{"body_id":1,"joint_orientations":[],"joint_positions":[${joints}]}],"frame_id":${i},"num_bodies":1,"timestamp_usec":${i * 33333}}`;
    const broken = `{"bone_list":[],"frames":[${[0, 1, 2].map(frame).join(',')},{"bodies":[{"body_id":1,"joint_positions":[[1,2`;
    await page
      .locator('[data-testid=file-input]')
      .setInputFiles({ name: 'broken-take.json', mimeType: 'application/json', buffer: Buffer.from(broken) });
    const notice = page.locator('[data-testid=error]');
    await notice.waitFor({ state: 'visible', timeout: 20_000 });
    expect(await notice.locator('.notice-title').textContent()).toBe('ファイルを開けませんでした');
    expect(await notice.locator('.notice-where').textContent()).toMatch(
      /^broken-take\.json、(\d+ 行目、)?フレーム 3: $/,
    );
    expect(await notice.locator('.notice-untranslated').textContent()).toBe('詳細（英語のまま）: ');
    expect(await notice.locator('.notice-detail').getAttribute('lang')).toBe('en');
    expect(await notice.locator('.notice-detail').textContent()).toMatch(/truncated/);
    expect(await notice.locator('.notice-kept').textContent()).toBe('現在の記録はそのまま再生を続けます。');
    await page.screenshot({ path: '/tmp/decorum-e2e-words-error-ja.png' });
    // Switching language re-says it: the English where comes back.
    await page.locator('[data-testid=lang-select]').selectOption('en');
    expect(await notice.locator('[data-testid=error-message]').textContent()).toMatch(
      /^broken-take\.json, (line \d+, )?frame 3: .*truncated/,
    );
    await page.locator('[data-testid=lang-select]').selectOption('ja');
    await notice.locator('button').click();
  });

  it("draws the ROC chart's titles and legend in the app's own Japanese font", async () => {
    const page = s.page;
    if ((await page.locator('.card-labels').getAttribute('data-enabled')) !== 'true')
      await page.locator('.label-toggle').click();
    await page.locator('[data-testid=eval-open]').click();
    const canvas = page.locator('[data-testid=eval-dialog] canvas');
    await expect.poll(() => canvas.getAttribute('data-glyphs'), { timeout: 30_000 }).toBe('loaded');
    expect(await canvas.getAttribute('data-font')).toContain('Noto Sans JP Variable');
    // The glyphs the chart draws are loaded from the app's font (a canvas does not ask for them itself).
    expect(
      await page.evaluate(() =>
        document.fonts.check('12px "Noto Sans JP Variable"', '偽陽性率真陽性率 (再現率)提案手法ベースライン'),
      ),
    ).toBe(true);
    await page.locator('[data-testid=eval-dialog]').screenshot({ path: '/tmp/decorum-e2e-words-roc-ja.png' });
    await page.locator('[data-testid=eval-close]').click();
  });

  it('had no page or console error and made no request outside its origin', () => {
    expect(s.errors).toEqual([]);
    expect(s.offOrigin).toEqual([]);
  });
});
