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
  await s.page.waitForFunction(
    () => {
      const app = document.querySelector<HTMLElement>('#app');
      const panel = document.querySelector<HTMLElement>('[data-panel=share]');
      return (
        app?.dataset.linkState === 'open' && !!panel?.dataset.track && app.dataset.recording === app.dataset.sharedClip
      );
    },
    undefined,
    { timeout: 180_000 },
  );
  return (await s.page.locator('[data-panel=share]').getAttribute('data-track'))!;
}

// Your own ranges only: the list of other annotators' and the sample's lanes is not what a link carries.
const labelRows = (s: AppSession): Promise<string[]> =>
  s.page
    .locator('[data-panel=labels] .label-list:not(.label-others) li')
    .evaluateAll((els) => els.map((e) => `${e.getAttribute('data-start')}-${e.getAttribute('data-end')}`));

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
    const [start, end] = (await page.locator('#app').getAttribute('data-shared-range'))!.split('-').map(Number) as [
      number,
      number,
    ];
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
    const diff = trackA
      .split(',')
      .flatMap((v, i) => (v === trackB.split(',')[i] ? [] : [`frame ${i}: ${v} vs ${trackB.split(',')[i]}`]));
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

  it("asks before fetching a source link's file from another host; fetches its own origin's file by itself", async () => {
    const file = 'public/samples/labanotation/Ges02_balancinghands.csv';
    const whole = await readRecordingFile(file);
    const make = (src: string): string =>
      encodeSourceLink({
        src,
        frameCount: whole.frameCount,
        start: 20,
        end: 110,
        settings: { ...DEFAULT_SETTINGS, method: 'baseline' },
        labels: null,
        playhead: 40,
        name: 'Ges02_balancinghands.csv',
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

  it("a link opened while a declined link's fallback loads is not replaced by the default sample", async () => {
    const whole = await readRecordingFile('public/samples/labanotation/Ges02_balancinghands.csv');
    const make = (src: string): string =>
      encodeSourceLink({
        src,
        frameCount: whole.frameCount,
        start: 20,
        end: 110,
        settings: DEFAULT_SETTINGS,
        labels: null,
        playhead: 40,
        name: 'Ges02_balancinghands.csv',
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
    const indexDone = new Promise<void>((resolve) =>
      s.context.on('requestfinished', (r) => {
        if (r.url().endsWith('/samples/index.json')) resolve();
      }),
    );
    index.release();
    await indexDone;
    // A moment for the page to act on the index (only the order matters, nothing here is timed).
    await s.page.evaluate(() => new Promise((r) => setTimeout(r, 200)));
    linked.release();
    // The first recording shown is the linked file (then its clip), never the sample.
    await s.page.waitForFunction(
      () => document.querySelector<HTMLElement>('#app')?.dataset.recording !== undefined,
      undefined,
      { timeout: 120_000 },
    );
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
    const s = await session(
      encodeClipLink({
        recording: rec,
        start: 0,
        end: 60,
        settings: DEFAULT_SETTINGS,
        labels: null,
        playhead: 0,
        name,
      }),
    );
    await s.page.waitForFunction(
      () => document.querySelector<HTMLElement>('#app')?.dataset.linkState === 'open',
      undefined,
      { timeout: 120_000 },
    );
    const measure = (): Promise<{
      bar: number[];
      page: number[];
      name: number[];
      title: string;
      text: string;
      boxes: Record<string, number[]>;
    }> =>
      s.page.evaluate(() => {
        const bar = document.querySelector<HTMLElement>('.topbar')!;
        const nameEl = document.querySelector<HTMLElement>('[data-testid=recording-name]')!;
        const boxes: Record<string, number[]> = {};
        for (const id of ['sample-select', 'open-file', 'recording-name', 'live-toggle', 'lang-select']) {
          const b = document.querySelector(`[data-testid=${id}]`)!.getBoundingClientRect();
          boxes[id] = [b.left, b.right, b.top, b.bottom];
        }
        for (const [id, sel] of [
          ['stage-status', '[data-testid=stage-status]'],
          ['stage-tools', '.stage-tools'],
        ] as const) {
          const b = document.querySelector(sel)!.getBoundingClientRect();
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
        // The stage's status chip is never under its tools (at 1024 px they covered "Replacing Right arm").
        expect(
          overlap(m.boxes['stage-status']!, m.boxes['stage-tools']!),
          `stage status under its tools at ${where}`,
        ).toBe(false);
        // Every control lies inside the viewport, left to right, none on top of another.
        const order = ['sample-select', 'open-file', 'recording-name', 'live-toggle', 'lang-select'];
        for (const [i, id] of order.entries()) {
          const [left, right, top, bottom] = m.boxes[id]!;
          expect(left, `${id} at ${where}`).toBeGreaterThanOrEqual(0);
          expect(right, `${id} at ${where}`).toBeLessThanOrEqual(width);
          expect(top, `${id} at ${where}`).toBeGreaterThanOrEqual(0);
          expect(bottom, `${id} at ${where}`).toBeLessThanOrEqual(120);
          if (i > 0)
            expect(left, `${id} after ${order[i - 1]} at ${where}`).toBeGreaterThanOrEqual(m.boxes[order[i - 1]!]![1]!);
        }
        mkdirSync('test-results', { recursive: true });
        await s.page.screenshot({
          path: `test-results/topbar-${width}-${lang}.png`,
          clip: { x: 0, y: 0, width, height: 120 },
        });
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
  await s.context.route(
    pattern,
    async (route) => {
      seen();
      await released;
      await route.fallback();
    },
    { times: 1 },
  );
  return { seen: seenP, release };
}

/** Boxes of the elements matching each selector, [left, right, top, bottom] (null when hidden). */
function boxesOf(s: AppSession, selectors: string[]): Promise<Record<string, number[] | null>> {
  return s.page.evaluate((sels) => {
    const out: Record<string, number[] | null> = {};
    for (const sel of sels) {
      const el = document.querySelector<HTMLElement>(sel);
      const b = el?.getBoundingClientRect();
      out[sel] = el && b && b.width > 0 && b.height > 0 ? [b.left, b.right, b.top, b.bottom] : null;
    }
    return out;
  }, selectors);
}

const overlap = (a: number[], b: number[]): boolean => a[0]! < b[1]! && b[0]! < a[1]! && a[2]! < b[3]! && b[2]! < a[3]!;

describe('a link opened on a phone (390x844)', () => {
  for (const locale of ['en-US', 'ja-JP']) {
    it(`fits the avatar, the timeline and what is replaced; the rest is reachable (${locale})`, async () => {
      const s = await openApp(FIXTURE, { viewport: { width: 390, height: 844 }, locale });
      sessions.push(s);
      await sharedTrack(s);
      const page = s.page;
      const top = [
        '.brand',
        '[data-testid=sample-select]',
        '[data-testid=open-file]',
        '[data-testid=live-toggle]',
        '[data-testid=lang-select]',
      ];
      const first = [
        '[data-testid=stage-status]',
        '[data-testid=stage-tools-toggle]',
        '.strip-canvas',
        '[data-action=play]',
        '#speed',
        '.keys-help > summary',
      ];
      const b = await boxesOf(s, [...top, ...first, '[data-testid=recording-name]']);
      // The header's controls side by side or in rows, none on top of another, all on screen.
      for (const [i, a] of top.entries()) {
        expect(b[a], a).not.toBeNull();
        expect(b[a]![0], a).toBeGreaterThanOrEqual(0);
        expect(b[a]![1], a).toBeLessThanOrEqual(390);
        for (const c of top.slice(i + 1)) expect(overlap(b[a]!, b[c]!), `${a} on ${c}`).toBe(false);
      }
      // The avatar's status (what is replaced), the timeline, play, speed and help on the first screen.
      for (const a of first) {
        expect(b[a], a).not.toBeNull();
        expect(b[a]![0], a).toBeGreaterThanOrEqual(0);
        expect(b[a]![1], a).toBeLessThanOrEqual(390);
        expect(b[a]![3], a).toBeLessThanOrEqual(844);
      }
      expect(await page.locator('[data-testid=stage-status]').textContent()).not.toBe('');
      expect(overlap(b['[data-testid=stage-status]']!, b['[data-testid=stage-tools-toggle]']!)).toBe(false);
      expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
      await page.screenshot({ path: `/tmp/decorum-e2e-phone-${locale}.png` });
      // The stage tools are behind the menu button, and on screen once it is pressed.
      await page.locator('[data-testid=stage-tools-toggle]').click();
      const tools = await boxesOf(s, ['.stage-tools', '#ghost-side + span']);
      expect(tools['.stage-tools']![0]).toBeGreaterThanOrEqual(0);
      expect(tools['.stage-tools']![1]).toBeLessThanOrEqual(390);
      expect(tools['#ghost-side + span']).not.toBeNull();
      await page.screenshot({ path: `/tmp/decorum-e2e-phone-menu-${locale}.png` });
      await page.locator('[data-testid=stage-tools-toggle]').click();
      // "What is replaced" comes right after the timeline.
      const order = await page.evaluate(() =>
        [...document.querySelectorAll<HTMLElement>('.side > [data-panel]')]
          .filter((e) => e.getBoundingClientRect().height > 0)
          .sort((x, y) => x.getBoundingClientRect().top - y.getBoundingClientRect().top)
          .map((e) => e.dataset.panel),
      );
      expect(order[0]).toBe('flags');
      // The evaluation dialog fits the screen.
      await page.locator('.label-toggle').click();
      await page.locator('[data-testid=eval-open]').click();
      const d = await boxesOf(s, ['[data-testid=eval-dialog]', '[data-testid=eval-close]', '.eval-methods']);
      for (const k of Object.keys(d)) {
        expect(d[k], k).not.toBeNull();
        expect(d[k]![0], k).toBeGreaterThanOrEqual(0);
        expect(d[k]![1], k).toBeLessThanOrEqual(390);
      }
      expect(await page.locator('[data-testid=eval-dialog]').evaluate((e) => e.scrollWidth <= e.clientWidth)).toBe(
        true,
      );
      await page.screenshot({ path: `/tmp/decorum-e2e-phone-eval-${locale}.png` });
      expect(s.errors).toEqual([]);
    });
  }
});

describe('messages about what was asked for', () => {
  it("keeps a damaged link's message after the fallback sample opens, until dismissed", async () => {
    const at = Math.floor(FIXTURE.length / 2);
    const tampered = FIXTURE.slice(0, at) + (FIXTURE[at] === 'A' ? 'B' : 'A') + FIXTURE.slice(at + 1);
    const s = await session(tampered);
    await waitForReady(s.page, 30);
    expect(await s.page.locator('#app').getAttribute('data-recording')).toMatch(/^sample:/);
    await s.page.waitForTimeout(1000);
    const notice = s.page.locator('[data-testid=error]');
    expect(await notice.isVisible()).toBe(true);
    expect(await s.page.locator('[data-testid=error-message]').textContent()).toMatch(/link is damaged/);
    await notice.locator('button').click();
    expect(await notice.isVisible()).toBe(false);
    expect(s.errors.filter((e) => e.startsWith('pageerror'))).toEqual([]);
  });

  it('says that ?sample=nope does not exist, and opens the default sample', async () => {
    const s = await session('?sample=no<b>pe');
    await waitForReady(s.page, 30);
    expect(await s.page.locator('#app').getAttribute('data-recording')).toMatch(/^sample:/);
    await s.page.waitForTimeout(500);
    expect(await s.page.locator('[data-testid=error]').isVisible()).toBe(true);
    expect(await s.page.locator('[data-testid=error-message]').textContent()).toBe(
      'There is no built-in sample called “no<b>pe”; the default sample opened instead.',
    );
    expect(await s.page.locator('[data-testid=error] b').count()).toBe(0);
    expect(s.errors).toEqual([]);
  });

  it('carries the raw-input view in the link; an old link leaves it as it was', async () => {
    const a = await session('?sample=labanotation-ges01-wavehand');
    await waitForReady(a.page, 30);
    await a.page.locator('label[for=ghost-side]').click();
    await a.page.locator('#share-from').fill('0');
    await a.page.locator('#share-to').fill('2');
    await a.page.locator('[data-testid=share-copy]').click();
    await sharedTrack(a);
    // The sender's view is the clip decoded from the link itself: it says side by side.
    expect(await a.page.locator('#app').getAttribute('data-link-ghost')).toBe('side');
    // Opened in another browser, the link shows the raw input side by side too.
    const fragment = (await a.page.locator('[data-panel=share]').getAttribute('data-link'))!;
    const b2 = await session(fragment);
    await sharedTrack(b2);
    expect(await b2.page.locator('#app').getAttribute('data-link-ghost')).toBe('side');
    expect(await b2.page.locator('#ghost-side').isChecked()).toBe(true);
    expect(b2.errors).toEqual([]);
    // A v1 link made before the view travelled leaves the receiver's choice alone.
    await a.page.locator('label[for=ghost-off]').click();
    await a.page.evaluate((f) => {
      location.hash = f;
    }, FIXTURE);
    await sharedTrack(a);
    expect(await a.page.locator('#app').getAttribute('data-link-ghost')).toBe('');
    expect(await a.page.locator('#ghost-off').isChecked()).toBe(true);
    expect(a.errors).toEqual([]);
  });
});
