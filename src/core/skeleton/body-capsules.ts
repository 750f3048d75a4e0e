import { add, dot, readVec3, scale, sub, type Vec3 } from '../math/vec3.js';
import { J } from './joints.js';

/**
 * The body's capsules, one definition for the output's judge (src/eval/output-quality/body.ts) and the
 * pipeline stage that keeps a blending arm out of them (src/pipeline/arms-clear.ts).
 */

/**
 * Capsule radii (m) around the skeleton's lines. Joints sit inside the body, so a hand touching the chest
 * or the chin comes close to the lines: on the real Labanotation recordings a hand came within 5.4 cm of
 * the spine line (hands on the chest) and the generated nose scratches within 5.6 cm of the neck-head
 * line. The capsules are the body's core, 4 cm around each line with the arm's own: an arm that reaches
 * it has gone through the body, not touched it.
 */
export const TORSO_RADIUS = 0.03;
export const HEAD_RADIUS = 0.03;
export const FOREARM_RADIUS = 0.012;
export const HAND_RADIUS = 0.01;

/** Closest distance (m) between segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection 5.1.9). */
export function segmentDistance(p1: Vec3, q1: Vec3, p2: Vec3, q2: Vec3): number {
  const [c1, c2] = closestPoints(p1, q1, p2, q2);
  const d = sub(c1, c2);
  return Math.sqrt(dot(d, d));
}

/** The closest points of segments p1-q1 and p2-q2, on each (Ericson 5.1.9). */
export function closestPoints(p1: Vec3, q1: Vec3, p2: Vec3, q2: Vec3): [Vec3, Vec3] {
  const d1 = sub(q1, p1);
  const d2 = sub(q2, p2);
  const r = sub(p1, p2);
  const a = dot(d1, d1);
  const e = dot(d2, d2);
  const f = dot(d2, r);
  const clamp = (x: number): number => Math.min(1, Math.max(0, x));
  let s: number;
  let t: number;
  if (a <= 1e-12 && e <= 1e-12) {
    s = t = 0;
  } else if (a <= 1e-12) {
    s = 0;
    t = clamp(f / e);
  } else {
    const c = dot(d1, r);
    if (e <= 1e-12) {
      t = 0;
      s = clamp(-c / a);
    } else {
      const b = dot(d1, d2);
      const den = a * e - b * b;
      s = den > 1e-12 ? clamp((b * f - c * e) / den) : 0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = clamp(-c / a);
      } else if (t > 1) {
        t = 1;
        s = clamp((b - c) / a);
      }
    }
  }
  return [add(p1, scale(d1, s)), add(p2, scale(d2, t))];
}

export const ARM_BONES = {
  left: [
    [J.ElbowLeft, J.WristLeft, FOREARM_RADIUS],
    [J.WristLeft, J.HandTipLeft, HAND_RADIUS],
  ],
  right: [
    [J.ElbowRight, J.WristRight, FOREARM_RADIUS],
    [J.WristRight, J.HandTipRight, HAND_RADIUS],
  ],
} as const;
export const BODY = [
  [J.SpineBase, J.SpineShoulder, TORSO_RADIUS],
  [J.Neck, J.Head, HEAD_RADIUS],
] as const;

/**
 * How deep (m) one arm's forearm or hand capsule goes into the torso or head capsule in one pose (75
 * world values); 0 or less when it stays outside. The upper arm is not tested: it starts at the shoulder.
 */
export function armPenetration(positions: ArrayLike<number>, side: 'left' | 'right'): number {
  let depth = -Infinity;
  for (const [a, b, ra] of ARM_BONES[side]) {
    const pa = readVec3(positions, a);
    const pb = readVec3(positions, b);
    for (const [c, d, rb] of BODY) {
      depth = Math.max(depth, ra + rb - segmentDistance(pa, pb, readVec3(positions, c), readVec3(positions, d)));
    }
  }
  return depth;
}
