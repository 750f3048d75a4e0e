// The page's shell: language, layout, the scoring worker, the built-in samples and the render loop. The
// feature modules plug into the App it returns (src/app/main.ts boots both).
import { CANONICAL_FPS, DecorumError } from '../core/index.js';
import { AppStore } from './app-state.js';
import { h } from './dom.js';
import { ErrorNotice } from './errors/notice.js';
import { detectLocale, locale, setLocale, t } from './i18n/i18n.js';
import type { Locale } from './i18n/strings.js';
import { createLayout } from './layout.js';
import { Opener } from './open/opener.js';
import { loadSampleIndex, sampleUrl, type SampleEntry } from './open/sample-index.js';
import { ExplainPanel } from './panel/explain-panel.js';
import { OutputPanel } from './panel/output-panel.js';
import { SettingsPanel } from './panel/settings-panel.js';
import { TimelineStrip } from './panel/timeline-strip.js';
import { installKeys } from './playback/keys.js';
import { StageView } from './playback/stage-view.js';
import { Transport } from './playback/transport.js';
import { createPlaceWriter, readPlace } from './playback/url-state.js';
import { OpenFailed, ScoringClient } from './scoring/scoring-client.js';
import { installOperatorProfile } from './scoring/operator-profile.js';
import { defaultSettings } from './scoring/app-settings.js';
import { StripKey } from './panel/strip-key.js';
import { looksLikeLink } from '../share/index.js';

/**
 * Start-up: language, layout, the scoring worker, the built-in samples, then the render loop. Feature
 * modules (label mode, sharing, live) receive the store and the client through `startApp`'s result and
 * plug in with store.addPanel / addKeyHandler / addTimelineLayer.
 */
export interface App {
  store: AppStore;
  scoring: ScoringClient;
  stage: StageView;
}

const LANG_KEY = 'decorum.lang';

