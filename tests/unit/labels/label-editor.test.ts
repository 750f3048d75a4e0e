import { describe, expect, it } from 'vitest';
import { LabelEditor } from '../../../src/labels/label-editor.js';
import { frameMask, parseLabelFile, serializeLabelFile } from '../../../src/labels/label-file.js';

const ranges = (e: LabelEditor) =>
  e.segments.map((s) => [s.start, s.end, (s.parts ?? []).join('+') || '*', s.note ?? '']);

describe('label editor', () => {
  it('paints ranges like a brush: overlaps are replaced, touching equal ranges merge', () => {
    const e = new LabelEditor(100, 30, 'kim');
    expect(e.mark(10, 20)).toBe(true);
    expect(e.mark(20, 30)).toBe(true); // touches with the same brush: one segment
    expect(ranges(e)).toEqual([[10, 30, '*', '']]);
    e.mark(15, 25, { parts: ['right_arm'], note: 'nose' });
    expect(ranges(e)).toEqual([
      [10, 15, '*', ''],
      [15, 25, 'right_arm', 'nose'],
      [25, 30, '*', ''],
    ]);
    e.erase(12, 27);
    expect(ranges(e)).toEqual([
      [10, 12, '*', ''],
      [27, 30, '*', ''],
    ]);
    // A reversed or out-of-range drag is clamped; an empty one changes nothing (no undo step).
    e.mark(105, 95);
    expect(ranges(e).at(-1)).toEqual([95, 100, '*', '']);
    expect(e.mark(50, 50)).toBe(false);
    expect(e.segments.every((s) => s.annotator === 'kim')).toBe(true);
  });

  it('edits parts and notes of the segment under the playhead', () => {
    const e = new LabelEditor(50, 30, '');
    e.mark(5, 10);
    const i = e.segmentAt(7);
    expect(i).toBe(0);
    expect(e.segmentAt(10)).toBe(-1);
    e.togglePart(i, 'left_arm');
    e.togglePart(i, 'head');
    expect(e.segments[0]!.parts).toEqual(['head', 'left_arm']);
    e.togglePart(i, 'head');
    e.togglePart(i, 'left_arm');
    expect(e.segments[0]!.parts).toBeUndefined(); // no parts left: whole body again
    e.setNote(i, 'yawns');
    expect(e.segments[0]!.note).toBe('yawns');
    e.remove(i);
    expect(e.segments).toEqual([]);
  });

  it('undoes and redoes every edit without limit; a new edit clears redo', () => {
    const e = new LabelEditor(2000, 30, 'a');
    const states: string[] = [serializeLabelFile(e.toLabelFile())];
    for (let k = 0; k < 500; k++) {
      e.mark(k * 3, k * 3 + 2, { parts: k % 2 ? ['head'] : [], note: '' });
      states.push(serializeLabelFile(e.toLabelFile()));
    }
    for (let k = 499; k >= 0; k--) {
      expect(e.undo()).toBe(true);
      expect(serializeLabelFile(e.toLabelFile())).toBe(states[k]);
    }
    expect(e.undo()).toBe(false);
    for (let k = 1; k <= 500; k++) {
      expect(e.redo()).toBe(true);
      expect(serializeLabelFile(e.toLabelFile())).toBe(states[k]);
    }
    expect(e.redo()).toBe(false);
    e.undo();
    e.erase(0, 10);
    expect(e.canRedo).toBe(false);
  });

  it('imports overlapping labels (later wins) and writes a valid label file', () => {
    const e = new LabelEditor(30, 30, 'lee', [
      { start: 0, end: 10, label: 'inappropriate', annotator: 'someone', parts: ['torso'] },
      { start: 5, end: 15, label: 'inappropriate', note: 'later' },
      { start: 25, end: 40, label: 'inappropriate' },
    ]);
    expect(ranges(e)).toEqual([
      [0, 5, 'torso', ''],
      [5, 15, '*', 'later'],
      [25, 30, '*', ''],
    ]);
    const file = parseLabelFile(serializeLabelFile(e.toLabelFile()));
    expect([...frameMask(file)].join('')).toBe('1'.repeat(15) + '0'.repeat(10) + '1'.repeat(5));
    expect(file.segments.every((s) => s.annotator === 'lee')).toBe(true);
    e.replaceAll([]);
    expect(e.segments).toEqual([]);
    e.undo();
    expect(e.segments).toHaveLength(3);
  });
});
