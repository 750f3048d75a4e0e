import { mkdirSync, readFileSync } from 'node:fs';
import { afterEach, describe, expect, it } from 'vitest';
import { readRecordingFile } from '../../src/io/node/read-recording-file.js';
import { DEFAULT_SETTINGS } from '../../src/pipeline/settings.js';
import { encodeClipLink, encodeSourceLink } from '../../src/share/link.js';
import { openApp, waitForReady, type AppSession } from './helpers/app.js';

/**
 * Replay links in the real app: copy a link in one browser, open it in a fresh one (its own profile, so
 * nothing is shared but the link), and both show the same clip with the same flags and segment for
 * every frame, the same playhead and labels. An old-format link still opens; a tampered one shows a
 * clear message and the app keeps working.
 */
const FIXTURE = readFileSync(new URL('../fixtures/links/v1-wavehand.link', import.meta.url), 'utf8').trim();
const sessions: AppSession[] = [];
// Each test's browsers close after it: a few Chromiums at once are too much for a small machine.
afterEach(async () => {
  for (const s of sessions.splice(0)) await s.close();
});
async function session(fragment = ''): Promise<AppSession> {
  const s = await openApp(fragment);
  sessions.push(s);
  return s;
}

/** Waits for the link to be open and fully scored; returns the per-frame flags:segment summary. */
async function sharedTrack(s: AppSession): Promise<string> {
  await s.page.waitForFunction(() => {
    const app = document.querySelector<HTMLElement>('#app');
    const panel = document.querySelector<HTMLElement>('[data-panel=share]');
    return app?.dataset.linkState === 'open' && !!panel?.dataset.track && app.dataset.recording === app.dataset.sharedClip;
  }, undefined, { timeout: 180_000 });
  return (await s.page.locator('[data-panel=share]').getAttribute('data-track'))!;
}

const labelRows = (s: AppSession): Promise<string[]> =>
  s.page.locator('[data-panel=labels] li').evaluateAll((els) => els.map((e) => `${e.getAttribute('data-start')}-${e.getAttribute('data-end')}`));

