import { FEATURE_SIZE, J, PART_COUNT, PART_JOINTS, PART_NAMES } from '../../core/skeleton/joints.js';
import { angleBetween } from '../../core/math/quat.js';
import { jointRotation } from './steps.js';
import type { InputTrack, OutputTrack } from './tracks.js';

/**
 * Added gestures: a replaced part playing a gesture that addresses someone (a wave, a point, a bow, a
 * guiding arm) while the operator is not making it. The library names each segment by the scenario it
 * came from; in a frame of such a segment the gesture is carried by the parts that are away from rest
 * (the library's idle pose). The frame adds a gesture when a replaced part carries it and no live part
 * carrying it matches the operator's own pose (their torso bowing with the segment's, say).
 */
export const ADDRESSING_GESTURES = ['wave', 'point', 'bow', 'guide'] as const;
/** A part is away from rest, carrying the gesture, at a mean joint angle from the idle pose above this (rad). */
export const GESTURE_FROM_REST = 0.35;
/** The operator's live part makes the same gesture within this mean joint angle of the segment's (rad). */
export const SAME_GESTURE = 0.3;

/** The addressing gesture a segment name plays ("bow-45-a" -> "bow"), or null. */
export function addressingGesture(name: string): string | null {
  const m = /^([a-z]+)(?:-|$)/.exec(name);
  return m && (ADDRESSING_GESTURES as readonly string[]).includes(m[1]!) ? m[1]! : null;
}

/** Joints a part's pose is compared on: the sensor's hands, tips, thumbs and feet wander, so not those. */
const POSE_JOINTS: readonly (readonly number[])[] = PART_NAMES.map((p) =>
  PART_JOINTS[p].filter((j) => ![J.HandLeft, J.HandRight, J.HandTipLeft, J.HandTipRight, J.ThumbLeft, J.ThumbRight, J.FootLeft, J.FootRight].includes(j)),
);

/** Mean geodesic angle (rad) between part q's joints in two feature rows. */
export function partDistance(a: ArrayLike<number>, oa: number, b: ArrayLike<number>, ob: number, q: number): number {
  const js = POSE_JOINTS[q]!;
  let sum = 0;
  for (const j of js) sum += angleBetween(jointRotation(a, oa, j), jointRotation(b, ob, j));
  return sum / js.length;
}

/**
 * The rest pose: the mean over every frame of the library's idle segments (near one pose, so averaging
 * rotation vectors is close enough). Null when the library has none.
 */
export function restPose(segments: readonly { idle: boolean; length: number; frames: Float32Array }[]): Float32Array | null {
  const sum = new Float64Array(FEATURE_SIZE);
  let n = 0;
  for (const s of segments) {
    if (!s.idle) continue;
    for (let t = 0; t < s.length; t++) {
      for (let c = 0; c < FEATURE_SIZE; c++) sum[c] = sum[c]! + s.frames[t * FEATURE_SIZE + c]!;
      n++;
    }
  }
  return n ? Float32Array.from(sum, (v) => v / n) : null;
}

/** Per output frame, 1 where a replaced part plays an addressing gesture the operator is not making. */
export function addedGestureFrames(
  input: InputTrack,
  out: OutputTrack,
  segments: readonly { index: number; name: string; frames: Float32Array }[],
  rest: Float32Array,
): Uint8Array {
  const added = new Uint8Array(out.frames);
  const byIndex = new Map(segments.map((s) => [s.index, s]));
  for (let t = 0; t < out.frames; t++) {
    const k = out.segment[t]!;
    if (k < 0 || out.idle[t] || !out.present[t] || !input.present[t]) continue;
    const seg = byIndex.get(k);
    if (!seg || !addressingGesture(seg.name)) continue;
    const so = out.tau[t]! * FEATURE_SIZE;
    let carriedByReplaced = false;
    let operatorMakesIt = false;
    for (let q = 0; q < PART_COUNT; q++) {
      if (partDistance(seg.frames, so, rest, 0, q) <= GESTURE_FROM_REST) continue;
      if (out.replaced[t * PART_COUNT + q]) carriedByReplaced = true;
      else if (partDistance(input.features, t * FEATURE_SIZE, seg.frames, so, q) < SAME_GESTURE) operatorMakesIt = true;
    }
    if (carriedByReplaced && !operatorMakesIt) added[t] = 1;
  }
  return added;
}

