import { afterEach, describe, expect, it } from 'vitest';
import { setLocale } from '../../../../src/app/i18n/i18n.js';
import { FAR_RATIO, ratioLabel } from '../../../../src/app/panel/ratio-label.js';

describe('ratioLabel: a score against its threshold, in words', () => {
  afterEach(() => setLocale('en'));

  it('gives the ratio up to FAR_RATIO, and no more than "over 1,000×" past it', () => {
    expect(ratioLabel(12.2)).toBe('12.2× threshold');
    expect(ratioLabel(FAR_RATIO - 0.6)).toBe('999× threshold');
    // The legs contact at its threshold's floor while the legs crossed.
    expect(ratioLabel(532_020)).toBe('over 1,000× threshold');
    expect(ratioLabel(FAR_RATIO)).toBe('over 1,000× threshold');
    expect(ratioLabel(Number.POSITIVE_INFINITY)).toBe('over 1,000× threshold');
  });

  it('in Japanese too', () => {
    setLocale('ja');
    expect(ratioLabel(12.2)).toBe('しきい値の12.2倍');
    expect(ratioLabel(532_020)).toBe('しきい値の1,000倍超');
  });
});
