/* Camera rate -> 30 fps: tick times, blends between detections, the bridge across a gap, nearest at a body's edges, jumps. */
import { describe, expect, it } from 'vitest';
import { FEATURE_SIZE, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { boneLengthsOf } from '../../../src/core/features/bone-lengths.js';
import { decodePose, encodePose } from '../../../src/core/features/pose-features.js';
import { fromAxisAngle, fromRotationVector, multiply, toRotationVector } from '../../../src/core/math/quat.js';
import { bridgeShortGaps } from '../../../src/core/recording/gap-bridge.js';
import { PLACED_CONFIDENCE } from '../../../src/core/skeleton/joint-definition.js';
import { J } from '../../../src/core/skeleton/joints.js';
import { LiveResampler, type LiveTick } from '../../../src/live/resampler.js';
import { generate } from '../../../src/synth/generate.js';

const pose = (v: number): Float32Array => new Float32Array(FEATURE_SIZE).fill(v);
const conf = (v: number): Float32Array => new Float32Array(JOINT_COUNT).fill(v);
const dist = (p: Float32Array, i: number, j: number): number =>
  Math.hypot(p[i * 3]! - p[j * 3]!, p[i * 3 + 1]! - p[j * 3 + 1]!, p[i * 3 + 2]! - p[j * 3 + 2]!);

/** A person standing (a generated idle's first body), then with the right upper arm raised 2.4 rad, 0.2 m on. */
function twoBodies(): { a: Float32Array; b: Float32Array } {
  const src = generate({ scenario: 'idle', seconds: 3, seed: 4 }).recording;
  const first = src.present.indexOf(1);
  const a = src.positions.slice(first * FEATURE_SIZE, (first + 1) * FEATURE_SIZE);
  const fa = new Float64Array(FEATURE_SIZE);
  const root = encodePose(a, fa);
  const o = J.ElbowRight * 3;
  const q = multiply(fromRotationVector([fa[o]!, fa[o + 1]!, fa[o + 2]!]), fromAxisAngle([0, 0, 1], 2.4));
  fa.set(toRotationVector(q), o);
  root.position = [root.position[0] + 0.2, root.position[1], root.position[2]];
  return { a, b: Float32Array.from(decodePose(fa, root, boneLengthsOf(a))) };
}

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

  it('bridges a stall in pose estimation by default (a held pose and a jump would pop), as a file bridges a dropout', () => {
    const { a, b } = twoBodies();
    const r = new LiveResampler();
    r.push(0, a, conf(1));
    const t = r.push(0.8, b, conf(1)); // 24 ticks owed, the last on b
    expect(t).toHaveLength(24);
    // The same frames as a 30 fps file with those two bodies and 23 frames of nobody between them.
    const n = 25;
    const file = {
      fps: 30,
      frameCount: n,
      positions: new Float32Array(n * FEATURE_SIZE),
      confidence: new Float32Array(n * JOINT_COUNT).fill(1),
      present: new Uint8Array(n),
    };
    file.positions.set(a, 0);
    file.positions.set(b, 24 * FEATURE_SIZE);
    file.present[0] = file.present[24] = 1;
    const bridged = bridgeShortGaps(file);
    for (let k = 1; k < 24; k++) {
      const tick = t[k - 1]!;
      const want = bridged.positions.subarray(k * FEATURE_SIZE, (k + 1) * FEATURE_SIZE);
      for (let i = 0; i < FEATURE_SIZE; i++) expect(tick.positions![i]).toBeCloseTo(want[i]!, 5);
      // Nothing between the two was measured: every joint placed, never scored as measured.
      expect([...tick.confidence!].every((c) => c === PLACED_CONFIDENCE)).toBe(true);
    }
    // The last tick is the estimate itself, measured.
    expect(t[23]!.positions).toEqual(b);
    expect(t[23]!.confidence![0]).toBe(1);
    // The arm swings, it does not shorten: the forearm keeps its length through the gap.
    const forearm = (p: Float32Array) => dist(p, J.ElbowRight, J.WristRight);
    const L = forearm(a);
    for (const tick of t) expect(forearm(tick.positions!)).toBeCloseTo(L, 4);
  });

  it('keeps the ticks between detections close together measured (a 15 fps camera, one frame dropped at 30 fps)', () => {
    const { a, b } = twoBodies();
    for (const gap of [1 / 15, 0.1]) {
      const r = new LiveResampler();
      r.push(0, a, conf(0.9));
      const t = r.push(gap, b, conf(0.9));
      const mid = t.filter((x) => x.time > 1e-9 && x.time < gap - 1e-9);
      expect(mid.length, `gap ${gap}`).toBeGreaterThan(0);
      for (const x of mid) {
        expect(x.confidence![0], `gap ${gap}`).toBeCloseTo(0.9, 6);
        const u = x.time / gap;
        expect(x.positions![0]).toBeCloseTo(a[0]! + u * (b[0]! - a[0]!), 5);
      }
    }
  });

  it('keeps a slow PC’s pose rate measured (5 estimates a second), and bridges a held miss among them', () => {
    const { a, b } = twoBodies();
    const r = new LiveResampler();
    const ticks: LiveTick[] = [];
    // 2 s of estimates 0.2 s apart, then one that found nobody held (miss) at 2.2 s, the next found at 2.4 s.
    for (let k = 0; k <= 10; k++) ticks.push(...r.push(k * 0.2, k % 2 ? b : a, conf(0.9)));
    r.miss(2.2);
    ticks.push(...r.push(2.4, a, conf(0.9)));
    const placed = (t: LiveTick) => t.confidence!.every((c) => c === PLACED_CONFIDENCE);
    const between = (from: number, to: number) => ticks.filter((t) => t.time > from + 1e-6 && t.time < to - 1e-6);
    // The first step, before the pace is known, is over 0.1 s: bridged. After it, the pose rate's own pace.
    expect(between(0, 0.2).every(placed)).toBe(true);
    for (let k = 1; k < 10; k++) expect(between(k * 0.2, (k + 1) * 0.2).some(placed), `step ${k}`).toBe(false);
    // Across the held miss nothing was measured.
    const gap = between(2.0, 2.4);
    expect(gap.length).toBe(11);
    expect(gap.every(placed)).toBe(true);
  });

  it('bridges a stall of the pose rate: a gap over 1.5 of its own step', () => {
    const { a, b } = twoBodies();
    const r = new LiveResampler();
    for (let k = 0; k <= 10; k++) r.push(k * 0.2, a, conf(0.9));
    const t = r.push(2.0 + 0.35, b, conf(0.9)).filter((x) => x.time < 2.35 - 1e-6);
    expect(t.length).toBeGreaterThan(5);
    expect(t.every((x) => x.confidence!.every((c) => c === PLACED_CONFIDENCE))).toBe(true);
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