describe('replay links', () => {
  it('copy a link in one browser, open it in another: same clip, flags and segments on every frame', async () => {
    // The receptionist sample, paused at 11 s, just before its nose scratch (about 12-16 s).
    const a = await session('?sample=receptionist&t=11');
    await waitForReady(a.page, 60);
    const page = a.page;
    // Label a stretch (label mode: hold L while stepping) and share 9-17 s: flags, a segment and labels.
    await page.locator('body').click({ position: { x: 5, y: 5 } });
    if ((await page.locator('#app').getAttribute('data-playing')) === 'true') await page.keyboard.press('Space');
    const toggle = page.locator('.label-toggle');
    if ((await page.locator('[data-panel=labels]').getAttribute('data-enabled')) !== 'true') await toggle.click();
    await page.locator('body').click({ position: { x: 5, y: 5 } });
    const unpainted = await labelRows(a);
    await page.keyboard.down('KeyL');
    for (let i = 0; i < 12; i++) await page.keyboard.press('ArrowRight');
    await page.keyboard.up('KeyL');
    await expect.poll(() => labelRows(a)).not.toEqual(unpainted);
    const labelsBefore = await labelRows(a);

    // Both methods, thresholds halved (the link carries the settings; the receiver must use them too).
    await page.locator('label[for=method-both]').click();
    await page.locator('#set-thresholdScale').evaluate((el) => {
      const input = el as HTMLInputElement;
      input.value = '0.5';
      input.dispatchEvent(new Event('change'));
    });
    await page.locator('#share-from').fill('9');
    await page.locator('#share-to').fill('17');
    await page.locator('[data-testid=share-copy]').click();
    await page.waitForFunction(() => !!document.querySelector<HTMLElement>('[data-panel=share]')?.dataset.link);
    const fragment = (await page.locator('[data-panel=share]').getAttribute('data-link'))!;
    expect(fragment).toMatch(/^#v=1&d=/);
    const trackA = await sharedTrack(a);
    expect(page.url()).toContain(fragment);
    expect(trackA.split(',')).toHaveLength(240);
    // The clip has replacements in it, so the comparison below is about something.
    expect(trackA.split(',').filter((v) => /[123]/.test(v.split(':')[0]!)).length).toBeGreaterThan(0);
    expect(trackA.split(',').filter((v) => !v.endsWith(':-1')).length).toBeGreaterThan(0);
    const frameA = await page.locator('#app').getAttribute('data-frame');
    // The sender now sees the clip as decoded from the link, its labels renumbered from the clip's start.
    const [start, end] = (await page.locator('#app').getAttribute('data-shared-range'))!.split('-').map(Number) as [number, number];
    const expected = labelsBefore.flatMap((r) => {
      const [s0, e0] = r.split('-').map(Number) as [number, number];
      const s1 = Math.max(s0, start) - start;
      const e1 = Math.min(e0, end) - start;
      return e1 > s1 ? [`${s1}-${e1}`] : [];
    });
    await expect.poll(() => labelRows(a)).toEqual(expected);
    const labelsA = await labelRows(a);

    const b = await session(fragment);
    const trackB = await sharedTrack(b);
    expect(trackB.split(',').length).toBe(trackA.split(',').length);
    const diff = trackA.split(',').flatMap((v, i) => (v === trackB.split(',')[i] ? [] : [`frame ${i}: ${v} vs ${trackB.split(',')[i]}`]));
    expect(diff).toEqual([]);
    expect(await b.page.locator('#app').getAttribute('data-frame')).toBe(frameA);
    await expect.poll(() => labelRows(b)).toEqual(labelsA);
    expect(await b.page.locator('#method-both').isChecked()).toBe(true);
    expect(await b.page.locator('#set-thresholdScale').inputValue()).toBe('0.5');
    expect(a.offOrigin).toEqual([]);
    expect(b.offOrigin).toEqual([]);
  });

  it('opens a link made by format v1 (the committed fixture)', async () => {
    const s = await session(FIXTURE);
    const track = await sharedTrack(s);
    expect(track.split(',')).toHaveLength(90);
    expect(await s.page.locator('#app').getAttribute('data-frame')).toBe('34');
    expect(s.errors.filter((e) => e.startsWith('pageerror'))).toEqual([]);
  });

  it('a tampered link shows a clear message, and the app keeps working', async () => {
    const at = Math.floor(FIXTURE.length / 2);
    const tampered = FIXTURE.slice(0, at) + (FIXTURE[at] === 'A' ? 'B' : 'A') + FIXTURE.slice(at + 1);
    const s = await session(tampered);
    const notice = s.page.locator('[data-testid=error]');
    await notice.waitFor({ state: 'visible', timeout: 60_000 });
    expect(await s.page.locator('[data-testid=error-message]').textContent()).toMatch(/link is damaged/);
    // The app falls back to the default sample and plays it.
    await waitForReady(s.page, 30);
    expect(await s.page.locator('#app').getAttribute('data-recording')).toMatch(/^sample:/);
    // And a good link pasted into the address afterwards opens.
    await s.page.evaluate((f) => {
      location.hash = f;
    }, FIXTURE);
    await sharedTrack(s);
    expect(s.errors.filter((e) => e.startsWith('pageerror'))).toEqual([]);
  });

  it('asks before fetching a source link\'s file from another host; fetches its own origin\'s file by itself', async () => {
    const file = 'public/samples/labanotation/Ges02_balancinghands.csv';
    const whole = await readRecordingFile(file);
    const make = (src: string): string => encodeSourceLink({
      src, frameCount: whole.frameCount, start: 20, end: 110, settings: { ...DEFAULT_SETTINGS, method: 'baseline' },
      labels: null, playhead: 40, name: 'Ges02_balancinghands.csv',
    });
    const s = await session(make('https://elsewhere.example/walk.csv'));
    const dialog = s.page.locator('[data-testid=share-confirm]');
    await dialog.waitFor({ state: 'visible', timeout: 60_000 });
    expect(await dialog.textContent()).toContain('elsewhere.example');
    await s.page.locator('[data-testid=share-confirm-cancel]').click();
    await expect.poll(() => s.page.locator('#app').getAttribute('data-link-state')).toBe('declined');
    expect(s.offOrigin).toEqual([]);

    await s.page.evaluate((f) => {
      location.hash = f;
    }, make('samples/labanotation/Ges02_balancinghands.csv'));
    const track = await sharedTrack(s);
    expect(track.split(',')).toHaveLength(90);
    expect(await s.page.locator('#app').getAttribute('data-frame')).toBe('20');
    expect(s.offOrigin).toEqual([]);
  });

  it('a link opened while a declined link\'s fallback loads is not replaced by the default sample', async () => {
    const whole = await readRecordingFile('public/samples/labanotation/Ges02_balancinghands.csv');
    const make = (src: string): string => encodeSourceLink({
      src, frameCount: whole.frameCount, start: 20, end: 110, settings: DEFAULT_SETTINGS,
      labels: null, playhead: 40, name: 'Ges02_balancinghands.csv',
    });
    const s = await session(make('https://elsewhere.example/walk.csv'));
    await s.page.locator('[data-testid=share-confirm]').waitFor({ state: 'visible', timeout: 60_000 });
    // Force the order: the fallback's sample index answers while the next link's file is still loading.
    const index = await hold(s, '**/samples/index.json');
    const linked = await hold(s, '**/samples/labanotation/Ges02_balancinghands.csv');
    await s.page.locator('[data-testid=share-confirm-cancel]').click();
    await index.seen;
    await s.page.evaluate((f) => {
      location.hash = f;
    }, make('samples/labanotation/Ges02_balancinghands.csv'));
    await linked.seen;
    const indexDone = new Promise<void>((resolve) => s.context.on('requestfinished', (r) => {
      if (r.url().endsWith('/samples/index.json')) resolve();
    }));
    index.release();
    await indexDone;
    // A moment for the page to act on the index (only the order matters, nothing here is timed).
    await s.page.evaluate(() => new Promise((r) => setTimeout(r, 200)));
    linked.release();
    // The first recording shown is the linked file (then its clip), never the sample.
    await s.page.waitForFunction(() => document.querySelector<HTMLElement>('#app')?.dataset.recording !== undefined, undefined, { timeout: 120_000 });
    expect(await s.page.locator('#app').getAttribute('data-recording')).not.toMatch(/^sample:/);
    const track = await sharedTrack(s);
    expect(track.split(',')).toHaveLength(90);
    expect(s.requests.filter((u) => u.includes('/samples/generated/'))).toEqual([]);
    expect(s.offOrigin).toEqual([]);
  });
});

describe('the top bar with a long shared clip name', () => {
  it('truncates the name (whole in its title) and keeps every control on screen: 1280 and 1024 px, English and Japanese', async () => {
    const rec = await readRecordingFile('public/samples/labanotation/Ges01_wavehand.csv');
    const name = 'Receptionist_front_desk_morning_shift_camera2_take07_greeting_and_nose_scratch_final.json';
    const s = await session(encodeClipLink({ recording: rec, start: 0, end: 60, settings: DEFAULT_SETTINGS, labels: null, playhead: 0, name }));
    await s.page.waitForFunction(() => document.querySelector<HTMLElement>('#app')?.dataset.linkState === 'open', undefined, { timeout: 120_000 });
    const measure = (): Promise<{ bar: number[]; page: number[]; name: number[]; title: string; text: string; boxes: Record<string, number[]> }> =>
      s.page.evaluate(() => {
        const bar = document.querySelector<HTMLElement>('.topbar')!;
        const nameEl = document.querySelector<HTMLElement>('[data-testid=recording-name]')!;
        const boxes: Record<string, number[]> = {};
        for (const id of ['sample-select', 'open-file', 'recording-name', 'live-toggle', 'lang-select']) {
          const b = document.querySelector(`[data-testid=${id}]`)!.getBoundingClientRect();
          boxes[id] = [b.left, b.right, b.top, b.bottom];
        }
        return {
          bar: [bar.scrollWidth, bar.clientWidth],
          page: [document.documentElement.scrollWidth, window.innerWidth],
          name: [nameEl.scrollWidth, nameEl.clientWidth],
          title: nameEl.title,
          text: nameEl.textContent ?? '',
          boxes,
        };
      });
    for (const lang of ['en', 'ja']) {
      if (lang === 'ja') await s.page.locator('[data-testid=lang-select]').selectOption('ja');
      for (const width of [1280, 1024]) {
        await s.page.setViewportSize({ width, height: 800 });
        await s.page.waitForFunction((w) => window.innerWidth === w, width);
        const m = await measure();
        const where = `${width} px, ${lang}`;
        expect(m.bar[0], where).toBeLessThanOrEqual(m.bar[1]!);
        expect(m.page[0], where).toBeLessThanOrEqual(m.page[1]!);
        // The name is cut (it is longer than its box), in this language, and whole in the tooltip.
        expect(m.name[0], where).toBeGreaterThan(m.name[1]!);
        expect(m.name[1], where).toBeGreaterThan(60);
        expect(m.text.startsWith(lang === 'ja' ? 'ファイル' : 'File'), where).toBe(true);
        expect(m.title, where).toContain(name);
        // Every control lies inside the viewport, left to right, none on top of another.
        const order = ['sample-select', 'open-file', 'recording-name', 'live-toggle', 'lang-select'];
        for (const [i, id] of order.entries()) {
          const [left, right, top, bottom] = m.boxes[id]!;
          expect(left, `${id} at ${where}`).toBeGreaterThanOrEqual(0);
          expect(right, `${id} at ${where}`).toBeLessThanOrEqual(width);
          expect(top, `${id} at ${where}`).toBeGreaterThanOrEqual(0);
          expect(bottom, `${id} at ${where}`).toBeLessThanOrEqual(120);
          if (i > 0) expect(left, `${id} after ${order[i - 1]} at ${where}`).toBeGreaterThanOrEqual(m.boxes[order[i - 1]!]![1]!);
        }
        mkdirSync('test-results', { recursive: true });
        await s.page.screenshot({ path: `test-results/topbar-${width}-${lang}.png`, clip: { x: 0, y: 0, width, height: 120 } });
      }
    }
    expect(s.errors.filter((e) => e.startsWith('pageerror'))).toEqual([]);
  });
});

/** Holds the next request matching `pattern` (routes after the session's own) until released. */
async function hold(s: AppSession, pattern: string): Promise<{ seen: Promise<void>; release(): void }> {
  let seen!: () => void;
  let release!: () => void;
  const seenP = new Promise<void>((r) => (seen = r));
  const released = new Promise<void>((r) => (release = r));
  await s.context.route(pattern, async (route) => {
    seen();
    await released;
    await route.fallback();
  }, { times: 1 });
  return { seen: seenP, release };
}
