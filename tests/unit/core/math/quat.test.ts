import { describe, expect, it } from 'vitest';
import { angleBetween, fromRotationVector, rotationVectorAngle } from '../../../../src/core/index.js';
import { Random } from '../../../../src/core/random.js';

describe('rotationVectorAngle', () => {
  it('is angleBetween of the two rotation vectors, to the last bit, tiny rotations included', () => {
    const rnd = new Random(7);
    const vectors: number[][] = [
      [0, 0, 0],
      [1e-13, 0, 0],
      [3e-13, -2e-13, 1e-13],
      [Math.PI, 0, 0],
      [0, -3, 0.1],
    ];
    for (let k = 0; k < 200; k++) vectors.push([0, 1, 2].map(() => (rnd.next() - 0.5) * 6));
    for (const a of vectors) {
      for (const b of vectors.slice(0, 12)) {
        const packed = [9, ...a, ...b];
        const want = angleBetween(
          fromRotationVector(a as [number, number, number]),
          fromRotationVector(b as [number, number, number]),
        );
        expect(rotationVectorAngle(packed, 1, packed, 4)).toBe(want);
      }
    }
  });
});
