import { DecorumError, JOINT_COUNT } from '../core/index.js';

/**
 * Calibration to one operator: per-joint thresholds lifted so that a short take of this person's own
 * appropriate motion is (almost) never flagged. The model's thresholds are calibrated on a handful of real
 * people, and an operator who moves some joint unlike all of them (a habit of resting the elbows out, a
 * head held forward) would see it replaced all day; a minute of their normal work fixes that for them.
 *
 * The same rule as the model card's real-data step (models/train/reliability.py, `calibrate` step 2),
 * applied to this take: each joint's threshold becomes the larger of the model's and the p-th percentile
 * of the joint's held scores over the take's tracked frames, p the lowest with at most `targetRate` of
 * those frames having any joint at or over its threshold. Thresholds are only ever raised, so an
 * inappropriate take (labelled frames are left out by the caller) can make the detector less strict for
 * this operator but never stricter than the model.
 */

export interface CalibrationResult {
  /** The lifted per-joint thresholds (25), for the settings' `thresholds`. */
  thresholds: number[];
  /** Share of the take's frames flagged with the model's thresholds, then with the lifted ones. */
  before: number;
  after: number;
  /** Joints whose threshold was raised, in joint order. */
  raised: number[];
  /** The tracked frames the calibration used. */
  frames: number;
  percentile: number;
}

export interface CalibrationOptions {
  /** The most of the take's frames that may stay flagged (default 0.02, the model card's real target). */
  targetRate?: number;
  /** The fewest tracked frames a take must have (default 150: 5 s at 30 fps). */
  minFrames?: number;
}

export const DEFAULT_CALIBRATION_RATE = 0.02;
export const MIN_CALIBRATION_FRAMES = 150;
const ABOVE = 1.001;

/**
 * `scores`: the held proposed scores (FrameOutput.scores, 25 each) of the frames to calibrate on, tracked
 * and appropriate; `base`: the thresholds in use now (effectiveThresholds). Throws a DecorumError (field
 * "frames") when the take is too short to say anything.
 */
export function calibrateThresholds(
  scores: readonly ArrayLike<number>[],
  base: ArrayLike<number>,
  options: CalibrationOptions = {},
): CalibrationResult {
  const target = options.targetRate ?? DEFAULT_CALIBRATION_RATE;
  const minFrames = options.minFrames ?? MIN_CALIBRATION_FRAMES;
  if (!(target >= 0 && target < 1))
    throw new DecorumError(`the target rate must be in [0, 1), got ${target}`, { field: 'targetRate' });
  if (base.length !== JOINT_COUNT)
    throw new DecorumError(`thresholds must have ${JOINT_COUNT} values`, { field: 'thresholds' });
  const n = scores.length;
  if (n < minFrames) {
    throw new DecorumError(
      `calibration needs at least ${minFrames} tracked appropriate frames (${(minFrames / 30).toFixed(0)} s), got ${n}`,
      {
        field: 'frames',
      },
    );
  }
  // Sorted per joint once; a percentile is then a lookup (linear interpolation, as numpy's default).
  const sorted: Float64Array[] = [];
  for (let j = 0; j < JOINT_COUNT; j++) {
    const col = new Float64Array(n);
    for (let f = 0; f < n; f++) {
      const v = scores[f]![j]!;
      if (!Number.isFinite(v))
        throw new DecorumError(`score of joint ${j} is not a number`, { frame: f, field: 'scores' });
      col[f] = v;
    }
    sorted.push(col.sort());
  }
  const percentile = (j: number, p: number): number => {
    const col = sorted[j]!;
    const x = (p / 100) * (n - 1);
    const lo = Math.floor(x);
    const hi = Math.min(n - 1, lo + 1);
    return col[lo]! + (col[hi]! - col[lo]!) * (x - lo);
  };
  // A joint whose percentile reaches its threshold goes just above it (0.1%): "at or over" flags, so a
  // take whose scores sit exactly at a threshold can still pass.
  const lifted = (p: number): number[] =>
    Array.from({ length: JOINT_COUNT }, (_, j) => {
      const v = percentile(j, p);
      return v >= base[j]! ? v * ABOVE : base[j]!;
    });
  const rate = (thr: ArrayLike<number>): number => {
    let flagged = 0;
    for (let f = 0; f < n; f++) {
      const s = scores[f]!;
      for (let j = 0; j < JOINT_COUNT; j++) {
        if (s[j]! >= thr[j]!) {
          flagged++;
          break;
        }
      }
    }
    return flagged / n;
  };
  const before = rate(base);
  let p = 100;
  if (before > target) {
    // rate(lifted(p)) falls as p rises; bisection for the lowest p that meets the target.
    let lo = 50;
    let hi = 100;
    for (let k = 0; k < 30; k++) {
      const mid = (lo + hi) / 2;
      if (rate(lifted(mid)) <= target) hi = mid;
      else lo = mid;
    }
    p = hi;
  }
  // A raised joint ends 0.1% above where the search stopped, so the frames at the boundary (at p = 100,
  // the take's own peak) pass with room to spare, also against scores rounded for JSON.
  const thresholds = before > target ? lifted(p).map((v, j) => (v > base[j]! ? v * ABOVE : v)) : Array.from(base);
  return {
    thresholds,
    before,
    after: rate(thresholds),
    raised: thresholds.flatMap((t, j) => (t > base[j]! ? [j] : [])),
    frames: n,
    percentile: before > target ? p : 0,
  };
}
