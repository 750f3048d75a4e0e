/*
 * The one dictionary is the features' tables merged (src/app/i18n/strings.ts). A spread lets a key that
 * two features define win silently, and a Japanese table built by a cast could lose keys the type would
 * have caught: both are checked here on the tables themselves.
 */
import { describe, expect, it } from 'vitest';
import { en, FEATURE_STRINGS, ja } from '../../../../src/app/i18n/strings.js';

const features = Object.entries(FEATURE_STRINGS) as [
  string,
  { en: Record<string, string>; ja: Record<string, string> },
][];

describe('the dictionary registry', () => {
  it('defines each key in one feature only', () => {
    const owner = new Map<string, string>();
    const twice: string[] = [];
    for (const [name, table] of features) {
      for (const key of Object.keys(table.en)) {
        const first = owner.get(key);
        if (first !== undefined) twice.push(`${key}: ${first} and ${name}`);
        else owner.set(key, name);
      }
    }
    expect(twice).toEqual([]);
  });

  it('gives every feature a Japanese table with exactly its English keys', () => {
    for (const [name, table] of features)
      expect(Object.keys(table.ja).sort(), name).toEqual(Object.keys(table.en).sort());
  });

  it('merges every feature key, with its own text, into the one English and Japanese table', () => {
    const total = features.reduce((n, [, table]) => n + Object.keys(table.en).length, 0);
    expect(Object.keys(en).length).toBe(total);
    expect(Object.keys(ja).length).toBe(total);
    for (const [name, table] of features) {
      for (const [key, text] of Object.entries(table.en))
        expect(en[key as keyof typeof en], `${name} ${key}`).toBe(text);
      for (const [key, text] of Object.entries(table.ja))
        expect(ja[key as keyof typeof ja], `${name} ${key}`).toBe(text);
    }
  });
});
