import { angleBetween, FEATURE_SIZE, J, JOINT_COUNT, jointRotation, PARENT, type Quat } from '../../core/index.js';
import { accelerationAt, jointSteps, percentile } from './steps.js';
import { BLEND_MIN_SPEED, segmentStepAsShown } from '../../pipeline/index.js';
import type { MotionSegment } from '../../models/index.js';
import type { InputTrack, OutputTrack } from './tracks.js';
import { FROM_INPUT, FROM_SEGMENT } from './tracks.js';

/**
 * "No seam": at every replacement edge and inside every blend, how fast the shown joints turn, against
 * the operator's own motion. A joint is at a seam in frame t when its source changed at t (input <->
 * segment, or a new connection into the library) or it is still blending towards its source.
 */

/** Joint j of output frame t is at a seam. */
export function atSeam(out: OutputTrack, t: number, j: number): boolean {
  const k = t * JOINT_COUNT + j;
  if (out.blending[k]) return true;
  if (t === 0) return false;
  const src = out.source[k]!;
  if (src !== out.source[k - JOINT_COUNT]) return true;
  return src === FROM_SEGMENT && out.connected[t] === 1;
}

/**
 * The operator's own motion, per joint: the p-quantile (default the 99th percentile) of its per-frame
 * geodesic step and acceleration over the tracked input; `pooled` over every joint. A joint the operator
 * never moved still may move at the pipeline's slowest blend (BLEND_MIN_SPEED), so no quantile is below it;
 * a joint the source never measures takes its nearest measured ancestor's where that is larger.
 */
export function inputMotionQuantiles(
  input: InputTrack,
  p = 0.99,
): { step: Float64Array; accel: Float64Array; pooled: { step: number; accel: number } } {
  const n = input.frames;
  const steps = jointSteps(input.features, n, input.present);
  const acc = new Float32Array(n * JOINT_COUNT).fill(NaN);
  for (let t = 2; t < n; t++) {
    if (!input.present[t] || !input.present[t - 1] || !input.present[t - 2]) continue;
    for (let j = 0; j < JOINT_COUNT; j++) acc[t * JOINT_COUNT + j] = accelerationAt(input.features, t, j);
  }
  const step = new Float64Array(JOINT_COUNT);
  const accel = new Float64Array(JOINT_COUNT);
  const col = new Float32Array(n);
  for (let j = 0; j < JOINT_COUNT; j++) {
    for (let t = 0; t < n; t++) col[t] = steps[t * JOINT_COUNT + j]!;
    step[j] = Math.max(BLEND_MIN_SPEED, percentile(col, p) || 0);
    for (let t = 0; t < n; t++) col[t] = acc[t * JOINT_COUNT + j]!;
    accel[j] = Math.max(BLEND_MIN_SPEED, percentile(col, p) || 0);
  }
  // A joint the source never measures (a reader's placed hand, kept straight along the forearm) has no
  // motion of the operator's to hold a seam to: its own "steps" are the placement's, 0 for a rigid one. Its
  // seams are held to its nearest measured ancestor's motion, the limb it hangs from (training real views:
  // a BVH rig's placed hand, its p99 the floor, read a segment's gentle wrist turn as 5.8 times it).
  // The ancestor found is measured, so its own quantiles are never the ones rewritten here.
  for (let j = 0; j < JOINT_COUNT; j++) {
    if (!input.neverMeasured[j]) continue;
    let a = PARENT[j]!;
    while (a >= 0 && input.neverMeasured[a]) a = PARENT[a]!;
    if (a < 0) continue;
    step[j] = Math.max(step[j]!, step[a]!);
    accel[j] = Math.max(accel[j]!, accel[a]!);
  }
  return { step, accel, pooled: { step: percentile(steps, p), accel: percentile(acc, p) } };
}

export interface SeamMeasure {
  /** Per frame, the largest step of a joint at a seam over that joint's own quantile (0: no seam). */
  ratio: Float32Array;
  /** Per frame, that joint's step (rad). */
  step: Float32Array;
  /** Per frame, the joint of that step (-1: none). */
  joint: Int8Array;
  /** Per frame, the largest geodesic acceleration of a joint at a seam over that joint's own quantile. */
  accelRatio: Float32Array;
  /**
   * The largest seam step ratio over the recording, where, which joint, its step and what it was held
   * against (rad: the joint's p99, or its source's own step when larger) (frame -1: no seam).
   */
  worst: { frame: number; joint: number; step: number; allowed: number; ratio: number };
  /** The largest seam acceleration ratio over the recording and its frame. */
  worstAccel: { frame: number; joint: number; accel: number; ratio: number };
  /** Frames with a joint at a seam. */
  seamFrames: number;
}

