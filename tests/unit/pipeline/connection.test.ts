import { describe, expect, it } from 'vitest';
import { FEATURE_SIZE } from '../../../src/core/skeleton/joints.js';
import type { MotionSegment } from '../../../src/models/model-types.js';
import { inverseScale, tauConnect, tauSimilar } from '../../../src/pipeline/connection.js';
import { allCandidates, idleCandidates, pickSegment } from '../../../src/pipeline/selection.js';

/** A segment whose frames are zero except the channels given per frame. */
function segment(channels: Record<number, number>[], idle = false, index = 0): MotionSegment {
  const frames = new Float32Array(channels.length * FEATURE_SIZE);
  channels.forEach((ch, t) => {
    for (const [c, v] of Object.entries(ch)) frames[t * FEATURE_SIZE + Number(c)] = v;
  });
  return { index, name: `seg-${index}`, frames, length: channels.length, idle };
}
const pose = (ch: Record<number, number>): Float64Array => {
  const p = new Float64Array(FEATURE_SIZE);
  for (const [c, v] of Object.entries(ch)) p[Number(c)] = v;
  return p;
};
const ones = inverseScale(new Float32Array(FEATURE_SIZE).fill(1));

describe('eq. 2: connection to the nearest frame', () => {
  it('picks the argmin of the L1 distance, then continues one frame later', () => {
    // Distances to r = (1, 0, ...): frame 0: 1.0, frame 1: 0.1, frame 2: 0.5; frame 3 (exact) is the last
    // frame, which has no continuation, so it is never chosen.
    const seg = segment([{ 0: 0 }, { 0: 0.9 }, { 0: 1.5 }, { 0: 1 }]);
    const tau = tauSimilar(seg, pose({ 0: 1 }), null, ones, 0, 0);
    expect(tau).toBe(1);
    expect(tauConnect(seg, tau)).toBe(2);
  });

  it('normalises each channel by the library scale', () => {
    // Channel 1 has scale 0.1: frame 1 costs 0.1/1 + 0.05/0.1 = 0.6, frame 2 costs 0.5, so frame 2 wins.
    const seg = segment([{ 0: 0 }, { 0: 0.9, 1: 0.05 }, { 0: 1.5 }, { 0: 9 }]);
    const scale = new Float32Array(FEATURE_SIZE).fill(1);
    scale[1] = 0.1;
    expect(tauSimilar(seg, pose({ 0: 1 }), null, ones, 0, 0)).toBe(1);
    expect(tauSimilar(seg, pose({ 0: 1 }), null, inverseScale(scale), 0, 0)).toBe(2);
  });

  it('never connects into the tail, so a continuation can play', () => {
    const seg = segment(Array.from({ length: 10 }, (_, t) => ({ 0: t === 7 ? 1 : 0 })));
    expect(tauSimilar(seg, pose({ 0: 1 }), null, ones, 0, 0)).toBe(7);
    // tail 3: the last frame that may be chosen is 10 - 2 - 3 = 5 (all others tie at distance 1: lowest wins).
    expect(tauSimilar(seg, pose({ 0: 1 }), null, ones, 0, 3)).toBe(0);
    // A segment shorter than the tail still connects (to its first frame).
    expect(tauSimilar(segment([{ 0: 1 }, { 0: 1 }]), pose({ 0: 1 }), null, ones, 0, 15)).toBe(0);
  });

  it('with the velocity term, prefers the frame that moves the same way', () => {
    // r = 1 moving up by 0.1 a frame. Frame 4 (1.00, moving down by 0.2) is nearest in pose; frame 2 (1.02,
    // moving up by 0.22) costs 0.02 + 1 * 0.12 = 0.14 against 0 + 1 * 0.3 = 0.3 with velocity weight 1.
    const seg = segment([0.6, 0.8, 1.02, 1.2, 1.0, 0.8, 0.6, 0.4].map((v) => ({ 0: v })));
    const r = pose({ 0: 1 });
    const v = pose({ 0: 0.1 });
    expect(tauSimilar(seg, r, v, ones, 0, 0)).toBe(4);
    expect(tauSimilar(seg, r, v, ones, 1, 0)).toBe(2);
  });

  it('sums every channel', () => {
    const seg = segment([
      { 0: 1, 74: 1 },
      { 0: 1, 74: 0.2 },
      { 0: 0.5, 74: 0 },
    ]);
    expect(tauSimilar(seg, pose({ 0: 1 }), null, ones, 0, 0)).toBe(1);
  });
});

describe('segment selection', () => {
  const p = Float32Array.from([0.1, 0.5, 0.3, Number.NaN, 0.1]);
  it('takes the argmax over the allowed segments', () => {
    expect(pickSegment(p, [0, 1, 2, 3, 4], null, 0)).toBe(1);
    expect(pickSegment(p, [0, 2, 3], null, 0)).toBe(2);
    expect(pickSegment(Float32Array.from([0.2, 0.2]), [0, 1], null, 0)).toBe(0);
  });
  it('keeps the playing segment within the re-pick margin', () => {
    expect(pickSegment(p, [0, 1, 2, 3, 4], 2, 0.25)).toBe(2);
    expect(pickSegment(p, [0, 1, 2, 3, 4], 2, 0.1)).toBe(1);
    // A playing segment that is not allowed (e.g. not idle motion) is never kept.
    expect(pickSegment(p, [0, 1], 2, 1)).toBe(1);
    // NaN never wins, not even as the playing one.
    expect(pickSegment(p, [0, 1, 3], 3, 1)).toBe(1);
  });
  it('idle motion comes from idle segments, or any when none is marked', () => {
    const segs = [segment([{}], false, 0), segment([{}], true, 1), segment([{}], true, 2)];
    expect(idleCandidates(segs)).toEqual([1, 2]);
    expect(idleCandidates([segs[0]!])).toEqual([0]);
    expect(allCandidates(segs)).toEqual([0, 1, 2]);
  });
});
