import { describe, expect, it } from 'vitest';
import { decodePose, encodePose } from '../../../../src/core/features/pose-features.js';
import { boneLengthsOf } from '../../../../src/core/features/bone-lengths.js';
import { FEATURE_SIZE, J, JOINT_COUNT } from '../../../../src/core/skeleton/joints.js';
import { DEFAULT_BONE_LENGTH } from '../../../../src/core/skeleton/rest.js';
import { rotate, rotationY } from '../../../../src/core/math/quat.js';
import { readKinectReaderCsvText } from '../../../../src/io/kinectreader-csv.js';
import { readFileSync } from 'node:fs';

const SHARED = new URL('../../../../public/samples/labanotation/', import.meta.url);

function randomPose(seed: number): Float64Array {
  // A random but plausible pose: decode random small rotations with default bone lengths.
  let s = seed;
  const rnd = () => ((s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32) * 2 - 1;
  const f = new Float64Array(FEATURE_SIZE).map(() => rnd() * 0.8);
  return decodePose(
    f,
    { position: [rnd(), 1 + rnd() * 0.1, rnd()], heading: rnd() * 3 },
    DEFAULT_BONE_LENGTH,
  ) as Float64Array;
}

describe('pose features', () => {
  it('rest T-pose encodes to zero rotations', () => {
    const zero = new Float64Array(FEATURE_SIZE);
    const pos = decodePose(zero, { position: [0, 1, 0], heading: 0 }, DEFAULT_BONE_LENGTH);
    const f = new Float64Array(FEATURE_SIZE);
    encodePose(pos, f);
    for (const v of f) expect(Math.abs(v)).toBeLessThan(1e-9);
  });

  it('round trip positions -> features -> FK reproduces every joint within 1 mm', () => {
    for (let seed = 1; seed < 50; seed++) {
      const pos = randomPose(seed);
      const f = new Float64Array(FEATURE_SIZE);
      const root = encodePose(pos, f);
      const back = decodePose(f, root, boneLengthsOf(pos));
      for (let j = 0; j < JOINT_COUNT * 3; j++) expect(Math.abs(back[j]! - pos[j]!)).toBeLessThan(1e-3);
    }
  });

  it('does not depend on position or heading, but keeps tilt', () => {
    const pos = randomPose(7);
    const a = new Float64Array(FEATURE_SIZE);
    encodePose(pos, a);
    const q = rotationY(1.3);
    const moved = new Float64Array(pos.length);
    for (let j = 0; j < JOINT_COUNT; j++) {
      const v = rotate(q, [pos[j * 3]!, pos[j * 3 + 1]!, pos[j * 3 + 2]!]);
      moved.set([v[0] + 2, v[1] - 0.5, v[2] + 3], j * 3);
    }
    const b = new Float64Array(FEATURE_SIZE);
    encodePose(moved, b);
    for (let i = 0; i < FEATURE_SIZE; i++) expect(Math.abs(a[i]! - b[i]!)).toBeLessThan(1e-9);
  });

  it('real Kinect v2 frames round-trip within 1 mm', () => {
    const rec = readKinectReaderCsvText(
      readFileSync(new URL('Ges01_wavehand.csv', SHARED), 'utf8'),
      'Ges01_wavehand.csv',
    );
    for (let i = 0; i < rec.frameCount; i += 10) {
      const pos = rec.positions.subarray(i * 75, i * 75 + 75);
      const f = new Float64Array(FEATURE_SIZE);
      const root = encodePose(pos, f);
      const back = decodePose(f, root, boneLengthsOf(pos));
      for (let j = 0; j < 75; j++) expect(Math.abs(back[j]! - pos[j]!)).toBeLessThan(1e-3);
      expect(root.position[1]).toBeCloseTo(pos[J.SpineBase * 3 + 1]!, 6);
    }
  });
});
