/* A live frame's stage times split its camera-to-avatar latency into hops that add up to it. */
import { describe, expect, it } from 'vitest';
import { HOPS, hopsOf, noStamps, STAMP, STAMP_COUNT } from '../../../src/live/frame-stamps.js';

describe('hopsOf', () => {
  it('gives each hop from the stamps of its row, and they add up to shown - moment', () => {
    const stamps = new Float64Array(2 * STAMP_COUNT).fill(Number.NaN);
    const row = STAMP_COUNT; // row 1
    stamps[row + STAMP.estimateStart] = 1030;
    stamps[row + STAMP.estimateEnd] = 1080;
    stamps[row + STAMP.stepStart] = 1090;
    stamps[row + STAMP.received] = 1100;
    // Camera frame at 1010, shown as the moment 990 (its tick, older: it waited for that frame) at 1250.
    const h = hopsOf(1010, 990, stamps, 1, 1250);
    expect(h).toEqual({
      capture: 20,
      estimate: 50,
      resample: 20,
      lookahead: 10,
      pipeline: 10,
      playout: 150,
      draw: Number.NaN,
    });
    const sum = HOPS.filter((k) => k !== 'draw').reduce((a, k) => a + h[k], 0);
    expect(sum).toBe(1250 - 990);
  });

  it('leaves a hop with no stamp unknown', () => {
    const h = hopsOf(1010, 990, noStamps(), 0, 1250);
    expect(h.capture).toBeNaN();
    expect(h.resample).toBe(20);
    expect(h.playout).toBeNaN();
  });
});
