import type { BrowserContext } from 'playwright-core';
import { CHROMIUM_VIDEOFRAME, openLiveApp, waitForPhase, type LiveSession } from '../../fixtures/camera/chromium.js';
import { personInOutVideo } from '../../fixtures/camera/person-video.js';
import { attachCounters, type Counters } from './counters.js';

/**
 * The kiosk soak, shared by `npm run bench -- kiosk-soak` (bench/kiosk-soak.bench.ts, 30 minutes) and
 * its 2-minute browser test (tests/e2e/kiosk-soak.test.ts): the built app in kiosk mode (?kiosk=1,
 * pose on the CPU, ?debug=1 for three's renderer.info) in headless Chromium, the fake camera looping
 * the in-and-out clip (tests/fixtures/camera/person-video.ts: 4 s nobody, 8 s a man, 4 s nobody), and a
 * reading of everything that could pile up over a day.
 */

export { CHROMIUM_VIDEOFRAME };

export interface SoakSample {
  /** Minutes since the first reading. */
  minute: number;
  /** The page's whole JS heap, MB (printed; V8's compiled code in it tiers up for tens of minutes). */
  heapMb: number;
  /** The page's JS objects without compiled code, MB (counters.ts jsObjectBytes): the figure judged flat. */
  jsObjectsMb: number;
  /** DOM nodes alive (CDP Memory.getDOMCounters: in the document or detached and still held). */
  nodes: number;
  /**
   * Elements in the document: the fewest over ELEMENTS_WINDOW_MS of readings. The panel's content follows
   * what the display sees (a flagged part's item and table rows come and go in under a second as the man
   * steps in: up to about 45 elements), so a single reading can land on one; a node appended per frame
   * still shows, since the fewest grows with it.
   */
  elements: number;
  listeners: number;
  documents: number;
  textures: number;
  geometries: number;
  programs: number;
  /** JS heap of each worker (live-worker, scoring-worker), MB. */
  workersMb: Record<string, number>;
  /** Stage draws (avatar frames shown) so far. */
  framesShown: number;
  /** 30 fps frames that came back from the live worker so far. */
  liveFrames: number;
  poseFps: number;
  cameraFps: number;
  phase: string;
  /** Times the display went from nobody to a person, and back. */
  personIn: number;
  personOut: number;
  /** Page errors and console errors so far (Chromium's VideoFrame line apart). */
  errors: number;
  videoFrameLines: number;
}

/** Counts the display's person transitions (data-live-person) from navigation on. */
const PERSON_WATCH = `(() => {
  const w = window;
  w.__soak = { personIn: 0, personOut: 0, last: 'false' };
  new MutationObserver(() => {
    const p = document.querySelector('#app')?.dataset.livePerson;
    if (!p || p === w.__soak.last) return;
    if (p === 'true') w.__soak.personIn++; else w.__soak.personOut++;
    w.__soak.last = p;
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-live-person'] });
})()`;

const ELEMENTS_WINDOW_MS = 3000;

const SAMPLE = `(async () => {
  let elements = Infinity;
  for (const until = performance.now() + ${ELEMENTS_WINDOW_MS}; performance.now() < until; ) {
    elements = Math.min(elements, document.getElementsByTagName('*').length);
    await new Promise((r) => setTimeout(r, 100));
  }
  const d = window.decorumLive;
  const s = d.stats();
  const r = d.debug ? d.debug.renderInfo() : null;
  return {
    elements,
    framesShown: Number(document.querySelector('#app')?.dataset.stageDraws ?? 0),
    liveFrames: s.frames, poseFps: s.poseFps, cameraFps: s.cameraFps, phase: s.phase,
    textures: r ? r.textures : NaN, geometries: r ? r.geometries : NaN, programs: r ? r.programs : NaN,
    personIn: window.__soak.personIn, personOut: window.__soak.personOut,
  };
})()`;

export interface KioskSoak {
  session: LiveSession;
  counters: Counters;
  /** One reading (after a full GC in the page and each worker). */
  sample(minute: number): Promise<SoakSample>;
  close(): Promise<void>;
}

