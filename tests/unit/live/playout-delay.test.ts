/* The live view's playout delay covers recent lateness at once and gives it back slowly, within bounds. */
import { describe, expect, it } from 'vitest';
import { PlayoutDelay } from '../../../src/live/playout-delay.js';

/** Arrivals every `gap` ms from `from`, each bringing a frame ticked as it arrives: staleness = gap. */
function arrive(d: PlayoutDelay, from: number, gap: number, count: number): number {
  let now = from;
  for (let k = 0; k < count; k++, now += gap) d.arrived(now, now);
  return now - gap;
}

describe('PlayoutDelay', () => {
  it('starts at 120 ms while no lateness is known (the first arrival has nothing to compare with)', () => {
    const d = new PlayoutDelay();
    expect(d.update(0)).toBe(120);
    d.arrived(1000, 1000);
    expect(d.update(1000)).toBe(120);
  });

  it('grows at once to the recent lateness plus 12 ms', () => {
    const d = new PlayoutDelay();
    const now = arrive(d, 0, 200, 10);
    expect(d.update(now)).toBeCloseTo(212, 9);
    expect(d.ms).toBeCloseTo(212, 9);
  });

  it('comes down by 2% of the way each display frame once frames come sooner', () => {
    const d = new PlayoutDelay();
    let now = arrive(d, 0, 200, 10);
    d.update(now);
    // Over 3 s of arrivals 33 ms apart: the late ones have aged out, the wish is 45 ms.
    now = arrive(d, now + 33, 33, 100);
    expect(d.update(now)).toBeCloseTo(212 + (45 - 212) * 0.02, 9);
    for (let k = 0; k < 1000; k++) d.update(now);
    expect(d.ms).toBeCloseTo(45, 3);
  });

  it('keeps to 35..600 ms, with the lookahead on top of both bounds', () => {
    const d = new PlayoutDelay();
    expect(d.update(arrive(d, 0, 2000, 3))).toBe(600);
    d.setLookahead(10);
    expect(d.update(arrive(d, 6000, 2000, 3))).toBeCloseTo(600 + 1000 / 3, 9);
    const fast = new PlayoutDelay();
    const now = arrive(fast, 0, 5, 50);
    for (let k = 0; k < 1000; k++) fast.update(now);
    expect(fast.ms).toBe(35);
    fast.setLookahead(10);
    expect(fast.update(now)).toBeCloseTo(35 + 1000 / 3, 9);
  });

  it('forgets the arrivals of the last session on reset, not the delay', () => {
    const d = new PlayoutDelay();
    const now = arrive(d, 0, 500, 5);
    expect(d.update(now)).toBe(512);
    d.reset();
    // Nothing known: it heads for the default, slowly; the first arrival after the reset is no sample.
    d.arrived(now + 5000, now + 5000);
    expect(d.update(now + 5000)).toBeCloseTo(512 + (120 - 512) * 0.02, 9);
  });
});
