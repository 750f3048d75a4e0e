/*
 * The live worker's feed, in simulated time: slow and missed estimates of a person in view never reach
 * the pipeline as "nobody" (the flicker of "Nobody tracked: idle motion"), and a person who leaves does.
 */
import { describe, expect, it } from 'vitest';
import { FEATURE_SIZE, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { PLACED_CONFIDENCE } from '../../../src/core/skeleton/joint-definition.js';
import { LiveFeed } from '../../../src/live/live-feed.js';
import type { LiveTick } from '../../../src/live/resampler.js';
import { generate } from '../../../src/synth/generate.js';

/** A real standing body (a generated idle's first), so a bridge between estimates decodes a real pose. */
const idle = generate({ scenario: 'idle', seconds: 2, seed: 4 }).recording;
const first = idle.present.indexOf(1);
const body = {
  positions: idle.positions.slice(first * FEATURE_SIZE, (first + 1) * FEATURE_SIZE),
  confidence: new Float32Array(JOINT_COUNT).fill(1),
};

interface Sim {
  /** How long one estimate takes, ms. */
  detectMs: number;
  /** Whether the estimate of the frame captured at `captureMs` finds him. */
  found: (captureMs: number, k: number) => boolean;
  seconds: number;
}

/**
 * The worker's loop at 1 ms resolution: a 15 fps camera whose newest frame is read when no estimate
 * runs (reading and converting takes 30 ms), one estimate at a time, and idle ticks tried whenever no
 * job runs (the worker tries every 100 ms; any moment may be one).
 */
function simulate(
  feed: LiveFeed,
  sim: Sim,
): { ticks: LiveTick[]; estimates: number; goneAt: number; lastFound: number } {
  const ticks: LiveTick[] = [];
  let goneAt = Number.NaN;
  let lastFound = Number.NaN;
  let job: { capture: number; k: number; doneAt: number } | null = null;
  let readAt = 0;
  let k = 0;
  for (let now = 0; now < sim.seconds * 1000; now++) {
    if (job && now >= job.doneAt) {
      const found = sim.found(job.capture, job.k);
      const was = feed.person;
      ticks.push(...feed.estimate(job.capture, found ? body : null, now));
      if (found) lastFound = job.capture;
      if (was && !feed.person && Number.isNaN(goneAt)) goneAt = job.capture;
      job = null;
      readAt = now + 30;
    }
    if (!job && now >= readAt) {
      const capture = Math.floor(now / (1000 / 15)) * (1000 / 15);
      feed.cameraFrame(now);
      job = { capture, k: k++, doneAt: now + sim.detectMs };
    }
    if (!job) {
      const idle = feed.idle(now);
      if (idle) ticks.push(...idle);
    }
  }
  return { ticks, estimates: k, goneAt, lastFound };
}

const nobody = (ticks: LiveTick[]): LiveTick[] => ticks.filter((t) => t.positions === null);

describe('LiveFeed', () => {
  it('a slow estimate (1.6 s, a busy machine) is not a pause in the camera: no idle tick, no "nobody"', () => {
    const feed = new LiveFeed();
    const { ticks, estimates } = simulate(feed, { detectMs: 1600, found: () => true, seconds: 20 });
    expect(estimates).toBeGreaterThan(10);
    expect(ticks.length).toBeGreaterThan(10);
    expect(nobody(ticks)).toEqual([]);
    expect(feed.person).toBe(true);
  });

  it('holds him through missed estimates, fast or slow', () => {
    for (const detectMs of [40, 300, 900]) {
      const feed = new LiveFeed();
      // Two estimates in three miss him.
      const { ticks } = simulate(feed, { detectMs, found: (_, k) => k % 3 === 0, seconds: 20 });
      expect(nobody(ticks), `detect ${detectMs} ms`).toEqual([]);
      expect(feed.person).toBe(true);
      // The ticks across the missed estimates were not measured: the bridge places them, as a file's dropout
      // (at 900 ms the found estimates are 2.7 s apart, past the resampler's 1 s blend: the nearest is held).
      const placed = ticks.filter((t) => t.confidence!.every((c) => c === PLACED_CONFIDENCE));
      if (detectMs < 900) expect(placed.length, `detect ${detectMs} ms`).toBeGreaterThan(ticks.length / 3);
      expect(ticks.every((t) => t.positions!.every(Number.isFinite))).toBe(true);
    }
  });

  it('keeps a slow machine’s estimates measured (one every 0.2-0.33 s), so the detector still scores him', () => {
    for (const detectMs of [170, 300]) {
      const feed = new LiveFeed();
      const { ticks } = simulate(feed, { detectMs, found: () => true, seconds: 10 });
      const placed = ticks.filter((t) => t.confidence!.every((c) => c === PLACED_CONFIDENCE));
      // Only the first step, before the pace is known, is bridged.
      expect(placed.length, `detect ${detectMs} ms`).toBeLessThan(12);
      expect(ticks.length).toBeGreaterThan(250);
    }
  });

  it('lets him go once he has left: 4 estimates in a row and 1 s without him, then idle motion', () => {
    const feed = new LiveFeed();
    const leftAt = 5000;
    const { ticks, goneAt, lastFound } = simulate(feed, { detectMs: 40, found: (c) => c < leftAt, seconds: 10 });
    // The rule lets go 1 s after his last frame (at 15 fps many more than 4 estimates), at the first
    // frame after that.
    expect(goneAt - lastFound).toBeGreaterThanOrEqual(1000);
    expect(goneAt - lastFound).toBeLessThan(1000 + 1000 / 15 + 1);
    // Until then the pipeline saw him; the empty frame goes in then: nobody from then on.
    const first = nobody(ticks)[0];
    expect(first).toBeDefined();
    expect(first!.time * 1000).toBeGreaterThan(lastFound + 400);
    expect(first!.sourceTime * 1000).toBeCloseTo(goneAt, 6);
    expect(ticks.filter((t) => t.time > first!.time && t.positions)).toEqual([]);
    expect(feed.person).toBe(false);
  });

  it('plays idle ticks when the camera sends nothing, 1.5 s after its last frame and 1 s after him', () => {
    const feed = new LiveFeed();
    feed.cameraFrame(0);
    expect(feed.estimate(0, body, 50)).toHaveLength(1);
    expect(feed.idle(1000)).toBeNull(); // frames came recently
    expect(feed.idle(1550)).toEqual(expect.any(Array)); // 1.5 s after the last estimate; he was seen 1.55 s ago
    expect(feed.person).toBe(false);
    const again = feed.idle(1640)!;
    expect(again.every((t) => t.positions === null)).toBe(true);
  });

  it('with nobody ever seen, the idle ticks run as before (no camera, pose still loading)', () => {
    const feed = new LiveFeed();
    const ticks: LiveTick[] = [];
    for (let now = 1500; now < 3500; now += 100) ticks.push(...(feed.idle(now) ?? []));
    expect(ticks.length).toBeGreaterThan(50);
    expect(nobody(ticks)).toHaveLength(ticks.length);
  });
});