/**
 * How far joint j's source itself turned into output frame t (rad): the operator's input from t-1 to t,
 * or the segment's own frames tau-1 to tau (a new connection's jump is the seam's, not the source's).
 * 0 where the source has no frame before (the first tracked frame, a segment's first frame).
 */
export function sourceStep(
  out: OutputTrack,
  input: InputTrack,
  segments: readonly MotionSegment[],
  t: number,
  j: number,
): number {
  if (out.source[t * JOINT_COUNT + j] === FROM_SEGMENT) {
    const seg = segments[out.segment[t]!];
    const tau = out.tau[t]!;
    if (!seg || tau < 1 || tau >= seg.length) return 0;
    return segmentStepAsShown(seg.frames, j, tau, tau - 1, operatorPelvis(out, input, t));
  }
  if (t < 1 || !input.present[t] || !input.present[t - 1]) return 0;
  return angleBetween(
    jointRotation(input.features, t * FEATURE_SIZE, j),
    jointRotation(input.features, (t - 1) * FEATURE_SIZE, j),
  );
}

/**
 * The operator's pelvis (SpineBase) at frames t and t-1 where the output shows it from the input in
 * both, as a played leg stands under it (segmentStepAsShown); null otherwise.
 */
function operatorPelvis(out: OutputTrack, input: InputTrack, t: number): { a: Quat; b: Quat } | null {
  const k = J.SpineBase;
  if (t < 1 || !input.present[t] || !input.present[t - 1]) return null;
  if (out.source[t * JOINT_COUNT + k] !== FROM_INPUT || out.source[(t - 1) * JOINT_COUNT + k] !== FROM_INPUT)
    return null;
  return {
    a: jointRotation(input.features, t * FEATURE_SIZE, k),
    b: jointRotation(input.features, (t - 1) * FEATURE_SIZE, k),
  };
}

/**
 * Every seam of the output against the operator's own motion (`own`: per joint quantiles, as
 * inputMotionQuantiles gives): per frame the worst joint's step ratio and acceleration ratio. A seam
 * joint's step is held against the larger of its own input p99 and what its source itself did that
 * frame: a joint that follows a fast frame of the operator's (or of the segment) through a blend that
 * has all but settled shows that motion, not a seam (measured on the validation split and the bench's
 * recordings: most of the worst "seams" were such frames). With `input` and `segments` absent, the p99 alone.
 */
export function seamMeasure(
  out: OutputTrack,
  own: { step: ArrayLike<number>; accel: ArrayLike<number> },
  source?: { input: InputTrack; segments: readonly MotionSegment[] },
): SeamMeasure {
  const n = out.frames;
  const ratio = new Float32Array(n);
  const step = new Float32Array(n);
  const accelRatio = new Float32Array(n);
  const joint = new Int8Array(n).fill(-1);
  const worst = { frame: -1, joint: -1, step: 0, allowed: 0, ratio: 0 };
  const worstAccel = { frame: -1, joint: -1, accel: 0, ratio: 0 };
  let seamFrames = 0;
  for (let t = 1; t < n; t++) {
    let any = false;
    for (let j = 0; j < JOINT_COUNT; j++) {
      if (!atSeam(out, t, j)) continue;
      any = true;
      const s = angleBetween(
        jointRotation(out.features, t * FEATURE_SIZE, j),
        jointRotation(out.features, (t - 1) * FEATURE_SIZE, j),
      );
      const allowed = source
        ? Math.max(own.step[j]!, sourceStep(out, source.input, source.segments, t, j))
        : own.step[j]!;
      const r = s / allowed;
      if (r > ratio[t]!) {
        ratio[t] = r;
        step[t] = s;
        joint[t] = j;
      }
      if (r > worst.ratio) Object.assign(worst, { frame: t, joint: j, step: s, allowed, ratio: r });
      if (t >= 2) {
        const a = accelerationAt(out.features, t, j);
        const ra = a / own.accel[j]!;
        if (ra > accelRatio[t]!) accelRatio[t] = ra;
        if (ra > worstAccel.ratio) Object.assign(worstAccel, { frame: t, joint: j, accel: a, ratio: ra });
      }
    }
    if (any) seamFrames++;
  }
  return { ratio, step, joint, accelRatio, worst, worstAccel, seamFrames };
}
