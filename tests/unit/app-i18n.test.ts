import { describe, expect, it } from 'vitest';
import { detectLocale, setLocale, t } from '../../src/app/i18n/i18n.js';
import { en, ja } from '../../src/app/i18n/strings.js';

const placeholders = (s: string): string[] => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1]!).sort();

describe('app dictionary', () => {
  it('has every English key in Japanese, non-empty, with the same placeholders', () => {
    for (const key of Object.keys(en) as (keyof typeof en)[]) {
      expect(ja[key], key).toBeTruthy();
      expect(placeholders(ja[key]), key).toEqual(placeholders(en[key]));
    }
    expect(Object.keys(ja).sort()).toEqual(Object.keys(en).sort());
  });

  it('picks the language from the browser list, English otherwise', () => {
    expect(detectLocale(['ja-JP', 'en-US'])).toBe('ja');
    expect(detectLocale(['fr-FR', 'ja'])).toBe('ja');
    expect(detectLocale(['en-GB', 'ja'])).toBe('en');
    expect(detectLocale(['de-DE'])).toBe('en');
    expect(detectLocale([])).toBe('en');
  });

  it('fills placeholders', () => {
    setLocale('en');
    expect(t('stage.status.replacing', { parts: 'Right arm' })).toBe('Replacing Right arm');
    setLocale('ja');
    expect(t('stage.status.replacing', { parts: '右腕' })).toBe('右腕 を置き換え中');
    setLocale('en');
  });
});
