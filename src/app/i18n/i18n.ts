import { LOCALES, type Locale, type StringKey } from './strings.js';

/**
 * The current language and translation. Static text is marked in the DOM (data-i18n for text,
 * data-i18n-aria-label / -title / -placeholder for attributes) and re-applied on a language change;
 * dynamic text is rendered by its module with t() and re-rendered on the 'locale' listener.
 */
let current: Locale = 'en';
const listeners = new Set<(l: Locale) => void>();

export function detectLocale(languages: readonly string[]): Locale {
  for (const l of languages) {
    const base = l.toLowerCase().split('-')[0];
    if (base === 'ja') return 'ja';
    if (base === 'en') return 'en';
  }
  return 'en';
}

export function locale(): Locale {
  return current;
}

export function setLocale(l: Locale, root?: ParentNode): void {
  current = l;
  if (typeof document !== 'undefined') {
    document.documentElement.lang = l;
    applyTranslations(root ?? document);
  }
  for (const fn of listeners) fn(l);
}

export function onLocale(fn: (l: Locale) => void): () => void {
  listeners.add(fn);
  return () => listeners.delete(fn);
}

export function t(key: StringKey, params?: Record<string, string | number>): string {
  let s: string = LOCALES[current][key] ?? LOCALES.en[key];
  if (params) for (const [k, v] of Object.entries(params)) s = s.split(`{${k}}`).join(String(v));
  return s;
}

const ATTRS = ['aria-label', 'title', 'placeholder', 'aria-description'] as const;

export function applyTranslations(root: ParentNode): void {
  root.querySelectorAll<HTMLElement>('[data-i18n]').forEach((el) => {
    el.textContent = t(el.dataset.i18n as StringKey);
  });
  for (const a of ATTRS) {
    root.querySelectorAll<HTMLElement>(`[data-i18n-${a}]`).forEach((el) => {
      el.setAttribute(a, t(el.getAttribute(`data-i18n-${a}`) as StringKey));
    });
  }
}

/** Number formatting that follows the language (decimal point is the same in both, but keep one place). */
export function fmt(n: number, digits = 2): string {
  return n.toLocaleString(current === 'ja' ? 'ja-JP' : 'en-US', {
    minimumFractionDigits: digits,
    maximumFractionDigits: digits,
  });
}

/** m:ss.s, rounded to the tenth first (59.96 s is 1:00.0, never 0:60.0; 9.96 s is 0:10.0, never 0:010.0). */
export function fmtTime(seconds: number): string {
  const tenths = Number.isFinite(seconds) ? Math.round(Math.max(0, seconds) * 10) : 0;
  const m = Math.floor(tenths / 600);
  const rest = tenths - m * 600;
  const sec = Math.floor(rest / 10);
  return `${m}:${sec < 10 ? '0' : ''}${sec}.${rest % 10}`;
}

/**
 * A half-open range of frames [start, end) as times, "0:12.0–0:13.5". A range too short to show two
 * different times (a single frame is 1/30 s) says its start and how many frames: "0:12.0 (1 frame)".
 */
export function fmtRange(start: number, end: number, fps: number): string {
  const a = fmtTime(start / fps);
  const b = fmtTime(end / fps);
  if (a !== b) return `${a}–${b}`;
  const count = Math.max(1, Math.round(end - start));
  return t(count === 1 ? 'time.oneFrame' : 'time.frames', { time: a, count });
}

/** How many times its threshold a score is, for people: "12.2", "0.8", "120" (no decimals from 100). */
export function fmtRatio(ratio: number): string {
  if (!Number.isFinite(ratio)) return ratio > 0 ? '∞' : '—';
  const r = Math.max(0, ratio);
  return fmt(r, r >= 99.95 ? 0 : 1);
}
