import { FEATURE_SIZE } from '../core/index.js';
import type { MotionSegment } from '../models/index.js';

/**
 * Eq. 2, the connection: tau_similar = argmin over the segment's frames tau of
 *   sum_c |r_c(t-1) - s_c(tau)| / scale_c  +  w * sum_c |v_c(t-1) - (s_c(tau) - s_c(tau-1))| / scale_c
 * with r the previous output pose, v = r(t-1) - r(t-2) its per-frame velocity and scale the library's
 * per-channel scale. w = 0 is the paper's pose-only L1. Playback continues at tau_similar + 1.
 * The last `tail` frames are never connected into, so a continuation can play before the segment ends.
 */
export function tauSimilar(
  seg: MotionSegment,
  prev: ArrayLike<number>,
  prevVelocity: ArrayLike<number> | null,
  invScale: ArrayLike<number>,
  velocityWeight: number,
  tail: number,
): number {
  const n = seg.length;
  if (n <= 0) throw new RangeError(`segment ${seg.name} is empty`);
  // Search [0, last] so that tau_similar + 1 + tail <= n - 1; short segments keep at least one frame.
  const last = Math.max(0, Math.min(n - 2, n - 2 - tail));
  const F = seg.frames;
  const useVel = velocityWeight > 0 && prevVelocity !== null && n > 1;
  let best = 0;
  let bestD = Infinity;
  for (let tau = 0; tau <= last; tau++) {
    const o = tau * FEATURE_SIZE;
    let d = 0;
    for (let c = 0; c < FEATURE_SIZE; c++) d += Math.abs(prev[c]! - F[o + c]!) * invScale[c]!;
    if (useVel && d < bestD) {
      // Segment velocity: backward difference (forward at its first frame).
      const a = tau > 0 ? o - FEATURE_SIZE : o;
      const b = tau > 0 ? o : o + FEATURE_SIZE;
      let dv = 0;
      for (let c = 0; c < FEATURE_SIZE; c++) dv += Math.abs(prevVelocity![c]! - (F[b + c]! - F[a + c]!)) * invScale[c]!;
      d += velocityWeight * dv;
    }
    if (d < bestD) {
      bestD = d;
      best = tau;
    }
  }
  return best;
}

/** Where playback continues after connecting at tau_similar (clamped for one-frame segments). */
export const tauConnect = (seg: MotionSegment, similar: number): number => Math.min(seg.length - 1, similar + 1);

/** 1 / scale per channel; a zero or invalid scale counts as 1 so no channel divides by zero. */
export function inverseScale(scale: ArrayLike<number>): Float64Array {
  const inv = new Float64Array(FEATURE_SIZE);
  for (let c = 0; c < FEATURE_SIZE; c++) {
    const s = scale[c]!;
    inv[c] = s > 1e-9 && Number.isFinite(s) ? 1 / s : 1;
  }
  return inv;
}
