/* Camera rate -> 30 fps: tick times, blends between detections, nearest at a body's edges, jumps. */
import { describe, expect, it } from 'vitest';
import { FEATURE_SIZE, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { LiveResampler } from '../../../src/live/resampler.js';

const pose = (v: number): Float32Array => new Float32Array(FEATURE_SIZE).fill(v);
const conf = (v: number): Float32Array => new Float32Array(JOINT_COUNT).fill(v);

describe('LiveResampler', () => {
  it('turns a 15 fps camera into 30 fps ticks, blending between detections', () => {
    const r = new LiveResampler();
    const ticks = [];
    for (let k = 0; k < 16; k++) ticks.push(...r.push(10 + k / 15, pose(k), conf(0.5)));
    // 15 camera frames after the first span 1 s: 30 more ticks, plus tick 0.
    expect(ticks.map((t) => t.index)).toEqual(Array.from({ length: 31 }, (_, i) => i));
    ticks.forEach((t, i) => expect(t.time).toBeCloseTo(10 + i / 30, 9));
    // Tick 2k falls on camera frame k; tick 2k+1 halfway to the next.
    expect(ticks[6]!.positions![0]).toBeCloseTo(3, 5);
    expect(ticks[7]!.positions![10]).toBeCloseTo(3.5, 5);
    expect(ticks[7]!.confidence![3]).toBeCloseTo(0.5, 6);
    // Latency is measured from the newest camera frame behind the tick.
    expect(ticks[7]!.sourceTime).toBeCloseTo(10 + 4 / 15, 9);
  });

  it('releases only ticks up to the newest detection (no waiting for the future)', () => {
    const r = new LiveResampler();
    r.push(0, pose(0), null);
    expect(r.push(0.02, pose(1), null)).toEqual([]);
    const t = r.push(0.05, pose(2), null);
    expect(t.map((x) => x.index)).toEqual([1]);
    expect(t[0]!.time).toBeLessThanOrEqual(0.05);
    // A detection at or before the previous one is ignored.
    expect(r.push(0.05, pose(3), null)).toEqual([]);
    expect(r.push(0.01, pose(3), null)).toEqual([]);
  });

  it('does not fade a body in or out: next to an empty frame the nearer detection wins', () => {
    const r = new LiveResampler();
    r.push(0, null, null);
    const t = r.push(0.1, pose(5), conf(1)); // ticks at 1/30 and 2/30 s
    expect(t).toHaveLength(3);
    expect(t[0]!.positions).toBeNull(); // 0.033 is nearer the empty frame at 0
    expect(t[1]!.positions![0]).toBe(5); // 0.067 is nearer the body at 0.1
    const gone = r.push(0.2, null, null);
    expect(gone[0]!.positions![0]).toBe(5);
    expect(gone.at(-1)!.positions).toBeNull();
    // A body without confidence counts as fully confident.
    expect(t[2]!.confidence![0]).toBe(1);
  });

  it('holds rather than blends across a long gap between detections', () => {
    const r = new LiveResampler({ maxBlendGap: 0.25 });
    r.push(0, pose(0), null);
    const t = r.push(0.45, pose(10), null);
    expect(t.map((x) => x.positions![0])).toEqual([0, 0, 0, 0, 0, 0, 10, 10, 10, 10, 10, 10, 10]);
  });

  it('blends across a stall in pose estimation by default (a held pose and a jump would pop)', () => {
    const r = new LiveResampler();
    r.push(0, pose(0), null);
    const t = r.push(0.8, pose(24), null); // 24 ticks owed
    const xs = t.map((x) => x.positions![0]!);
    expect(xs).toHaveLength(24);
    for (let k = 1; k < xs.length; k++) expect(xs[k]! - xs[k - 1]!).toBeCloseTo(1, 4);
  });

  it('jumps to the present after a long silence instead of running the backlog', () => {
    const r = new LiveResampler({ maxBacklog: 1 });
    r.push(0, pose(0), null);
    const t = r.push(60, pose(1), null);
    expect(t).toHaveLength(1);
    expect(t[0]!.index).toBe(1800);
    expect(t[0]!.time).toBeCloseTo(60, 9);
    expect(r.skipped).toBe(1799);
    const next = r.push(60 + 1 / 30, pose(2), null);
    expect(next.map((x) => x.index)).toEqual([1801]);
  });

  it('copies its inputs, so a reused detection buffer cannot change emitted ticks', () => {
    const r = new LiveResampler();
    const buf = pose(1);
    const [t0] = r.push(0, buf, null);
    buf.fill(9);
    expect(t0!.positions![0]).toBe(1);
    expect(() => r.push(1, new Float32Array(3), null)).toThrow(RangeError);
  });
});
