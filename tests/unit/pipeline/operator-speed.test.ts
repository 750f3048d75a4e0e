import { describe, expect, it } from 'vitest';
import { OperatorSpeed } from '../../../src/pipeline/operator-speed.js';

describe('OperatorSpeed', () => {
  it("gives each joint's 99th-percentile step, never above the true one and within a bin (4%) of it", () => {
    const s = new OperatorSpeed();
    // Joint 3: 1,000 steps 0.0001 .. 0.1 rad; joint 4: ten times faster.
    for (let k = 1; k <= 1000; k++) {
      s.push(3, k * 1e-4);
      s.push(4, k * 1e-3);
    }
    const p99 = 990 * 1e-4;
    expect(s.quantile(3, 0.99)).toBeLessThanOrEqual(p99);
    expect(s.quantile(3, 0.99)).toBeGreaterThan(p99 / 1.05);
    expect(s.quantile(4, 0.99)).toBeLessThanOrEqual(10 * p99);
    expect(s.quantile(4, 0.99)).toBeGreaterThan((10 * p99) / 1.05);
    // A few glitches do not move the 99th percentile much.
    for (let k = 0; k < 5; k++) s.push(3, 2);
    expect(s.quantile(3, 0.99)).toBeLessThanOrEqual(0.1);
  });

  it('trusts nothing before 3 s of a joint, and forgets everything on reset', () => {
    const s = new OperatorSpeed();
    for (let k = 0; k < 89; k++) s.push(0, 0.01);
    expect(s.quantile(0, 0.99)).toBe(Number.POSITIVE_INFINITY);
    s.push(0, 0.01);
    expect(s.quantile(0, 0.99)).toBeLessThanOrEqual(0.01);
    expect(s.quantile(1, 0.99)).toBe(Number.POSITIVE_INFINITY);
    s.reset();
    expect(s.quantile(0, 0.99)).toBe(Number.POSITIVE_INFINITY);
  });

  it('reads a joint that never moves as 0', () => {
    const s = new OperatorSpeed();
    for (let k = 0; k < 100; k++) s.push(2, 0);
    expect(s.quantile(2, 0.99)).toBe(0);
  });
});
