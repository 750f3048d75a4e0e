/* Camera-to-avatar latency: each frame counted once, the first time it is shown, from its tick. */
import { describe, expect, it } from 'vitest';
import { LatencyMeter } from '../../../src/live/latency-meter.js';
import type { ShownFrames } from '../../../src/live/latency-meter.js';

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
