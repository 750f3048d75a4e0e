/* The presence rule: a missed or slow estimate is not "nobody"; the person leaves after N misses and T s. */
import { describe, expect, it } from 'vitest';
import { PRESENCE_RULE, PresenceHold } from '../../../src/live/presence.js';

describe('PresenceHold', () => {
  it('states its rule: 4 estimates in a row and 1 s without a body', () => {
    expect(PRESENCE_RULE).toEqual({ misses: 4, seconds: 1 });
  });

  it('says nobody until a body is found', () => {
    const p = new PresenceHold();
    expect(p.estimate(0, false)).toBe('gone');
    expect(p.person).toBe(false);
    expect(p.estimate(0.1, true)).toBe('person');
    expect(p.person).toBe(true);
  });

  it('holds the person through missed frames at 15 fps, and lets go after the later of 4 misses and 1 s', () => {
    const p = new PresenceHold();
    p.estimate(10, true);
    const verdicts: string[] = [];
    for (let k = 1; k <= 16; k++) verdicts.push(p.estimate(10 + k / 15, false));
    // 4 misses come after 0.27 s, but the time rule is the later one: 1 s is the 15th miss.
    expect(verdicts.slice(0, 14).every((v) => v === 'hold')).toBe(true);
    expect(verdicts[14]).toBe('gone');
    expect(p.person).toBe(false);
    expect(verdicts[15]).toBe('gone');
  });

  it('holds the person through slow estimates: 2 s each, gone only at the 4th miss in a row', () => {
    const p = new PresenceHold();
    p.estimate(0, true);
    expect(p.estimate(2, false)).toBe('hold');
    expect(p.estimate(4, false)).toBe('hold');
    expect(p.estimate(6, false)).toBe('hold');
    expect(p.estimate(8, false)).toBe('gone');
  });

  it('never flickers to nobody while a person is in view and every other estimate misses', () => {
    const p = new PresenceHold();
    const verdicts: string[] = [];
    // 10 s at 3 estimates a second, a slow machine, half of them missing him.
    for (let k = 0; k < 30; k++) verdicts.push(p.estimate(k / 3, k % 2 === 0));
    expect(verdicts.filter((v) => v === 'gone')).toEqual([]);
    expect(p.person).toBe(true);
  });

  it('a body found starts the count again', () => {
    const p = new PresenceHold();
    p.estimate(0, true);
    for (let k = 1; k <= 3; k++) expect(p.estimate(k * 0.5, false)).toBe('hold');
    expect(p.estimate(2, true)).toBe('person');
    for (let k = 1; k <= 3; k++) expect(p.estimate(2 + k * 0.5, false)).toBe('hold');
    expect(p.estimate(4, false)).toBe('gone');
  });

  it('with the camera silent, lets go 1 s after the last body seen', () => {
    const p = new PresenceHold();
    p.estimate(5, true);
    expect(p.silence(5.5)).toBe('hold');
    expect(p.person).toBe(true);
    expect(p.silence(6)).toBe('gone');
    expect(p.person).toBe(false);
    expect(p.silence(7)).toBe('gone');
  });

  it('forgets the person on reset, and takes other rules', () => {
    const p = new PresenceHold({ misses: 1, seconds: 0 });
    p.estimate(0, true);
    expect(p.estimate(0.01, false)).toBe('gone');
    p.estimate(1, true);
    p.reset();
    expect(p.person).toBe(false);
    expect(p.silence(1)).toBe('gone');
  });
});
