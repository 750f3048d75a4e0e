import { describe, expect, it } from 'vitest';
import type { LiveTick } from '../../../src/live/resampler.js';
import { TickDelay } from '../../../src/live/tick-delay.js';

const tick = (index: number): LiveTick => ({
  index,
  time: index / 30,
  sourceTime: index / 30,
  positions: null,
  confidence: null,
});

describe('tick delay', () => {
  it('pairs each delayed output with its own tick, oldest first, and forgets them on clear', () => {
    const d = new TickDelay();
    const paired: number[] = [];
    // A pipeline 3 frames behind: outputs from the 4th step on.
    for (let i = 0; i < 10; i++) {
      d.push(tick(i), i % 2 === 0);
      if (i >= 3) {
        const w = d.take();
        paired.push(w.tick.index);
        expect(w.camera).toBe(w.tick.index % 2 === 0);
      }
    }
    expect(paired).toEqual([0, 1, 2, 3, 4, 5, 6]);
    expect(d.length).toBe(3);
    // Without estimate times they are unknown.
    expect(d.take().estimate.start).toBeNaN();
    d.clear();
    expect(d.length).toBe(0);
    expect(() => d.take()).toThrow(/more frames than it took/);
  });

  it("keeps each tick's estimate times with it while it waits", () => {
    const d = new TickDelay();
    d.push(tick(0), true, { start: 10, end: 60 });
    d.push(tick(1), true, { start: 70, end: 120 });
    expect(d.take().estimate).toEqual({ start: 10, end: 60 });
    expect(d.take().estimate).toEqual({ start: 70, end: 120 });
  });
});
