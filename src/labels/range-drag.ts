/**
 * Dragging a label range's edges on the timeline: the rules, without DOM (tests/unit/app/label/label-lanes.test.ts).
 * A range is [start, end) in frames; its edges sit on frame boundaries. One annotator's ranges never
 * overlap, so an edge stops at the neighbouring range, and a range keeps at least one frame.
 */
export type Edge = 'start' | 'end';

export interface Span {
  start: number;
  end: number;
}

/**
 * The range i becomes when its `edge` is dragged to boundary `to` (rounded to a whole frame); `segs` are
 * one annotator's ranges, sorted and not overlapping.
 */
export function dragEdge(segs: readonly Span[], i: number, edge: Edge, to: number, frameCount: number): Span {
  const s = segs[i];
  if (!s) throw new RangeError(`no range ${i}`);
  const b = Number.isFinite(to) ? Math.round(to) : edge === 'start' ? s.start : s.end;
  if (edge === 'start') {
    const floor = i > 0 ? Math.max(0, segs[i - 1]!.end) : 0;
    return { start: Math.min(s.end - 1, Math.max(floor, b)), end: s.end };
  }
  const ceil = i + 1 < segs.length ? Math.min(frameCount, segs[i + 1]!.start) : frameCount;
  return { start: s.start, end: Math.max(s.start + 1, Math.min(ceil, b)) };
}

/**
 * The edge a pointer at frame position `at` (fractional) grabs: the nearest range edge within `slopFrames`,
 * preferring the range the pointer is inside when two edges touch. Null when none is near.
 */
export function edgeNear(segs: readonly Span[], at: number, slopFrames: number): { index: number; edge: Edge } | null {
  let best: { index: number; edge: Edge } | null = null;
  let bestD = Infinity;
  for (let index = 0; index < segs.length; index++) {
    const s = segs[index]!;
    for (const edge of ['start', 'end'] as const) {
      let d = Math.abs(at - (edge === 'start' ? s.start : s.end));
      if (d > slopFrames) continue;
      // On a shared boundary, the range the pointer is over wins.
      if (!(at >= s.start && at <= s.end)) d += 1e-6;
      if (d < bestD) {
        bestD = d;
        best = { index, edge };
      }
    }
  }
  return best;
}
