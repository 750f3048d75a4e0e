import { describe, expect, it } from 'vitest';
import { LabelEditor } from '../../../../src/labels/label-editor.js';
import { layoutLane, MIN_BOX_PX, packRows } from '../../../../src/app/label/lane-layout.js';
import { dragEdge, edgeNear } from '../../../../src/labels/range-drag.js';
import { fullWindow } from '../../../../src/app/playback/timeline-zoom.js';

const segs = [
  { start: 10, end: 20 },
  { start: 30, end: 40 },
  { start: 40, end: 50 },
];

describe('dragging a range edge', () => {
  it('moves the edge to the nearest frame boundary', () => {
    expect(dragEdge(segs, 0, 'start', 4.4, 100)).toEqual({ start: 4, end: 20 });
    expect(dragEdge(segs, 0, 'end', 24.6, 100)).toEqual({ start: 10, end: 25 });
  });

  it("stops at the neighbouring range and at the recording's ends", () => {
    expect(dragEdge(segs, 0, 'end', 35, 100)).toEqual({ start: 10, end: 30 });
    expect(dragEdge(segs, 1, 'start', 12, 100)).toEqual({ start: 20, end: 40 });
    expect(dragEdge(segs, 0, 'start', -50, 100)).toEqual({ start: 0, end: 20 });
    expect(dragEdge(segs, 2, 'end', 500, 100)).toEqual({ start: 40, end: 100 });
  });

  it('keeps at least one frame: an edge dragged past the other stops one frame short', () => {
    expect(dragEdge(segs, 0, 'start', 90, 100)).toEqual({ start: 19, end: 20 });
    expect(dragEdge(segs, 0, 'end', 0, 100)).toEqual({ start: 10, end: 11 });
    expect(dragEdge(segs, 0, 'end', NaN, 100)).toEqual({ start: 10, end: 20 });
  });

  it('grabs the nearest edge within reach, the range under the pointer on a shared boundary', () => {
    expect(edgeNear(segs, 10.3, 1)).toEqual({ index: 0, edge: 'start' });
    expect(edgeNear(segs, 25, 1)).toBeNull();
    expect(edgeNear(segs, 40.2, 1)).toEqual({ index: 2, edge: 'start' });
    expect(edgeNear(segs, 39.8, 1)).toEqual({ index: 1, edge: 'end' });
  });

  it('is one undoable step in the editor, with the same rules', () => {
    const e = new LabelEditor(100, 30, 'kim', [
      { start: 10, end: 20, label: 'inappropriate' },
      { start: 30, end: 40, label: 'inappropriate', note: 'x' },
    ]);
    expect(e.resize(0, 5, 35)).toBe(true);
    expect(e.segments.map((s) => [s.start, s.end])).toEqual([
      [5, 30],
      [30, 40],
    ]);
    expect(e.segments[0]!.annotator).toBe('kim');
    e.undo();
    expect(e.segments.map((s) => [s.start, s.end])).toEqual([
      [10, 20],
      [30, 40],
    ]);
    expect(e.resize(5, 0, 1)).toBe(false);
  });
});

describe('lane layout', () => {
  it('stacks overlapping ranges of one lane in rows, and keeps touching ones in one row', () => {
    expect(
      packRows([
        { start: 0, end: 10 },
        { start: 10, end: 20 },
      ]),
    ).toEqual({ rows: [0, 0], count: 1 });
    expect(
      packRows([
        { start: 0, end: 10 },
        { start: 5, end: 20 },
        { start: 12, end: 30 },
      ]),
    ).toEqual({ rows: [0, 1, 0], count: 2 });
    expect(packRows([]).count).toBe(1);
  });

  it('places ranges where the strip draws those frames, clipped to what is in view', () => {
    const { boxes } = layoutLane(
      [
        { start: 0, end: 50 },
        { start: 60, end: 100 },
      ],
      fullWindow(101),
      100,
      1100,
    );
    expect(boxes[0]).toMatchObject({ index: 0, x: 100, width: 500, startVisible: true, endVisible: true });
    const zoomed = layoutLane(
      [
        { start: 0, end: 50 },
        { start: 60, end: 100 },
      ],
      { start: 40, span: 20 },
      0,
      200,
    );
    // The first range's start is off to the left (not grabbable); the second starts at the right edge.
    expect(zoomed.boxes.map((b) => [b.index, b.x, b.width, b.startVisible, b.endVisible])).toEqual([
      [0, 0, 100, false, true],
      [1, 200 - MIN_BOX_PX, MIN_BOX_PX, true, false],
    ]);
  });

  it('keeps a one-frame range of a long recording visible', () => {
    const { boxes } = layoutLane([{ start: 500, end: 501 }], fullWindow(18000), 0, 1000);
    expect(boxes[0]!.width).toBe(MIN_BOX_PX);
  });
});
