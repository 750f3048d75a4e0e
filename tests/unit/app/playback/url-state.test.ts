import { describe, expect, it } from 'vitest';
import { readPlace, withPlace } from '../../../../src/app/playback/url-state.js';

describe('app URL place', () => {
  it('round-trips sample and time and leaves the fragment alone', () => {
    const href = withPlace('http://127.0.0.1:4173/?lang=ja#v=1.abc', 'nose-scratch', 12.345);
    const u = new URL(href);
    expect(u.hash).toBe('#v=1.abc');
    expect(u.searchParams.get('lang')).toBe('ja');
    const p = readPlace(href);
    expect(p.sample).toBe('nose-scratch');
    expect(p.time).toBeCloseTo(12.35, 5);
    expect(p.lang).toBe('ja');
  });

  it('drops sample and time for a file', () => {
    const href = withPlace('http://x/?sample=a&t=3', null, 5);
    expect(readPlace(href)).toEqual({ sample: null, time: null, lang: null });
  });

  it('ignores a time that is not a non-negative number', () => {
    expect(readPlace('http://x/?sample=a&t=abc').time).toBeNull();
    expect(readPlace('http://x/?sample=a&t=-2').time).toBeNull();
    expect(readPlace('http://x/?sample=a&t=Infinity').time).toBeNull();
  });
});
