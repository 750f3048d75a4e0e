import { armPenetration, FEATURE_SIZE, JOINT_COUNT, PART_JOINTS, PART_NAMES } from '../../core/index.js';
import { BASELINE_RULES, BaselineScorer, FOOT_LEGS, PLANTED_STEP } from '../../pipeline/index.js';
import type { InputTrack, OutputTrack } from './tracks.js';
import { FROM_SEGMENT } from './tracks.js';

/*
 * "A body that holds together": a replaced arm does not pass through the torso or the head, a replaced
 * leg keeps its foot where the operator's planted foot is, and replaced joints keep the joint limits.
 */

// The body's capsules live in the core, one definition with the pipeline's ArmsClear.
export {
  armPenetration,
  FOREARM_RADIUS,
  HAND_RADIUS,
  HEAD_RADIUS,
  segmentDistance,
  TORSO_RADIUS,
} from '../../core/index.js';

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
