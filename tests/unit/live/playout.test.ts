/* The live playhead follows its target like motion: no leaps on a late batch or a longer delay. */
import { describe, expect, it } from 'vitest';
import { PlayoutFollower } from '../../../src/live/playout.js';

const RAF = 1000 / 60;

describe('PlayoutFollower', () => {
  it('plays on the target while it moves at real time', () => {
    const p = new PlayoutFollower();
    for (let k = 0; k < 100; k++) expect(p.next(10 + k * 0.5, 200, k * RAF)).toBeCloseTo(10 + k * 0.5, 9);
  });

  it('catches up with a late batch at most 1.5x real time, and never passes the newest frame', () => {
    const p = new PlayoutFollower();
    p.next(10, 10, 0); // starved: held at the newest frame
    let pos = 10;
    let steps = 0;
    for (let k = 1; k < 200; k++) {
      // Ten frames arrived at once; the target leapt to 20 and moves on at real time.
      const target = 20 + k * 0.5;
      const next = p.next(target, 1000, k * RAF);
      if (next === target) break;
      expect(next - pos).toBeLessThanOrEqual(0.75 + 1e-9);
      expect(next - pos).toBeGreaterThanOrEqual(0);
      pos = next;
      steps++;
    }
    expect(steps).toBeGreaterThan(20); // it took a while, not one leap
    expect(steps).toBeLessThan(60);
    expect(p.next(100, 25, 300 * RAF)).toBeLessThanOrEqual(25);
  });

  it('never goes back when the delay grows: slows to half speed until the target is ahead again', () => {
    const p = new PlayoutFollower();
    p.next(50, 100, 0);
    let pos = 50;
    for (let k = 1; k < 100; k++) {
      const next = p.next(40 + k * 0.5, 100, k * RAF); // the target leapt 10 frames back
      expect(next - pos).toBeGreaterThanOrEqual(0.25 - 1e-9);
      expect(next - pos).toBeLessThanOrEqual(0.75 + 1e-9);
      pos = next;
    }
    expect(pos).toBeCloseTo(40 + 99 * 0.5, 9); // converged
  });

  it('after skipAhead, jumps to the next target ahead once (never to one behind)', () => {
    const p = new PlayoutFollower();
    p.next(10, 10, 0);
    p.skipAhead();
    expect(p.next(25, 40, RAF)).toBe(25);
    // Once: the next leap is caught up with like motion again.
    expect(p.next(35, 40, 2 * RAF)).toBeCloseTo(25 + 0.75, 9);
    p.skipAhead();
    expect(p.next(20, 40, 3 * RAF)).toBeCloseTo(25.75 + 0.25, 9);
    expect(p.next(40, 40, 4 * RAF)).toBeCloseTo(26 + 0.75, 9);
  });

  it('jumps only to a target more than a second away, and moves with the window when it drops frames', () => {
    const p = new PlayoutFollower();
    p.next(10, 100, 0);
    expect(p.next(80, 100, RAF)).toBe(80);
    p.shift(60);
    expect(p.next(20.5, 100, 2 * RAF)).toBeCloseTo(20.5, 9);
    p.reset();
    expect(p.next(5, 100, 3 * RAF)).toBe(5);
  });
});
