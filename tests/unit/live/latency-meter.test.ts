/* Camera-to-avatar latency: each frame counted once, the first time it is shown, from its tick. */
import { describe, expect, it } from 'vitest';
import { LatencyMeter } from '../../../src/live/latency-meter.js';
import type { ShownFrames } from '../../../src/live/latency-meter.js';
import { STAMP, STAMP_COUNT } from '../../../src/live/frame-stamps.js';

const FRAME_MS = 1000 / 30;

/** `length` frames ticked from `t0` at 30 fps, each with a camera frame behind it unless listed. */
function frames(length: number, t0 = 1000, noCamera: number[] = []): ShownFrames {
  const tickTime = Array.from({ length }, (_, i) => t0 + i * FRAME_MS);
  const sourceTime = tickTime.map((t, i) => (noCamera.includes(i) ? Number.NaN : t - 5));
  return { length, tickTime, sourceTime };
}

describe('LatencyMeter', () => {
  it("measures a frame from its tick, the playhead's fraction of a frame included", () => {
    const m = new LatencyMeter();
    const f = frames(20);
    m.shown(f, 5.5, 1400);
    expect(m.median(1400)).toBeCloseTo(1400 - (1000 + 5 * FRAME_MS + 0.5 * FRAME_MS), 9);
  });

  it('counts a frame once: a held playhead adds nothing, and nor does going back', () => {
    const m = new LatencyMeter();
    const f = frames(20);
    m.shown(f, 5, 1300);
    m.shown(f, 5.9, 1900);
    m.shown(f, 3, 2000);
    expect(m.median(2000)).toBeCloseTo(1300 - (1000 + 5 * FRAME_MS), 9);
  });

  it('skips frames with no camera frame behind them and frames not written yet', () => {
    const m = new LatencyMeter();
    m.shown(frames(20, 1000, [4]), 4, 1300);
    m.shown(frames(5), 7, 1300);
    expect(m.median(1300)).toBeNaN();
    // Frame 4 was seen: it is not measured later either.
    m.shown(frames(20), 4.5, 1400);
    expect(m.median(1400)).toBeNaN();
  });

  it('follows the window when it drops its oldest frames', () => {
    const m = new LatencyMeter();
    m.shown(frames(20), 5, 1300);
    m.shift(3);
    // Old frame 5 is now frame 2: not measured again; frame 3 is new.
    const after = frames(17, 1000 + 3 * FRAME_MS);
    m.shown(after, 2, 1500);
    expect(m.median(1500)).toBeCloseTo(1300 - (1000 + 5 * FRAME_MS), 9);
    m.shown(after, 3, 1600);
    const second = 1600 - (1000 + 6 * FRAME_MS);
    expect(m.median(1600)).toBeCloseTo((1300 - (1000 + 5 * FRAME_MS) + second) / 2, 9);
  });

  it('splits each measured frame into hops from its stamps, adding up to its latency', () => {
    const m = new LatencyMeter();
    const f = frames(20);
    // Every frame: estimated 10-60 ms after its camera frame, stepped at 62, received at 70 (page ms).
    const stamps = new Float64Array(20 * STAMP_COUNT);
    for (let i = 0; i < 20; i++) {
      const cam = f.sourceTime[i]!;
      stamps[i * STAMP_COUNT + STAMP.estimateStart] = cam + 10;
      stamps[i * STAMP_COUNT + STAMP.estimateEnd] = cam + 60;
      stamps[i * STAMP_COUNT + STAMP.stepStart] = cam + 62;
      stamps[i * STAMP_COUNT + STAMP.received] = cam + 70;
    }
    const withStamps = { ...f, stamps };
    m.shown(withStamps, 5.5, 1400);
    const h = m.hopMedians(1400);
    const moment = 1000 + 5.5 * FRAME_MS;
    expect(h.capture).toBeCloseTo(10, 9);
    expect(h.estimate).toBeCloseTo(50, 9);
    // The camera frame is 5 ms before the tick; the playhead is half a frame past it.
    expect(h.resample).toBeCloseTo(f.sourceTime[5]! - moment, 9);
    expect(h.lookahead).toBeCloseTo(2, 9);
    expect(h.pipeline).toBeCloseTo(8, 9);
    expect(h.playout).toBeCloseTo(1400 - (f.sourceTime[5]! + 70), 9);
    const sum = h.capture + h.estimate + h.resample + h.lookahead + h.pipeline + h.playout;
    expect(sum).toBeCloseTo(m.median(1400), 9);
    // Draw: on top, from the first show to the next stage draw; a frame shown again adds nothing.
    expect(h.draw).toBeNaN();
    m.shown(withStamps, 5.9, 1410);
    m.drawn(1440);
    expect(m.hopMedians(1440).draw).toBeCloseTo(40, 9);
    m.drawn(1500);
    expect(m.hopMedians(1500).draw).toBeCloseTo(40, 9);
  });

  it('breaks the median latency down by the frames around it, which add up to it', () => {
    const m = new LatencyMeter();
    const n = 25;
    const f = frames(n, 1000);
    // Frame i's capture takes c(i) ms, 0..240 in an order unlike i; each is shown 100 ms after it came.
    const c = (i: number): number => 10 * ((i * 7) % n);
    const stamps = new Float64Array(n * STAMP_COUNT);
    for (let i = 0; i < n; i++) {
      const cam = f.sourceTime[i]!;
      const row = i * STAMP_COUNT;
      stamps[row + STAMP.estimateStart] = cam + c(i);
      stamps[row + STAMP.estimateEnd] = cam + c(i) + 50;
      stamps[row + STAMP.stepStart] = cam + c(i) + 50;
      stamps[row + STAMP.received] = cam + c(i) + 60;
    }
    const withStamps = { ...f, stamps };
    let last = 0;
    for (let i = 0; i < n; i++) {
      const now = f.sourceTime[i]! + c(i) + 160;
      last = Math.max(last, now);
      m.shown(withStamps, i, now);
    }
    const at = m.hopsAtMedian(last);
    const sum = at.capture + at.estimate + at.resample + at.lookahead + at.pipeline + at.playout;
    // Frame i's latency is c(i) + 155 (its camera frame is 5 ms before its tick): the median is 275, and
    // the middle fifth by latency (captures 100..140 ms) averages it.
    expect(m.median(last)).toBeCloseTo(275, 9);
    expect(sum).toBeCloseTo(275, 9);
    expect(at.capture).toBeCloseTo(120, 9);
    expect(at.playout).toBeCloseTo(100, 9);
    expect(at.resample).toBeCloseTo(-5, 9);
  });

  it('measures no hops for frames without stamps', () => {
    const m = new LatencyMeter();
    m.shown(frames(20), 5, 1300);
    expect(m.median(1300)).toBeGreaterThan(0);
    expect(m.hopMedians(1300).capture).toBeNaN();
  });

  it('keeps two seconds, and nothing after a reset', () => {
    const m = new LatencyMeter();
    m.shown(frames(20), 1, 1100);
    expect(m.median(3100)).toBeGreaterThan(0);
    expect(m.median(3101)).toBeNaN();
    m.reset();
    expect(m.median(1100)).toBeNaN();
    m.shown(frames(20), 0, 1100);
    expect(m.median(1100)).toBeCloseTo(100, 9);
  });
});
