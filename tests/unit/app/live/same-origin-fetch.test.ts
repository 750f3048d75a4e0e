/*
 * The live worker's same-origin guard (MediaPipe Tasks carries a usage logger that posts to a Google
 * endpoint; it must fail before it leaves the machine), and the bounded statistics of the overlay.
 */
import { describe, expect, it } from 'vitest';
import { blocked, isLocalUrl } from '../../../../src/app/live/same-origin-fetch.js';
import { CounterRate, RateMeter, RecentSamples } from '../../../../src/live/stats.js';

describe('same-origin guard', () => {
  it("tells the app's own URLs from everything else", () => {
    const base = 'http://127.0.0.1:4173/assets/live-worker.js';
    expect(isLocalUrl('/models/model-card.json', base)).toBe(true);
    expect(isLocalUrl('../vendor/mediapipe/pose_landmarker_full.task', base)).toBe(true);
    expect(isLocalUrl('http://127.0.0.1:4173/x', base)).toBe(true);
    expect(isLocalUrl('blob:http://127.0.0.1:4173/5e1f', base)).toBe(true);
    expect(isLocalUrl('data:application/octet-stream;base64,AA==', base)).toBe(true);
    expect(isLocalUrl('https://odml.pa.googleapis.com/v1/log', base)).toBe(false);
    expect(isLocalUrl('http://127.0.0.1:4174/x', base)).toBe(false);
    expect(isLocalUrl('https://cdn.jsdelivr.net/npm/@mediapipe/tasks-vision/wasm', base)).toBe(false);
  });

  it("refuses MediaPipe's logging request in place, without touching the network", async () => {
    const before = blocked.count;
    // The same call MediaPipe's logger makes (vision_bundle: fetch(url, {method: 'POST', ...})).
    await expect(
      fetch('https://odml.pa.googleapis.com/v1/log', { method: 'POST', body: new Uint8Array([1, 2, 3]) }),
    ).rejects.toThrow(/blocked/);
    expect(blocked.count).toBe(before + 1);
    expect(blocked.urls).toContain('https://odml.pa.googleapis.com/v1/log');
  });
});

describe('live statistics', () => {
  it('keeps recent samples only, and gives quantiles of them', () => {
    const r = new RecentSamples(4, 1000);
    for (const [v, t] of [
      [100, 0],
      [1, 900],
      [2, 950],
      [3, 1000],
      [4, 1050],
    ] as const)
      r.push(v, t);
    // Capacity 4 drops the 100; age 1000 ms at t = 2000 keeps only the samples from t >= 1000.
    expect(r.quantile(1, 1100)).toBe(4);
    expect(r.quantile(0.5, 1100)).toBeCloseTo(2.5, 9);
    expect(r.quantile(0, 2000)).toBe(3);
    expect(Number.isNaN(r.quantile(0.5, 5000))).toBe(true);
    r.push(Number.NaN, 5000);
    expect(r.count).toBe(4);
  });

  it('measures rates from events and from counters', () => {
    const m = new RateMeter(2000);
    for (let t = 0; t <= 1000; t += 100) m.tick(t);
    expect(m.rate(1000)).toBeCloseTo(10, 6);
    expect(m.rate(10_000)).toBe(0);
    const c = new CounterRate(2000);
    for (let t = 0; t <= 3000; t += 250) c.push(t, t * 0.015); // 15 frames a second
    expect(c.rate(3000)).toBeCloseTo(15, 6);
    expect(c.rate(9000)).toBe(0);
  });
});
