/* Camera fps and dropped frames, from the browser's own count (carried across tracks) or the worker's. */
import { describe, expect, it } from 'vitest';
import { CameraFrameCount } from '../../../src/live/camera-frame-count.js';

describe('CameraFrameCount', () => {
  it('reads drops as frames the camera produced that the worker never estimated', () => {
    const c = new CameraFrameCount();
    c.fromWorker(90, 4);
    c.sample(0, 100);
    expect(c.dropped).toBe(10);
  });

  it("carries the counts of earlier tracks: a new track's own count starts again from 0", () => {
    const c = new CameraFrameCount();
    c.sample(0, 0);
    c.fromWorker(90, 0);
    c.sample(1000, 100);
    expect(c.dropped).toBe(10);
    c.newTrack();
    c.fromWorker(110, 0);
    c.sample(1500, 25);
    // 10 before, and this track produced 25 of which 20 were estimated.
    expect(c.dropped).toBe(15);
    // The rate counts 0 -> 125 frames over 1.5 s: no dip or leap at the replug.
    expect(c.fps(1500)).toBeCloseTo(125 / 1.5, 9);
  });

  it("uses the worker's estimate where the browser has no count", () => {
    const c = new CameraFrameCount();
    c.fromWorker(0, 0);
    c.sample(0, undefined);
    c.fromWorker(54, 6);
    c.sample(2000, undefined);
    expect(c.dropped).toBe(6);
    expect(c.fps(2000)).toBeCloseTo(30, 9);
    c.sample(2100, Number.NaN);
    expect(c.dropped).toBe(6);
  });

  it('starts a session with nothing dropped', () => {
    const c = new CameraFrameCount();
    c.fromWorker(50, 0);
    c.sample(0, 80);
    expect(c.dropped).toBe(30);
    c.restart();
    expect(c.dropped).toBe(0);
    c.newTrack();
    c.fromWorker(60, 0);
    c.sample(100, 10);
    expect(c.dropped).toBe(0);
  });
});
