import type { MotionSegment } from '../models/index.js';

/**
 * Segment selection. The selector (an LSTM over the recent OUTPUT poses) is asked only when something
 * changes: a part becomes flagged, the playing segment reaches its last frame, the avatar goes idle, or
 * the playing segment would add a gesture on a replaced part (AddressingGate.addsAt).
 * The pick is the argmax over the allowed segments, except that the playing one is kept unless another
 * beats it by more than the re-pick margin: switching costs a transition, staying costs nothing.
 */
/** Why a segment is picked: a part newly flagged, the segment's end, nobody or all flagged, or it would add a gesture. */
export type SelectReason = 'flagged' | 'ended' | 'idle' | 'gesture';

/**
 * probs: K selector probabilities; candidates: allowed segment indices (ascending); current: the playing
 * segment or null. Ties go to the lowest index; NaN never wins.
 */
export function pickSegment(
  probs: ArrayLike<number>,
  candidates: readonly number[],
  current: number | null,
  margin: number,
): number {
  if (candidates.length === 0) throw new RangeError('no segment to pick from');
  let best = candidates[0]!;
  let bestP = -Infinity;
  for (const k of candidates) {
    const p = probs[k]!;
    if (!Number.isNaN(p) && p > bestP) {
      best = k;
      bestP = p;
    }
  }
  if (current !== null && best !== current && candidates.includes(current)) {
    const pc = probs[current]!;
    if (!Number.isNaN(pc) && pc >= bestP - margin) return current;
  }
  return best;
}

/** Indices of the segments idle motion may use: those marked idle, or every one when none is. */
export function idleCandidates(segments: readonly MotionSegment[]): number[] {
  const idle = segments.filter((s) => s.idle && s.length > 0).map((s) => s.index);
  return idle.length ? idle : segments.filter((s) => s.length > 0).map((s) => s.index);
}

export function allCandidates(segments: readonly MotionSegment[]): number[] {
  return segments.filter((s) => s.length > 0).map((s) => s.index);
}
