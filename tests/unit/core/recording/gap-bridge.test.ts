import { describe, expect, it } from 'vitest';
import { boneLengthsOf } from '../../../../src/core/features/bone-lengths.js';
import { decodePose, encodePose } from '../../../../src/core/features/pose-features.js';
import { fromAxisAngle, fromRotationVector, multiply, toRotationVector } from '../../../../src/core/math/quat.js';
import { rotationVectorAngle } from '../../../../src/core/math/quat.js';
import { BRIDGE_SECONDS, bridgeShortGaps } from '../../../../src/core/recording/gap-bridge.js';
import { PLACED_CONFIDENCE } from '../../../../src/core/skeleton/joint-definition.js';
import { FEATURE_SIZE, J, JOINT_COUNT } from '../../../../src/core/skeleton/joints.js';
import { generate } from '../../../../src/synth/generate.js';

const N = 60;
/** A person standing (a generated idle's first body), then the same person with the right upper arm raised 2.4 rad. */
function twoPoses() {
  const src = generate({ scenario: 'idle', seconds: 3, seed: 4 }).recording;
  const first = src.present.indexOf(1);
  const a = src.positions.slice(first * FEATURE_SIZE, (first + 1) * FEATURE_SIZE);
  const fa = new Float64Array(FEATURE_SIZE);
  const root = encodePose(a, fa);
  const fb = fa.slice();
  const o = J.ElbowRight * 3;
  const q = multiply(fromRotationVector([fa[o]!, fa[o + 1]!, fa[o + 2]!]), fromAxisAngle([0, 0, 1], 2.4));
  fb.set(toRotationVector(q), o);
  root.position = [root.position[0] + 0.2, root.position[1], root.position[2]];
  const b = Float32Array.from(decodePose(fb, root, boneLengthsOf(a)));
  return { a, b, fa, fb };
}

function recordingWith(gap: [number, number]) {
  const { a, b } = twoPoses();
  const positions = new Float32Array(N * FEATURE_SIZE);
  const confidence = new Float32Array(N * JOINT_COUNT).fill(1);
  const present = new Uint8Array(N);
  for (let f = 0; f < N; f++) {
    if (f >= gap[0] && f < gap[1]) continue;
    positions.set(f < gap[0] ? a : b, f * FEATURE_SIZE);
    present[f] = 1;
  }
  // The hand is only guessed on the first body after the gap, the left knee not tracked on the last before.
  confidence[gap[1] * JOINT_COUNT + J.HandRight] = 0.5;
  confidence[(gap[0] - 1) * JOINT_COUNT + J.KneeLeft] = 0;
  return { fps: 30, frameCount: N, positions, confidence, present };
}

describe('bridgeShortGaps', () => {
  it('fills a gap of up to 1 s between two bodies with the motion between them, bones kept', () => {
    const rec = recordingWith([10, 39]); // 29 frames of nobody: body to body 30 frames, 1 s
    const before = { p: rec.positions.slice(), c: rec.confidence.slice(), s: rec.present.slice() };
    const out = bridgeShortGaps(rec);
    expect(out).not.toBe(rec);
    // The input is untouched.
    expect(rec.positions).toEqual(before.p);
    expect(rec.confidence).toEqual(before.c);
    expect(rec.present).toEqual(before.s);
    expect([...out.present].every((v) => v === 1)).toBe(true);
    const L = boneLengthsOf(rec.positions.subarray(0, FEATURE_SIZE));
    const { fa } = twoPoses();
    const fb = new Float64Array(FEATURE_SIZE);
    encodePose(rec.positions.subarray(39 * FEATURE_SIZE, 40 * FEATURE_SIZE), fb);
    const total = rotationVectorAngle(fa, J.ElbowRight * 3, fb, J.ElbowRight * 3);
    expect(total).toBeGreaterThan(2);
    const f = new Float64Array(FEATURE_SIZE);
    for (let t = 10; t < 39; t++) {
      const p = out.positions.subarray(t * FEATURE_SIZE, (t + 1) * FEATURE_SIZE);
      const l = boneLengthsOf(p);
      for (let j = 0; j < JOINT_COUNT; j++) expect(l[j]!, `frame ${t} bone ${j}`).toBeCloseTo(L[j]!, 4);
      // The upper arm turns at an even pace, the short way: u of the way at frame 9 + 30u.
      encodePose(p, f);
      const u = (t - 9) / 30;
      expect(rotationVectorAngle(fa, J.ElbowRight * 3, f, J.ElbowRight * 3), `frame ${t}`).toBeCloseTo(total * u, 4);
      expect(p[0]! - rec.positions[0]!, `frame ${t} root`).toBeCloseTo(0.2 * u, 5);
      // Placed, never measured: the bodies' confidence blended, at most PLACED_CONFIDENCE (the left knee
      // is not tracked on the body before).
      expect(out.confidence[t * JOINT_COUNT + J.HandRight]!).toBe(PLACED_CONFIDENCE);
      expect(out.confidence[t * JOINT_COUNT + J.HandLeft]!).toBe(PLACED_CONFIDENCE);
      expect(out.confidence[t * JOINT_COUNT + J.KneeLeft]!).toBeCloseTo(Math.min(u, PLACED_CONFIDENCE), 5);
    }
    // The bodies either side are as they were.
    expect(out.positions.subarray(0, 10 * FEATURE_SIZE)).toEqual(rec.positions.subarray(0, 10 * FEATURE_SIZE));
    expect(out.positions.subarray(39 * FEATURE_SIZE)).toEqual(rec.positions.subarray(39 * FEATURE_SIZE));
  });

  it('leaves a gap over 1 s, and nobody before the first body or after the last', () => {
    expect(BRIDGE_SECONDS).toBe(1);
    const rec = recordingWith([10, 40]); // 30 frames of nobody: body to body 1.03 s
    for (let f = 0; f < 3; f++) rec.present[f] = 0;
    for (let f = 55; f < N; f++) rec.present[f] = 0;
    expect(bridgeShortGaps(rec)).toBe(rec);
    // A shorter limit leaves a shorter gap too.
    const short = recordingWith([10, 16]);
    expect(bridgeShortGaps(short, 0.2)).toBe(short);
    const bridged = bridgeShortGaps(short, 0.25);
    expect([...bridged.present.subarray(10, 16)]).toEqual([1, 1, 1, 1, 1, 1]);
  });
});
