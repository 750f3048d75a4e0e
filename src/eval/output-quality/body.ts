import {
  add,
  dot,
  FEATURE_SIZE,
  J,
  JOINT_COUNT,
  PART_JOINTS,
  PART_NAMES,
  readVec3,
  scale,
  sub,
  type Vec3,
} from '../../core/index.js';
import { BASELINE_RULES, BaselineScorer, FOOT_LEGS, PLANTED_STEP } from '../../pipeline/index.js';
import type { InputTrack, OutputTrack } from './tracks.js';
import { FROM_SEGMENT } from './tracks.js';

/**
 * "A body that holds together": a replaced arm does not pass through the torso or the head, a replaced
 * leg keeps its foot where the operator's planted foot is, and replaced joints keep the joint limits.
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
  const c1 = add(p1, scale(d1, s));
  const c2 = add(p2, scale(d2, t));
  const d = sub(c1, c2);
  return Math.sqrt(dot(d, d));
}

const ARM_BONES = {
  left: [
    [J.ElbowLeft, J.WristLeft, FOREARM_RADIUS],
    [J.WristLeft, J.HandTipLeft, HAND_RADIUS],
  ],
  right: [
    [J.ElbowRight, J.WristRight, FOREARM_RADIUS],
    [J.WristRight, J.HandTipRight, HAND_RADIUS],
  ],
} as const;
const BODY = [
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

const ARM_PART = { left: PART_NAMES.indexOf('left_arm'), right: PART_NAMES.indexOf('right_arm') } as const;

/** Per output frame, the deepest penetration (m) of a replaced arm into the torso or head (0: none). */
export function interpenetration(out: OutputTrack): Float32Array {
  const depth = new Float32Array(out.frames);
  for (let t = 0; t < out.frames; t++) {
    const pos = out.positions.subarray(t * FEATURE_SIZE, (t + 1) * FEATURE_SIZE);
    for (const side of ['left', 'right'] as const) {
      if (!partFromSegment(out, t, ARM_PART[side])) continue;
      depth[t] = Math.max(depth[t]!, armPenetration(pos, side));
    }
  }
  return depth;
}

/** The input foot counts as planted as the pipeline's FootLock counts it (one definition). */
export { PLANTED_STEP };

export interface FootSlide {
  /** Per frame, mm the output ankle slid beyond the input's while a replaced leg's input foot was planted. */
  mm: Float32Array;
  /** The largest slide over one run of planted frames (mm), and the frame it ended. */
  worstMm: number;
  worstFrame: number;
}

/**
 * Foot sliding of replaced legs: over each run of frames where a leg follows a segment (or blends) while
 * the operator's ankle is planted, how far (mm, on the floor plane) the shown ankle moved beyond the
 * operator's own.
 */
export function footSlide(input: InputTrack, out: OutputTrack): FootSlide {
  const mm = new Float32Array(out.frames);
  let worstMm = 0;
  let worstFrame = -1;
  for (const { part, ankle } of FOOT_LEGS) {
    let run = 0;
    // The blend from idle motion to someone stepping in walks the whole avatar over (the root blends
    // too): that is a presence edge, not a replaced leg, and is left out until the leg settles.
    let stepIn = false;
    for (let t = 1; t < out.frames; t++) {
      const leg = partFromSegment(out, t, part);
      if (out.idle[t - 1] && !out.idle[t]) stepIn = true;
      if (stepIn && (!leg || !stillBlendingFromIdle(out, t, part))) stepIn = false;
      const planted =
        input.present[t] && input.present[t - 1] && planarStep(input.positions, t, ankle, true) < PLANTED_STEP;
      if (!leg || !planted || stepIn) {
        run = 0;
        continue;
      }
      const slide =
        Math.max(0, planarStep(out.positions, t, ankle, false) - planarStep(input.positions, t, ankle, false)) * 1000;
      mm[t] = Math.max(mm[t]!, slide);
      run += slide;
      if (run > worstMm) {
        worstMm = run;
        worstFrame = t;
      }
    }
  }
  return { mm, worstMm, worstFrame };
}

/** The leg follows the input again and only blends (the blend out of the idle motion, still going). */
function stillBlendingFromIdle(out: OutputTrack, t: number, q: number): boolean {
  for (const j of PART_JOINTS[PART_NAMES[q]!]) if (out.source[t * JOINT_COUNT + j] === FROM_SEGMENT) return false;
  return true;
}

/** Joint j's move from frame t - 1 to t: on the floor plane (x, z), or in 3D (withHeight). */
function planarStep(pos: ArrayLike<number>, t: number, j: number, withHeight: boolean): number {
  const a = t * FEATURE_SIZE + j * 3;
  const b = a - FEATURE_SIZE;
  const dx = pos[a]! - pos[b]!;
  const dy = withHeight ? pos[a + 1]! - pos[b + 1]! : 0;
  const dz = pos[a + 2]! - pos[b + 2]!;
  return Math.hypot(dx, dy, dz);
}

/** Part q of output frame t follows a segment, or one of its joints is still blending. */
export function partFromSegment(out: OutputTrack, t: number, q: number): boolean {
  for (const j of PART_JOINTS[PART_NAMES[q]!]) {
    const k = t * JOINT_COUNT + j;
    if (out.source[k] === FROM_SEGMENT || out.blending[k]) return true;
  }
  return false;
}

const ANGLE_RULE = BASELINE_RULES.indexOf('angle');
const HINGE_RULE = BASELINE_RULES.indexOf('hinge');

/**
 * Per output frame, 1 where a joint that follows a segment breaks a joint limit: the baseline's bend
 * limits between consecutive bones and its hinge rules (elbows against their hinge, knees forward), run
 * over the shown motion. The same rules as the baseline detector, so one definition of a limit.
 */
export function jointLimitFrames(out: OutputTrack): Uint8Array {
  const broke = new Uint8Array(out.frames);
  const rules = new BaselineScorer(out.fps);
  const tmp = new Float64Array(JOINT_COUNT);
  for (let t = 0; t < out.frames; t++) {
    rules.score(out.positions.subarray(t * FEATURE_SIZE, (t + 1) * FEATURE_SIZE), null, tmp);
    const R = rules.detail.rule;
    for (let j = 0; j < JOINT_COUNT; j++) {
      if (out.source[t * JOINT_COUNT + j] !== FROM_SEGMENT) continue;
      if (R[ANGLE_RULE * JOINT_COUNT + j]! >= 1 || R[HINGE_RULE * JOINT_COUNT + j]! >= 1) broke[t] = 1;
    }
  }
  return broke;
}
