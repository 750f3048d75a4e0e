/*
 * The kiosk soak's 2-minute smoke version (the 30-minute one is `npm run bench -- kiosk-soak`, which
 * prints the figures and the flatness verdict): the built app in kiosk mode, the fake camera looping a
 * man who steps in and out every 16 s (tests/fixtures/camera/person-video.ts, personInOutVideo). Read
 * every 30 s after a full garbage collection in the page and its workers (tests/e2e/helpers/counters.ts,
 * kiosk-soak.ts), it must keep running without a fault:
 * - no page error, console error or console warning (one exact line apart: Chromium's own unclosed
 *   VideoFrame, reproduced with none of our code in tests/fixtures/camera/videoframe-leak/);
 * - the camera stays running, frames keep coming back from the live worker and the avatar keeps being
 *   drawn between every two readings;
 * - the display sees the man arrive and leave again, more than once;
 * - nothing piles up: in the second minute the document's elements (the fewest of 3 s of readings, as the
 *   panel's items come and go) stay under the first minute's most + 25 and DOM nodes (held ones
 *   included) under its most + 25%, event listeners under its most + 10, three's textures, geometries
 *   and programs under its most + 2, and the page's and each worker's JS heap under 1.5 x the first
 *   minute's most (a leak of one DOM node or one camera image per frame breaks these bounds within
 *   seconds).
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { workerName } from './helpers/counters.js';
import { CHROMIUM_VIDEOFRAME, openKioskSoak, type KioskSoak, type SoakSample } from './helpers/kiosk-soak.js';
import { LIBRARY_PREFIX } from '../../src/app/live/library-log.js';
import { SWIFTSHADER_READPIXELS, withoutRunParts } from './helpers/chromium-lines.js';

/**
 * Warnings the app does not cause, each exact (after withoutRunParts), named and explained:
 * - SwiftShader's performance note: headless Chromium composites the page's WebGL canvas by reading it
 *   back on its software GL; the app never calls readPixels (no preserveDrawingBuffer, no screenshot).
 * MediaPipe's own glog warnings at start-up, which the library hands console.warn itself, are marked as
 * the library's in the live worker (markLibraryWarnings in src/app/live/library-log.ts), so none is listed.
 */
const ALLOWED_WARNINGS = [...SWIFTSHADER_READPIXELS.map((l) => `page: ${l}`)];

const READINGS = 4;
const EVERY_MS = 30_000;

let soak: KioskSoak;
const samples: SoakSample[] = [];

beforeAll(async () => {
  soak = await openKioskSoak(inject('appUrl'));
});

afterAll(async () => {
  await soak?.session.page.screenshot({ path: '/tmp/decorum-e2e-kiosk-soak.png' }).catch(() => undefined);
  await soak?.close();
});

describe('kiosk soak, 2 minutes of a person coming and going', () => {
  it('keeps running: the camera runs, frames come back and are drawn between every two readings', async () => {
    samples.push(await soak.sample(0));
    for (let k = 1; k <= READINGS; k++) {
      await soak.session.page.waitForTimeout(EVERY_MS);
      const s = await soak.sample((k * EVERY_MS) / 60_000);
      console.log(
        `kiosk soak ${s.minute.toFixed(1)} min: heap ${s.heapMb.toFixed(1)} MB (JS objects ${s.jsObjectsMb.toFixed(2)} MB), ${s.nodes} nodes, ${s.elements} elements, ${s.listeners} listeners, ` +
          `GL ${s.textures}/${s.geometries}/${s.programs}, workers ${JSON.stringify(s.workersMb)}, shown ${s.framesShown}, live ${s.liveFrames}, in ${s.personIn} out ${s.personOut}`,
      );
      const prev = samples[samples.length - 1]!;
      expect(s.phase).toBe('running');
      expect(s.liveFrames).toBeGreaterThan(prev.liveFrames);
      expect(s.framesShown).toBeGreaterThan(prev.framesShown);
      samples.push(s);
    }
  }, 360_000);

  it('sees the man arrive and leave again, more than once', () => {
    const end = samples[samples.length - 1]!;
    expect(end.personIn).toBeGreaterThanOrEqual(2);
    expect(end.personOut).toBeGreaterThanOrEqual(2);
    // Each leaving follows an arrival.
    expect(end.personIn - end.personOut).toBeGreaterThanOrEqual(0);
    expect(end.personIn - end.personOut).toBeLessThanOrEqual(1);
  });

  it('piles nothing up: DOM nodes, listeners, GPU objects and JS heaps stay within their bounds', () => {
    expect(samples.length).toBe(READINGS + 1);
    const firstMinute = samples.filter((s) => s.minute <= 1);
    const secondMinute = samples.filter((s) => s.minute > 1);
    const most = (f: (s: SoakSample) => number): number => Math.max(...firstMinute.map(f));
    for (const s of secondMinute) {
      expect(s.elements).toBeLessThanOrEqual(most((x) => x.elements) + 25);
      expect(s.nodes).toBeLessThanOrEqual(most((x) => x.nodes) * 1.25);
      expect(s.listeners).toBeLessThanOrEqual(most((x) => x.listeners) + 10);
      for (const k of ['textures', 'geometries', 'programs'] as const) {
        expect(Number.isFinite(s[k])).toBe(true);
        expect(s[k]).toBeLessThanOrEqual(most((x) => x[k]) + 2);
      }
      expect(s.heapMb).toBeLessThanOrEqual(most((x) => x.heapMb) * 1.5);
      // What the app's own objects hold (the heap without compiled code): a real figure, and bounded.
      expect(s.jsObjectsMb).toBeGreaterThan(0.5);
      expect(s.jsObjectsMb).toBeLessThan(s.heapMb);
      expect(s.jsObjectsMb).toBeLessThanOrEqual(most((x) => x.jsObjectsMb) * 1.2);
      expect(Object.keys(s.workersMb)).toContain('live-worker');
      for (const [w, mb] of Object.entries(s.workersMb))
        expect(mb).toBeLessThanOrEqual(most((x) => x.workersMb[w] ?? 0) * 1.5);
    }
  });

  it('has no page error, console error or console warning, and sends nothing off the origin', () => {
    const s = soak.session;
    // The one exact line the app does not cause: Chromium's MediaStreamTrackProcessor leaves a frame of
    // its own unclosed when its track ends (tests/fixtures/camera/videoframe-leak/ shows it with none
    // of our code). Every other error fails.
    expect(s.errors.filter((e) => e !== CHROMIUM_VIDEOFRAME)).toEqual([]);
    // Warnings: MediaPipe's own log lines are marked as the library's (src/app/live/library-log.ts) and go
    // to info / warn by the level they state; the others must be on ALLOWED_WARNINGS, matched exactly
    // once the per-run parts (a WebGL context's address, glog's date, time and thread) are taken out.
    const unexpected = s.console
      .filter((l) => l.type === 'warning' && !l.text.startsWith(LIBRARY_PREFIX))
      .map((l) => `${l.where === 'page' ? 'page' : workerName(l.where)}: ${withoutRunParts(l.text)}`)
      .filter((l) => !ALLOWED_WARNINGS.includes(l));
    expect(unexpected).toEqual([]);
    expect(s.offOrigin).toEqual([]);
  });
});
