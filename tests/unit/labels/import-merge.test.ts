import { describe, expect, it } from 'vitest';
import { freeName, keptFile, planImport, segmentsBy } from '../../../src/labels/import-merge.js';
import type { LabelFile, LabelSegment } from '../../../src/labels/label-file.js';

const seg = (start: number, end: number, annotator?: string): LabelSegment => ({
  start,
  end,
  label: 'inappropriate',
  ...(annotator !== undefined ? { annotator } : {}),
});
const file = (...segments: LabelSegment[]): LabelFile => ({ version: 1, frameCount: 100, fps: 30, segments });

describe('import merge rules', () => {
  it('puts your own segments into the editor and keeps every other annotator beside them', () => {
    const f = file(seg(0, 5, 'kim'), seg(10, 20, 'lee'), seg(30, 40, 'kim'), seg(50, 60));
    const plan = planImport(f, 'kim', false)!;
    expect(plan.into).toBe('kim');
    expect(plan.segments.map((s) => [s.start, s.end])).toEqual([
      [0, 5],
      [30, 40],
    ]);
    // Sorted as annotators() sorts them; the unnamed ones ('') are a group of their own.
    expect(plan.kept).toEqual(['', 'lee']);
  });

  it('continues a one-annotator file in an empty editor, but never over labels already there', () => {
    const f = file(seg(10, 20, 'lee'), seg(30, 40, 'lee'));
    expect(planImport(f, 'kim', true)).toEqual({ into: 'lee', segments: f.segments, kept: [] });
    expect(planImport(f, 'kim', false)).toEqual({ into: null, segments: [], kept: ['lee'] });
    // An unnamed file is one annotator too: '' goes into the editor.
    expect(planImport(file(seg(1, 2)), 'kim', true)?.into).toBe('');
  });

  it('keeps a file of several others whole, and reports a file with no segments', () => {
    const f = file(seg(10, 20, 'lee'), seg(30, 40, 'ana'));
    expect(planImport(f, 'kim', true)).toEqual({ into: null, segments: [], kept: ['ana', 'lee'] });
    expect(planImport(file(), 'kim', true)).toBeNull();
  });

  it('stores a kept annotator under the name it is given, the rest of the file unchanged', () => {
    const f = file(seg(0, 5, 'kim'), seg(10, 20), seg(30, 40));
    expect(segmentsBy(f, '').map((s) => s.start)).toEqual([10, 30]);
    const kept = keptFile(f, '', '(unnamed) (imported)');
    expect(kept).toEqual({
      version: 1,
      frameCount: 100,
      fps: 30,
      segments: [seg(10, 20, '(unnamed) (imported)'), seg(30, 40, '(unnamed) (imported)')],
    });
    expect(f.segments[1]!.annotator).toBeUndefined(); // the imported file itself is not changed
  });

  it('picks a free name: the name itself, else numbered "(imported)" names', () => {
    expect(freeName('lee', new Set(['kim']), 'imported')).toBe('lee');
    expect(freeName('lee', new Set(['lee']), 'imported')).toBe('lee (imported)');
    expect(freeName('lee', new Set(['lee', 'lee (imported)']), 'imported')).toBe('lee (imported 2)');
    expect(freeName('lee', new Set(['lee', 'lee (imported)', 'lee (imported 2)']), 'imported')).toBe(
      'lee (imported 3)',
    );
  });
});
