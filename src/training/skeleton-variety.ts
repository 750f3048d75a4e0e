import { J, JOINT_COUNT } from '../core/index.js';

/**
 * Skeleton-structure variety for training. Real Kinect v2 skeletons put the hip joints about level with
 * SpineBase, while the generator's rig hangs them ~30 degrees below it: measured on the seven real
 * recordings, the SpineBase->hip bone's rotation sat ~4.7 standard deviations away from the synthetic
 * mean, and every real frame looked unusual in the leg slots. Lifting the hips by a random share of their
 * drop (along the spine's up direction, knees left where they are) lets the models see both structures.
 * Real Kinect v2 hips also sit 3-3.5 cm in front of SpineBase (the generator's sit level with it), so
 * `forward` moves them that many metres towards the body's front as well.
 * Frames whose positions are all zero (no body) are left alone.
 */
export function liftHips(positions: Float32Array, frames: number, fraction: number, forward = 0): Float32Array {
  const out = Float32Array.from(positions);
  for (let f = 0; f < frames; f++) {
    const o = f * JOINT_COUNT * 3;
    const bx = out[o + J.SpineBase * 3]!;
    const by = out[o + J.SpineBase * 3 + 1]!;
    const bz = out[o + J.SpineBase * 3 + 2]!;
    let ux = out[o + J.SpineMid * 3]! - bx;
    let uy = out[o + J.SpineMid * 3 + 1]! - by;
    let uz = out[o + J.SpineMid * 3 + 2]! - bz;
    const len = Math.hypot(ux, uy, uz);
    if (len < 1e-6) continue;
    ux /= len;
    uy /= len;
    uz /= len;
    // Body front: (left hip - right hip) x up, the lateral axis taken perpendicular to the spine.
    const L = o + J.HipLeft * 3;
    const R = o + J.HipRight * 3;
    let lx = out[L]! - out[R]!,
      ly = out[L + 1]! - out[R + 1]!,
      lz = out[L + 2]! - out[R + 2]!;
    const along = lx * ux + ly * uy + lz * uz;
    lx -= along * ux;
    ly -= along * uy;
    lz -= along * uz;
    const ll = Math.hypot(lx, ly, lz);
    const fx = ll > 1e-6 ? (ly * uz - lz * uy) / ll : 0;
    const fy = ll > 1e-6 ? (lz * ux - lx * uz) / ll : 0;
    const fz = ll > 1e-6 ? (lx * uy - ly * ux) / ll : 0;
    for (const h of [J.HipLeft, J.HipRight]) {
      const k = o + h * 3;
      const drop = Math.max(0, -((out[k]! - bx) * ux + (out[k + 1]! - by) * uy + (out[k + 2]! - bz) * uz));
      out[k] = out[k]! + ux * drop * fraction + fx * forward;
      out[k + 1] = out[k + 1]! + uy * drop * fraction + fy * forward;
      out[k + 2] = out[k + 2]! + uz * drop * fraction + fz * forward;
    }
  }
  return out;
}
