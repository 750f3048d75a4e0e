import { angleBetween, FEATURE_SIZE, J, jointRotation, PART_COUNT, PART_JOINTS, PART_NAMES } from '../core/index.js';

/**
 * Segments that address someone (a wave, a point, a bow, a guiding arm): the one definition the selector
 * (which must not play one on a part alone) and the output judge (which counts the frames that do) share.
 * The library names each segment by the scenario it came from; in a frame of such a segment the gesture
 * is carried by the parts that are away from rest (the library's idle pose). A replaced part carrying it
 * adds a gesture unless a live part carrying it matches the operator's own pose (their torso bowing with
 * the segment's, say).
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
  PART_JOINTS[p].filter(
    (j) =>
      ![
        J.HandLeft,
        J.HandRight,
        J.HandTipLeft,
        J.HandTipRight,
        J.ThumbLeft,
        J.ThumbRight,
        J.FootLeft,
        J.FootRight,
      ].includes(j),
  ),
);

/** Mean geodesic angle (rad) between part q's joints in two feature rows. */
export function partDistance(a: ArrayLike<number>, oa: number, b: ArrayLike<number>, ob: number, q: number): number {
  const js = POSE_JOINTS[q]!;
  let sum = 0;
  for (const j of js) sum += angleBetween(jointRotation(a, oa, j), jointRotation(b, ob, j));
  return sum / js.length;
}

/** Whether part q carries the gesture in the segment row at `so` (away from rest). */
export function carriesGesture(seg: ArrayLike<number>, so: number, rest: ArrayLike<number>, q: number): boolean {
  return partDistance(seg, so, rest, 0, q) > GESTURE_FROM_REST;
}

/** Whether the operator's part q (input row at `io`) makes the segment's gesture (row at `so`). */
export function makesGesture(
  input: ArrayLike<number>,
  io: number,
  seg: ArrayLike<number>,
  so: number,
  q: number,
): boolean {
  return partDistance(input, io, seg, so, q) < SAME_GESTURE;
}

/**
 * The rest pose: the mean over every frame of the library's idle segments (near one pose, so averaging
 * rotation vectors is close enough). Null when the library has none.
 */
export function restPose(
  segments: readonly { idle: boolean; length: number; frames: Float32Array }[],
): Float32Array | null {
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

/**
 * The selector's side: which segments may play on a set of replaced parts without adding a gesture.
 * A segment that addresses someone may when none of the replaced parts ever carries its gesture, or when
 * some live part of the operator is making it (matches one of the segment's frames that carry it on that
 * part). Checked only when a segment is picked, so a pick stays as deterministic as its inputs.
 */
export class AddressingGate {
  /** Per segment index: per frame and part, 1 where the part carries the gesture (null: not addressing). */
  private readonly carries = new Map<
    number,
    { frames: Float32Array; length: number; at: Uint8Array; any: Uint8Array }
  >();

  constructor(
    segments: readonly { index: number; name: string; idle: boolean; length: number; frames: Float32Array }[],
  ) {
    const rest = restPose(segments);
    if (!rest) return; // no rest pose to tell a gesture from: nothing is held back
    for (const s of segments) {
      if (!addressingGesture(s.name)) continue;
      const at = new Uint8Array(s.length * PART_COUNT);
      const any = new Uint8Array(PART_COUNT);
      for (let t = 0; t < s.length; t++) {
        for (let q = 0; q < PART_COUNT; q++) {
          if (!carriesGesture(s.frames, t * FEATURE_SIZE, rest, q)) continue;
          at[t * PART_COUNT + q] = 1;
          any[q] = 1;
        }
      }
      this.carries.set(s.index, { frames: s.frames, length: s.length, at, any });
    }
  }

  /**
   * Whether segment k would add a gesture on the replaced parts (replaced[q] != 0), the operator's pose
   * being the input row at `io`.
   */
  adds(k: number, replaced: ArrayLike<number>, input: ArrayLike<number>, io = 0): boolean {
    const c = this.carries.get(k);
    if (!c) return false;
    let onReplaced = false;
    for (let q = 0; q < PART_COUNT; q++) if (replaced[q] && c.any[q]) onReplaced = true;
    if (!onReplaced) return false;
    for (let q = 0; q < PART_COUNT; q++) {
      if (replaced[q] || !c.any[q]) continue;
      for (let t = 0; t < c.length; t++) {
        if (c.at[t * PART_COUNT + q] && makesGesture(input, io, c.frames, t * FEATURE_SIZE, q)) return false;
      }
    }
    return true;
  }

  /**
   * Whether segment k's frame tau adds a gesture now, as the output's judge counts it (addedGestureFrames):
   * a replaced part carries it there and no live part carrying it there makes it (the operator's row at `io`).
   */
  addsAt(k: number, tau: number, replaced: ArrayLike<number>, input: ArrayLike<number>, io = 0): boolean {
    const c = this.carries.get(k);
    if (!c || tau < 0 || tau >= c.length) return false;
    let onReplaced = false;
    for (let q = 0; q < PART_COUNT; q++) if (replaced[q] && c.at[tau * PART_COUNT + q]) onReplaced = true;
    if (!onReplaced) return false;
    for (let q = 0; q < PART_COUNT; q++) {
      if (replaced[q] || !c.at[tau * PART_COUNT + q]) continue;
      if (makesGesture(input, io, c.frames, tau * FEATURE_SIZE, q)) return false;
    }
    return true;
  }

  /** The candidates none of whose frames carries a gesture on a replaced part; all of them if none. */
  quiet(candidates: readonly number[], replaced: ArrayLike<number>): readonly number[] {
    const ok = candidates.filter((k) => {
      const c = this.carries.get(k);
      if (!c) return true;
      for (let q = 0; q < PART_COUNT; q++) if (replaced[q] && c.any[q]) return false;
      return true;
    });
    return ok.length ? ok : candidates;
  }

  /** The candidates (ascending) that add no gesture on the replaced parts; all of them if none would. */
  allowed(
    candidates: readonly number[],
    replaced: ArrayLike<number>,
    input: ArrayLike<number>,
    io = 0,
  ): readonly number[] {
    const ok = candidates.filter((k) => !this.adds(k, replaced, input, io));
    return ok.length ? ok : candidates;
  }
}
