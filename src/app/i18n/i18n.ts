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
  return n.toLocaleString(current === 'ja' ? 'ja-JP' : 'en-US', { minimumFractionDigits: digits, maximumFractionDigits: digits });
}

/** m:ss.s */
export function fmtTime(seconds: number): string {
  const s = Math.max(0, seconds);
  const m = Math.floor(s / 60);
  const rest = s - m * 60;
  return `${m}:${rest < 10 ? '0' : ''}${rest.toFixed(1)}`;
}
