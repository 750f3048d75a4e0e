import { describe, expect, it } from 'vitest';
import { LabelEditor, type Brush } from '../../../src/labels/label-editor.js';
import { edgeFrom, editTarget, setNoteAt, togglePartAt } from '../../../src/labels/playhead-edit.js';

const brush: Brush = { parts: [], note: '' };

function editor(): LabelEditor {
  const e = new LabelEditor(100, 30, 'kim');
  e.mark(10, 20);
  e.mark(40, 41);
  return e;
}

describe('edits at the playhead', () => {
  it('go to the range under the playhead, else (and always while painting) to the brush', () => {
    const e = editor();
    expect(editTarget(e, 15, false)).toBe(0);
    expect(editTarget(e, 20, false)).toBe(-1);
    expect(editTarget(e, 15, true)).toBe(-1);
    expect(editTarget(null, 15, false)).toBe(-1);
  });

  it('toggle a part on the range (undoable), leaving the brush as it is', () => {
    const e = editor();
    expect(togglePartAt(e, brush, 12, false, 'head')).toBe(brush);
    expect(e.segments[0]!.parts).toEqual(['head']);
    expect(e.canUndo).toBe(true);
    e.undo();
    expect(e.segments[0]!.parts).toBeUndefined();
  });

  it('toggle a part on the brush where there is no range, or while painting, in the order pressed', () => {
    const e = editor();
    const b1 = togglePartAt(e, brush, 30, false, 'right_arm');
    const b2 = togglePartAt(e, b1, 15, true, 'head');
    expect(b2.parts).toEqual(['right_arm', 'head']);
    expect(togglePartAt(e, b2, 30, false, 'right_arm').parts).toEqual(['head']);
    expect(e.segments[0]!.parts).toBeUndefined(); // the range under the playhead was not touched while painting
    expect(brush.parts).toEqual([]); // a new brush each time
  });

  it('set the note of the range, else of the brush', () => {
    const e = editor();
    expect(setNoteAt(e, brush, 10, false, 'yawns')).toBe(brush);
    expect(e.segments[0]!.note).toBe('yawns');
    expect(setNoteAt(e, brush, 25, false, 'next')).toEqual({ parts: [], note: 'next' });
    expect(setNoteAt(e, brush, 10, true, 'painting')).toEqual({ parts: [], note: 'painting' });
    expect(e.segments[0]!.note).toBe('yawns');
  });

  it("jump between range edges: a range's first and last frame, one-frame ranges once", () => {
    const segs = editor().segments; // [10, 20) and [40, 41): edges 10, 19, 40
    expect(edgeFrom(segs, 0, 1)).toBe(10);
    expect(edgeFrom(segs, 10, 1)).toBe(19);
    expect(edgeFrom(segs, 19, 1)).toBe(40);
    expect(edgeFrom(segs, 40, 1)).toBeUndefined();
    expect(edgeFrom(segs, 99, -1)).toBe(40);
    expect(edgeFrom(segs, 40, -1)).toBe(19);
    expect(edgeFrom(segs, 15, -1)).toBe(10);
    expect(edgeFrom(segs, 10, -1)).toBeUndefined();
    expect(edgeFrom([], 10, 1)).toBeUndefined();
  });
});