/** Opens the kiosk on the in-and-out clip and waits until the camera runs and pose estimation is up. */
export async function openKioskSoak(
  url: string,
  opts: { viewport?: { width: number; height: number } } = {},
): Promise<KioskSoak> {
  const session = await openLiveApp(url, '?kiosk=1&delegate=cpu&stats=1&debug=1', {
    video: personInOutVideo(),
    // A small screen keeps the software renderer from starving pose estimation (as in the live tests).
    viewport: opts.viewport ?? { width: 800, height: 500 },
    beforeOpen: async (context: BrowserContext) => {
      await context.addInitScript(PERSON_WATCH);
    },
  });
  try {
    await waitForPhase(session.page, 'running', 240_000);
    await session.page.waitForFunction('window.decorumLive.stats().poseFps > 0', null, {
      timeout: 240_000,
      polling: 500,
    });
  } catch (e) {
    await session.close();
    throw e;
  }
  const counters = await attachCounters(session.context, session.page);
  return {
    session,
    counters,
    async sample(minute) {
      const c = await counters.read();
      const p = (await session.page.evaluate(SAMPLE)) as Omit<
        SoakSample,
        | 'minute'
        | 'heapMb'
        | 'jsObjectsMb'
        | 'nodes'
        | 'listeners'
        | 'documents'
        | 'workersMb'
        | 'errors'
        | 'videoFrameLines'
      >;
      const mb = (b: number): number => b / 2 ** 20;
      return {
        minute,
        heapMb: mb(c.heapBytes),
        jsObjectsMb: mb(c.jsObjectBytes),
        nodes: c.nodes,
        listeners: c.listeners,
        documents: c.documents,
        ...p,
        workersMb: Object.fromEntries(Object.entries(c.workers).map(([k, v]) => [k, mb(v)])),
        errors: session.errors.filter((e) => e !== CHROMIUM_VIDEOFRAME).length,
        videoFrameLines: session.errors.filter((e) => e === CHROMIUM_VIDEOFRAME).length,
      };
    },
    async close() {
      await counters.close();
      await session.close();
    },
  };
}

/** The figures that must stay flat over a day (a leak shows in one of them). */
export const FLAT_KEYS = [
  'jsObjectsMb',
  'nodes',
  'elements',
  'listeners',
  'textures',
  'geometries',
  'programs',
] as const;

export interface FlatCheck {
  figure: string;
  /** Its value at the end of the first interval (the baseline). */
  base: number;
  /** Growth over the last window (end minus the reading `windowMinutes` before it). */
  growth: number;
  /** growth / base (0 when both are 0). */
  share: number;
  flat: boolean;
}

/**
 * "Flat": over the last `windowMinutes` (10 for the 30-minute soak) each figure grows by less than
 * `limit` (2%) of its value at the end of the first interval (5 minutes). Worker heaps are checked the
 * same way, per worker. Readings are taken at 0, interval, 2 x interval, ... minutes.
 */
export function flatness(
  samples: SoakSample[],
  intervalMinutes: number,
  windowMinutes: number,
  limit = 0.02,
): FlatCheck[] {
  const end = samples[samples.length - 1]!;
  const at = (m: number): SoakSample => [...samples].reverse().find((s) => s.minute <= m + 1e-9) ?? samples[0]!;
  const base = at(intervalMinutes);
  const from = at(end.minute - windowMinutes);
  const figures: [string, (s: SoakSample) => number][] = FLAT_KEYS.map((k) => [k, (s: SoakSample) => s[k]]);
  for (const w of Object.keys(end.workersMb)) figures.push([`${w} heapMb`, (s) => s.workersMb[w] ?? Number.NaN]);
  return figures.map(([figure, get]) => {
    const b = get(base);
    const growth = get(end) - get(from);
    const share = b > 0 ? growth / b : growth > 0 ? Number.POSITIVE_INFINITY : 0;
    return { figure, base: b, growth, share, flat: Number.isFinite(growth) && share < limit };
  });
}

/** One line per reading, for the bench's output. */
export function formatSample(s: SoakSample, prev: SoakSample | null): string {
  const dt = prev ? (s.minute - prev.minute) * 60 : 0;
  const shownRate = prev && dt > 0 ? ((s.framesShown - prev.framesShown) / dt).toFixed(1) : '-';
  const workers = Object.entries(s.workersMb)
    .map(([k, v]) => `${k} ${v.toFixed(1)} MB`)
    .join(', ');
  return (
    `${s.minute.toFixed(1).padStart(5)} min: heap ${s.heapMb.toFixed(1)} MB (JS objects ${s.jsObjectsMb.toFixed(2)} MB), ${s.nodes} nodes (${s.elements} elements in the document), ${s.listeners} listeners, ` +
    `GL ${s.textures} textures / ${s.geometries} geometries / ${s.programs} programs; ${workers}; ` +
    `frames shown ${s.framesShown} (${shownRate}/s), live frames ${s.liveFrames}, pose ${s.poseFps.toFixed(1)} fps, ` +
    `person in ${s.personIn} / out ${s.personOut}, ${s.phase}; errors ${s.errors}` +
    (s.videoFrameLines ? ` (+${s.videoFrameLines} Chromium VideoFrame)` : '')
  );
}
