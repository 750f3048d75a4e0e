import { describe, expect, it } from 'vitest';
import { laneList } from '../../../../src/app/label/lane-layout.js';
import type { LabelFile, LabelSegment } from '../../../../src/labels/label-file.js';

const seg = (start: number, end: number): LabelSegment => ({ start, end, label: 'inappropriate' });
const file = (...segments: LabelSegment[]): LabelFile => ({ version: 1, frameCount: 100, fps: 30, segments });

describe('the lanes under the timeline', () => {
  it("are yours first, then the other annotators' in order, then the sample's", () => {
    const mine = [seg(0, 5)];
    const lanes = laneList(
      { name: 'kim', segments: mine },
      [
        { name: 'lee', labels: file(seg(10, 20)) },
        { name: '', labels: file() },
      ],
      { name: 'generator', labels: file(seg(30, 40)) },
    );
    expect(lanes.map((l) => [l.kind, l.name, l.segments.length])).toEqual([
      ['mine', 'kim', 1],
      ['other', 'lee', 1],
      ['other', '', 0],
      ['sample', 'generator', 1],
    ]);
    expect(lanes[0]!.segments).toBe(mine);
  });

  it('are none before your labels are open, and have no sample lane without a sample', () => {
    expect(laneList(null, [{ name: 'lee', labels: file(seg(10, 20)) }], { name: 'g', labels: file() })).toEqual([]);
    expect(laneList({ name: '', segments: [] }, [], null).map((l) => l.kind)).toEqual(['mine']);
  });
});