export function startApp(root: HTMLElement): App {
  const place = readPlace(location.href);
  const stored = safeStorageGet(LANG_KEY);
  const initial: Locale =
    place.lang === 'ja' || place.lang === 'en'
      ? place.lang
      : stored === 'ja' || stored === 'en'
        ? stored
        : detectLocale(navigator.languages ?? [navigator.language]);
  setLocale(initial);

  const store = new AppStore(defaultSettings());
  installOperatorProfile(store, looksLikeLink(location.href));
  const layout = createLayout(root, store);
  const base = document.baseURI;
  const scoring = new ScoringClient(store, new URL('models/', base).href);

  // Top bar.
  const opener = new Opener(store, {
    // Another sample keeps the play state: paused stays paused (the user was looking at something).
    openSample: (s) => void openSample(s, { autoplay: store.playing || !store.recording }),
    openFile: (f) => void openFile(f),
    openVrm: (f) => void openVrm(f),
  });
  layout.topbarStart.append(opener.element);
  const lang = h(
    'select',
    { class: 'select lang-select', aria: 'lang.label', attrs: { 'data-testid': 'lang-select' } },
    h('option', { attrs: { value: 'en', lang: 'en' }, text: 'English' }),
    h('option', { attrs: { value: 'ja', lang: 'ja' }, text: '日本語' }),
  );
  lang.value = initial;
  lang.addEventListener('change', () => {
    const l = lang.value as Locale;
    setLocale(l);
    safeStorageSet(LANG_KEY, l);
    store.emit('locale', l);
  });
  layout.topbarEnd.append(lang);

  // Stage, panel, dock.
  const stage = new StageView(store, layout.stage, (f) => void openVrm(f));
  const explain = new ExplainPanel(store);
  store.addPanel({ id: 'body-map', title: 'panel.bodyMap', element: explain.bodyMapSection, area: 'side', order: 10 });
  store.addPanel({ id: 'flags', title: 'panel.flags', element: explain.flagsSection, area: 'side', order: 20 });
  store.addPanel({
    id: 'output',
    title: 'panel.output',
    element: new OutputPanel(store).element,
    area: 'side',
    order: 30,
  });
  store.addPanel({
    id: 'settings',
    title: 'settings.label',
    element: new SettingsPanel(store).element,
    area: 'side',
    order: 40,
  });
  const transport = new Transport(store);
  const strip = new TimelineStrip(store);
  layout.transport.append(transport.element, strip.element, new StripKey().element);
  layout.notices.append(new ErrorNotice(store).element);
  installKeys(store);

  async function openSample(s: SampleEntry, opts: { at?: number; autoplay?: boolean }): Promise<void> {
    try {
      await scoring.open(s.file.split('/').pop() ?? s.id, { url: sampleUrl(base, s) }, s.id, opts);
    } catch (e) {
      store.showError({ title: 'error.sampleTitle', message: messageOf(e) });
    }
  }
  async function openFile(f: File): Promise<void> {
    try {
      await scoring.open(f.name, f, null, { autoplay: true });
    } catch (e) {
      store.showError({ title: 'error.title', message: messageOf(e) });
    }
  }
  async function openVrm(f: File): Promise<void> {
    if (!stage.stage) return;
    try {
      await stage.stage.loadVrm(await f.arrayBuffer(), f.name);
      stage.onAvatarChanged();
    } catch (e) {
      store.showError({ title: 'error.vrmTitle', message: messageOf(e) });
    }
  }

  // Samples: the one in the URL (at its time, paused), else the default, playing. A replay link in the
  // fragment wins: sharing opens it (and falls back to the default sample itself if it is broken).
  const linkInUrl = looksLikeLink(location.hash);
  loadSampleIndex(base).then(
    (samples) => {
      opener.setSamples(samples);
      if (store.recording || linkInUrl) return;
      const fromUrl = place.sample ? samples.find((s) => s.id === place.sample) : undefined;
      const s = fromUrl ?? samples.find((x) => x.default) ?? samples[0];
      if (place.sample && !fromUrl) {
        // Never shown as markup, and cut short: the address is anyone's text.
        const id = place.sample
          .replace(/[\u0000-\u001f\u007f]/g, ' ')
          .replace(/: /g, ' ')
          .slice(0, 80);
        store.showError({ title: 'error.noSampleTitle', message: t('error.noSample', { id }), sticky: true });
      }
      if (!s) return;
      if (fromUrl && place.time !== null)
        void openSample(s, { at: Math.round(place.time * CANONICAL_FPS), autoplay: false });
      else void openSample(s, { autoplay: true });
    },
    (e: unknown) => store.showError({ title: 'error.sampleTitle', message: messageOf(e) }),
  );

  // State for tests and for anyone inspecting the page: on the root element, as data attributes.
  store.on('recording', (o) => {
    root.dataset.recording = o.key;
  });
  store.on('progress', (p) => {
    root.dataset.scored = String(p.fresh);
    root.dataset.scoringDone = String(p.done);
  });
  store.on('models', (m) => {
    root.dataset.scoringThreads = String(m.scoringThreads);
  });
  store.on('play', (p) => {
    root.dataset.playing = String(p);
  });
  store.on('frame', (f) => {
    root.dataset.frame = String(f);
  });
  store.on('locale', (l) => {
    root.dataset.locale = l;
  });
  root.dataset.locale = locale();
  root.dataset.playing = 'false';
  root.dataset.frame = '0';

  // The render loop: advance the playhead (never into frames the worker has not scored), draw.
  const writePlace = createPlaceWriter();
  let last = performance.now();
  const tick = (now: number): void => {
    // Real time even when frames are slow (a software renderer); a gap over a second is a hidden tab
    // coming back, not time that played.
    const gap = Math.max(0, (now - last) / 1000);
    const dt = gap > 1 ? 0 : gap;
    last = now;
    transport.setBuffering(store.tick(dt));
    stage.render(now);
    strip.draw();
    root.dataset.stageFrameMs = stage.drawGapMs.toFixed(0);
    root.dataset.stageDraws = String(stage.draws);
    writePlace(store.recording?.sampleId ?? null, store.frame / store.fps, now);
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  return { store, scoring, stage };
}

export function messageOf(e: unknown): string {
  if (e instanceof OpenFailed || e instanceof DecorumError || e instanceof Error) return e.message;
  return t('error.title');
}

function safeStorageGet(k: string): string | null {
  try {
    return localStorage.getItem(k);
  } catch {
    return null;
  }
}

function safeStorageSet(k: string, v: string): void {
  try {
    localStorage.setItem(k, v);
  } catch {
    // Private mode: the choice lasts for this page only.
  }
}
