import { describe, expect, it } from 'vitest';
import { detectLocale, fmtRange, fmtRatio, fmtTime, setLocale, t } from '../../../../src/app/i18n/i18n.js';
import { en, ja } from '../../../../src/app/i18n/strings.js';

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
    expect(t('stage.status.replacing', { parts: '右腕' })).toBe('右腕を置き換え中');
    setLocale('en');
  });
});

describe('times and ratios everyone reads', () => {
  it('rounds to the tenth before it pads: no "0:60.0", no "0:010.0"', () => {
    expect(fmtTime(0)).toBe('0:00.0');
    expect(fmtTime(9.94)).toBe('0:09.9');
    expect(fmtTime(9.96)).toBe('0:10.0');
    expect(fmtTime(9.999)).toBe('0:10.0');
    expect(fmtTime(10)).toBe('0:10.0');
    expect(fmtTime(59.94)).toBe('0:59.9');
    expect(fmtTime(59.96)).toBe('1:00.0');
    expect(fmtTime(59.999)).toBe('1:00.0');
    expect(fmtTime(60)).toBe('1:00.0');
    expect(fmtTime(61.05)).toBe('1:01.1');
    expect(fmtTime(119.97)).toBe('2:00.0');
    expect(fmtTime(3599.99)).toBe('60:00.0');
    // Frame times at 30 fps: frame 1799 is 59.967 s.
    expect(fmtTime(1799 / 30)).toBe('1:00.0');
    expect(fmtTime(299 / 30)).toBe('0:10.0');
    expect(fmtTime(-1)).toBe('0:00.0');
    expect(fmtTime(Number.NaN)).toBe('0:00.0');
    // Every tenth of the first ten minutes reads m:ss.s with seconds below 60.
    for (let k = 0; k < 6000; k++) expect(fmtTime(k / 10 + 0.04)).toMatch(/^\d+:[0-5]\d\.\d$/);
  });

  it('says a range too short for two times in frames, never "0:12.0–0:12.0"', () => {
    setLocale('en');
    expect(fmtRange(360, 361, 30)).toBe('0:12.0 (1 frame)');
    expect(fmtRange(2, 4, 30)).toBe('0:00.1 (2 frames)');
    expect(fmtRange(360, 362, 30)).toBe('0:12.0–0:12.1');
    expect(fmtRange(360, 375, 30)).toBe('0:12.0–0:12.5');
    expect(fmtRange(0, 1800, 30)).toBe('0:00.0–1:00.0');
    setLocale('ja');
    expect(fmtRange(360, 361, 30)).toBe('0:12.0（1 フレーム）');
    setLocale('en');
  });

  it('says how many times its threshold a score is', () => {
    setLocale('en');
    expect(fmtRatio(7100.16 / 582.01)).toBe('12.2');
    expect(fmtRatio(0.84)).toBe('0.8');
    expect(fmtRatio(1)).toBe('1.0');
    expect(fmtRatio(99.96)).toBe('100');
    expect(fmtRatio(1234.5)).toBe('1,235');
    expect(fmtRatio(Infinity)).toBe('∞');
    expect(t('panel.flags.ratio', { ratio: fmtRatio(12.2) })).toBe('12.2× threshold');
    setLocale('ja');
    expect(t('panel.flags.ratio', { ratio: fmtRatio(12.2) })).toBe('しきい値の12.2倍');
    setLocale('en');
  });

  it('puts no space between a Japanese word filled in and the Japanese around it', () => {
    // Parts, joints and methods are Japanese words: "右腕を置き換え中", not "右腕 を置き換え中".
    const jaWords = ['parts', 'part', 'method', 'joints'];
    const kana = /[\u3040-\u30ff\u3400-\u9fff]/;
    for (const [key, s] of Object.entries(ja)) {
      for (const w of jaWords) {
        const at = s.indexOf(`{${w}}`);
        if (at < 0) continue;
        const before = s.slice(0, at);
        const after = s.slice(at + w.length + 2);
        expect(/ $/.test(before) && kana.test(before.at(-2) ?? ''), `${key}: space before {${w}}`).toBe(false);
        expect(/^ /.test(after) && kana.test(after[1] ?? ''), `${key}: space after {${w}}`).toBe(false);
      }
    }
  });
});
