/*
 * The explanation panel's line for untracked parts (guessed or filled-in joints, never measured): which parts, in both
 * languages, and nothing at all when every part is tracked. Never worded as a replacement.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { PART_COUNT, PART_NAMES } from '../../../../src/core/skeleton/joints.js';
import { setLocale, t } from '../../../../src/app/i18n/i18n.js';
import { untrackedLine, untrackedParts } from '../../../../src/app/panel/untracked-line.js';

const bits = (...parts: (typeof PART_NAMES)[number][]): Uint8Array => {
  const b = new Uint8Array(PART_COUNT);
  for (const p of parts) b[PART_NAMES.indexOf(p)] = 1;
  return b;
};

describe('untrackedLine', () => {
  afterEach(() => setLocale('en'));

  it('names the untracked parts in English', () => {
    setLocale('en');
    expect(untrackedLine(bits('left_leg'))).toBe(
      'Not tracked (not measured: guessed by the sensor, or filled in while the person was briefly lost): Left leg',
    );
    expect(untrackedLine(bits('right_leg', 'left_arm'))).toBe(
      'Not tracked (not measured: guessed by the sensor, or filled in while the person was briefly lost): Left arm, Right leg',
    );
  });

  it('names them in Japanese, joined as a Japanese list', () => {
    setLocale('ja');
    expect(untrackedLine(bits('left_leg'))).toBe(
      '追跡されていません（測定なし: センサーの推定、または一時的に見失った間の補間）: 左脚',
    );
    expect(untrackedLine(bits('left_arm', 'right_leg'))).toBe(
      '追跡されていません（測定なし: センサーの推定、または一時的に見失った間の補間）: 左腕、右脚',
    );
  });

  it('says nothing when every part is tracked or there is no frame', () => {
    expect(untrackedLine(new Uint8Array(PART_COUNT))).toBe('');
    expect(untrackedLine(null)).toBe('');
    expect(untrackedParts(undefined)).toEqual([]);
  });

  it('lists every part when all are untracked, and never calls them replaced', () => {
    for (const l of ['en', 'ja'] as const) {
      setLocale(l);
      const line = untrackedLine(new Uint8Array(PART_COUNT).fill(1));
      for (const p of PART_NAMES) expect(line).toContain(t(`part.${p}`));
      expect(line).not.toContain(t('stage.status.replacing', { parts: '' }).trim());
      expect(line).not.toMatch(/replac|inappropriate|置き換え|不適切/i);
    }
  });

  it('reads the bits as they sit in a track (any non-zero is untracked)', () => {
    expect(untrackedParts(Uint8Array.from([0, 1, 0, 0, 0, 255]))).toEqual([1, 5]);
  });
});
