import { describe, expect, it } from 'vitest';
import { LabelEditor } from '../../../../src/labels/label-editor.js';
import { PaintStroke } from '../../../../src/app/label/paint-stroke.js';

const ranges = (e: LabelEditor) =>
  e.segments.map((s) => [s.start, s.end, (s.parts ?? []).join('+') || '*', s.note ?? '']);

describe('painting a stroke', () => {
  it('covers every frame the playhead passed, stepping either way', () => {
    const p = new PaintStroke(false, 10);
    expect(p.follow(12, false)).toBe(true);
    expect(p.follow(7, false)).toBe(true); // stepped back (not playing): the stroke grows to the left
    expect([p.lo, p.hi, p.last]).toEqual([7, 12, 7]);
    expect(p.overlay()).toEqual({ lo: 7, hi: 12, erase: false });
  });

  it('stops when playback loops back to the start, covering nothing more', () => {
    const p = new PaintStroke(true, 80);
    expect(p.follow(95, true)).toBe(true);
    expect(p.follow(2, true)).toBe(false);
    expect([p.lo, p.hi, p.last]).toEqual([80, 95, 95]);
  });

  it('becomes one edit, its last frame included: marked with the brush, or erased', () => {
    const e = new LabelEditor(100, 30, 'kim');
    const mark = new PaintStroke(false, 10);
    mark.follow(19, true);
    mark.applyTo(e, { parts: ['head'], note: 'yawns' });
    expect(ranges(e)).toEqual([[10, 20, 'head', 'yawns']]);
    const erase = new PaintStroke(true, 12);
    erase.follow(14, false);
    erase.applyTo(e, { parts: [], note: '' });
    expect(ranges(e)).toEqual([
      [10, 12, 'head', 'yawns'],
      [15, 20, 'head', 'yawns'],
    ]);
    e.undo();
    expect(ranges(e)).toEqual([[10, 20, 'head', 'yawns']]); // one stroke, one undo step
  });

  it('hands the lanes a copy that does not follow later frames', () => {
    const p = new PaintStroke(false, 5);
    const o = p.overlay();
    p.follow(9, true);
    expect(o).toEqual({ lo: 5, hi: 5, erase: false });
  });
});
