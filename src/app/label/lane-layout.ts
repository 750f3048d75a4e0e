import type { LabelSegment, NamedLabels } from '../../labels/index.js';
import type { ZoomWindow } from '../playback/timeline-zoom.js';
import { frameToX } from '../playback/timeline-zoom.js';

/**
 * Where each annotator's label ranges go in the lanes under the timeline: pure geometry
 * (tests/unit/app/label/label-lanes.test.ts). A lane is one annotator; ranges of one lane that overlap (an
 * imported file may have them) are stacked in rows so none hides another.
 */
export type LaneKind = 'mine' | 'other' | 'sample';

export interface Lane {
  kind: LaneKind;
  /** The annotator's name as stored ('' = unnamed). */
  name: string;
  segments: readonly Readonly<LabelSegment>[];
}

/** A stroke being painted over your lane (src/app/label/paint-stroke.ts), frames lo..hi inclusive. */
export interface LanePaint {
  lo: number;
  hi: number;
  erase: boolean;
}

/** Every lane, in order: yours, the other annotators', the sample's own; none before your labels are open. */
export function laneList(
  mine: { name: string; segments: readonly Readonly<LabelSegment>[] } | null,
  others: readonly NamedLabels[],
  sample: NamedLabels | null,
): Lane[] {
  if (!mine) return [];
  return [
    { kind: 'mine', name: mine.name, segments: mine.segments },
    ...others.map((o): Lane => ({ kind: 'other', name: o.name, segments: o.labels.segments })),
    ...(sample ? [{ kind: 'sample', name: sample.name, segments: sample.labels.segments } as Lane] : []),
  ];
}

export interface LaneSpan {
  start: number;
  end: number;
}

export interface LaneBox {
  /** Index of the range in the lane's list. */
  index: number;
  /** Row within the lane (0 unless ranges overlap). */
  row: number;
  /** Left x and width in the lane's pixels, clipped to [x0, x1]. */
  x: number;
  width: number;
  /** Whether each edge is in view (a clipped edge cannot be grabbed). */
  startVisible: boolean;
  endVisible: boolean;
}

/** Narrowest a range is drawn, px (a one-frame range of a long recording stays visible). */
export const MIN_BOX_PX = 3;

/** Row per range: greedy, in start order, each range in the first row whose last range ended before it. */
export function packRows(spans: readonly LaneSpan[]): { rows: number[]; count: number } {
  const order = spans
    .map((_, i) => i)
    .sort((a, b) => spans[a]!.start - spans[b]!.start || spans[a]!.end - spans[b]!.end);
  const rowEnds: number[] = [];
  const rows = new Array<number>(spans.length).fill(0);
  for (const i of order) {
    const s = spans[i]!;
    let r = rowEnds.findIndex((e) => e <= s.start);
    if (r < 0) {
      r = rowEnds.length;
      rowEnds.push(s.end);
    } else rowEnds[r] = s.end;
    rows[i] = r;
  }
  return { rows, count: Math.max(1, rowEnds.length) };
}

/** The boxes of the ranges in view for frames x0..x1 at window w. */
export function layoutLane(
  spans: readonly LaneSpan[],
  w: ZoomWindow,
  x0: number,
  x1: number,
): { boxes: LaneBox[]; rows: number } {
  const { rows, count } = packRows(spans);
  const boxes: LaneBox[] = [];
  spans.forEach((s, index) => {
    const a = frameToX(w, s.start, x0, x1);
    const b = frameToX(w, s.end, x0, x1);
    if (b < x0 || a > x1) return;
    let left = Math.max(x0, a);
    let right = Math.min(x1, b);
    if (right - left < MIN_BOX_PX) {
      const mid = (left + right) / 2;
      left = Math.max(x0, Math.min(x1 - MIN_BOX_PX, mid - MIN_BOX_PX / 2));
      right = left + MIN_BOX_PX;
    }
    boxes.push({
      index,
      row: rows[index]!,
      x: left,
      width: right - left,
      startVisible: a >= x0 - 0.5,
      endVisible: b <= x1 + 0.5,
    });
  });
  return { boxes, rows: count };
}
