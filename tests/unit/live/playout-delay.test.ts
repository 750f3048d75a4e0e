/*
 * The live view's playout delay covers recent lateness at once and gives it back slowly, within bounds;
 * stalls (beyond the cap, or twice the usual wait) are not lateness it covers.
 */
import { describe, expect, it } from 'vitest';
import { PlayoutDelay } from '../../../src/live/playout-delay.js';

/** Arrivals every `gap` ms from `from`, each bringing a frame ticked as it arrives: staleness = gap. */
function arrive(d: PlayoutDelay, from: number, gap: number, count: number): number {
  let now = from;
  for (let k = 0; k < count; k++, now += gap) d.arrived(now, now);
  return now - gap;
}

/** Display frames at `now` until the delay has come down to what it wants. */
function settle(d: PlayoutDelay, now: number): void {
  for (let k = 0; k < 1000; k++) d.update(now);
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
    expect(d.update(arrive(d, 0, 595, 5))).toBe(600);
    d.setLookahead(10);
    // Every frame 10 frames later, by design: 595 ms of jitter on top of it is still covered.
    const late = (n: number): void => {
      for (let k = 0; k < n; k++) d.arrived(10_000 + k * 595, 10_000 + k * 595 - 1000 / 3);
    };
    late(5);
    expect(d.update(10_000 + 4 * 595)).toBeCloseTo(600 + 1000 / 3, 9);
    const fast = new PlayoutDelay();
    const now = arrive(fast, 0, 5, 50);
    for (let k = 0; k < 1000; k++) fast.update(now);
    expect(fast.ms).toBe(35);
    fast.setLookahead(10);
    expect(fast.update(now)).toBeCloseTo(35 + 1000 / 3, 9);
  });

  it('does not cover a stall beyond the cap: the delay stays, and the arrival says it ended one', () => {
    const d = new PlayoutDelay();
    let now = arrive(d, 0, 100, 20);
    settle(d, now);
    expect(d.ms).toBeCloseTo(112, 3);
    now += 700;
    expect(d.arrived(now, now)).toBe(true);
    expect(d.update(now)).toBeCloseTo(112, 3);
    expect(d.arrived(now + 100, now + 100)).toBe(false);
    // Beyond the cap even when that is the usual wait: no delay within bounds covers it.
    const slow = new PlayoutDelay();
    slow.arrived(0, 0);
    for (let k = 1; k < 6; k++) expect(slow.arrived(k * 650, k * 650)).toBe(true);
    expect(slow.update(6 * 650)).toBe(120);
  });

  it('does not cover a wait over twice the usual one, but covers a source slow throughout', () => {
    const d = new PlayoutDelay();
    let now = arrive(d, 0, 100, 20);
    settle(d, now);
    now += 250;
    expect(d.arrived(now, now)).toBe(true);
    expect(d.update(now)).toBeCloseTo(112, 3);
    // Waits under twice the usual are jitter: covered.
    for (let k = 0; k < 5; k++) {
      now += 180;
      expect(d.arrived(now, now)).toBe(false);
    }
    expect(d.update(now)).toBeCloseTo(192, 9);
    // Two poses a second, steadily: that is the usual wait, and covered.
    const slow = new PlayoutDelay();
    expect(slow.update(arrive(slow, 0, 500, 10))).toBeCloseTo(512, 9);
  });

  it('counts the lookahead out of the usual wait: a stall is twice the jitter, not twice the lookahead', () => {
    const d = new PlayoutDelay();
    d.setLookahead(10);
    const la = 1000 / 3;
    let now = 0;
    for (let k = 0; k < 20; k++, now += 100) d.arrived(now, now - la);
    // 100 ms apart plus the lookahead is the usual; 300 ms (under twice the whole 433) is a stall.
    expect(d.arrived(now + 200, now + 200 - la)).toBe(true);
    // 150 ms of it, the lookahead on top, is under twice the usual 100: jitter.
    expect(d.arrived(now + 350, now + 350 - la)).toBe(false);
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
