import { errorEn, errorJa } from '../errors/error-strings.js';
import { labelEn, labelJa } from '../label/label-strings.js';
import { liveEn, liveJa } from '../live/live-strings.js';
import { openEn, openJa } from '../open/open-strings.js';
import { panelEn, panelJa } from '../panel/panel-strings.js';
import { playbackEn, playbackJa } from '../playback/playback-strings.js';
import { scoringEn, scoringJa } from '../scoring/scoring-strings.js';
import { shareEn, shareJa } from '../share/share-strings.js';
import { shellEn, shellJa } from './shell-strings.js';

/**
 * Every string the app shows, in English and Japanese: one dictionary, so there is one lookup (t() in
 * i18n.ts) and nothing is left untranslated. Each feature keeps its own table beside its code
 * (src/app/<feature>/<feature>-strings.ts; the whole shell's in shell-strings.ts), typed so that its
 * Japanese has exactly its English keys; this registry merges them. A key two features both defined
 * would silently keep the later text here, so tests/unit/app/i18n/strings.test.ts checks that the
 * tables' keys are disjoint. Placeholders are {name}.
 */
export const FEATURE_STRINGS = {
  shell: { en: shellEn, ja: shellJa },
  open: { en: openEn, ja: openJa },
  playback: { en: playbackEn, ja: playbackJa },
  panel: { en: panelEn, ja: panelJa },
  label: { en: labelEn, ja: labelJa },
  scoring: { en: scoringEn, ja: scoringJa },
  error: { en: errorEn, ja: errorJa },
  share: { en: shareEn, ja: shareJa },
  live: { en: liveEn, ja: liveJa },
} as const;

export const en = {
  ...shellEn,
  ...openEn,
  ...playbackEn,
  ...panelEn,
  ...labelEn,
  ...scoringEn,
  ...errorEn,
  ...shareEn,
  ...liveEn,
} as const;

export type StringKey = keyof typeof en;

export const ja: { readonly [K in StringKey]: string } = {
  ...shellJa,
  ...openJa,
  ...playbackJa,
  ...panelJa,
  ...labelJa,
  ...scoringJa,
  ...errorJa,
  ...shareJa,
  ...liveJa,
};

export const LOCALES = { en, ja } as const;
export type Locale = keyof typeof LOCALES;
