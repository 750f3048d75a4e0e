import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { multiplyAddsPerWindow } from '../../../src/models/network-cost.js';

describe('multiplyAddsPerWindow', () => {
  it('counts 4h(n + h) per LSTM step and n x h per Linear, once per frame of the window', () => {
    const card = { reliability: { window: 2, architecture: 'LSTM(3->2) -> Linear(2->5), per frame' } };
    expect(multiplyAddsPerWindow(card)).toBe(2 * (4 * 2 * (3 + 2) + 2 * 5));
  });

  it("reads the committed model card: 2.38 M a window for the paper's autoencoder with contact channels", () => {
    const card = JSON.parse(readFileSync(new URL('../../../models/model-card.json', import.meta.url), 'utf8'));
    // 81 inputs (75 pose + 6 contact), 64-32-64 units, 30 frames.
    const perFrame = 4 * 64 * (81 + 64) + 4 * 32 * (64 + 32) + 4 * 64 * (32 + 64) + 64 * 81;
    expect(multiplyAddsPerWindow(card)).toBe(30 * perFrame);
  });

  it('is null for a card without such a line', () => {
    expect(multiplyAddsPerWindow({})).toBeNull();
    expect(multiplyAddsPerWindow({ reliability: { window: 30, architecture: 'a transformer' } })).toBeNull();
    expect(multiplyAddsPerWindow({ reliability: { architecture: 'LSTM(3->2)' } })).toBeNull();
  });
});
