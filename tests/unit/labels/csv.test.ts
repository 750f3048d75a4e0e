import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { csvToLabels, labelsToCsv, parseCsv } from '../../../src/labels/csv.js';
import { annotators, frameMask, partMask, type LabelFile } from '../../../src/labels/label-file.js';

const LABELS: LabelFile = {
  version: 1,
  frameCount: 8,
  fps: 30,
  segments: [
    {
      start: 1,
      end: 4,
      label: 'inappropriate',
      parts: ['right_arm'],
      annotator: 'Ann, "A."',
      note: 'nose, then cheek',
    },
    { start: 3, end: 5, label: 'inappropriate', parts: ['head'], annotator: 'Ann, "A."' },
    { start: 6, end: 8, label: 'inappropriate', annotator: 'bo' },
  ],
};

describe('label CSV', () => {
  it('writes one row per frame and annotator with the documented columns', () => {
    const csv = labelsToCsv(LABELS);
    const lines = csv.trimEnd().split('\n');
    expect(lines[0]).toBe('frame,time,label,parts,annotator,note');
    expect(lines).toHaveLength(1 + 8 * 2);
    expect(lines[1]).toBe('0,0,appropriate,,"Ann, ""A.""",');
    expect(lines[2]).toBe('1,0.033333,inappropriate,right_arm,"Ann, ""A.""","nose, then cheek"');
    expect(lines[4]).toBe('3,0.1,inappropriate,head;right_arm,"Ann, ""A.""","nose, then cheek"');
    expect(lines[5]).toBe('4,0.133333,inappropriate,head,"Ann, ""A.""",');
    expect(lines[16]).toBe('7,0.233333,inappropriate,,bo,');
  });

  it('parses its own export back to the same masks per annotator and part', () => {
    const back = csvToLabels(labelsToCsv(LABELS), 'x.csv');
    expect(back.frameCount).toBe(8);
    expect(back.fps).toBe(30);
    expect(annotators(back)).toEqual(annotators(LABELS));
    for (const a of annotators(LABELS)) {
      expect([...frameMask(back, { annotator: a })]).toEqual([...frameMask(LABELS, { annotator: a })]);
      expect([...partMask(back, { annotator: a })]).toEqual([...partMask(LABELS, { annotator: a })]);
    }
    expect(back.segments.find((s) => s.start === 1)?.note).toBe('nose, then cheek');
  });

  it('reads hand-made files: any column order, CRLF, BOM, no time column, fps from times', () => {
    const text =
      '\ufeffLabel,Frame,Parts\r\ninappropriate,2,left_arm|torso\r\nappropriate,3,\r\ninappropriate,4,\r\n\r\n';
    const l = csvToLabels(text, 'h.csv', { frameCount: 6 });
    expect(l.fps).toBe(30);
    expect(l.segments).toEqual([
      { start: 2, end: 3, label: 'inappropriate', parts: ['torso', 'left_arm'] },
      { start: 4, end: 5, label: 'inappropriate' },
    ]);
    const at25 = csvToLabels('frame,time,label\n0,0,appropriate\n50,2,inappropriate\n', 'f.csv');
    expect(at25.fps).toBe(25);
    expect(at25.frameCount).toBe(51);
  });

  it('reports bad rows with file, line and field', () => {
    const bad = (text: string, re: RegExp) => {
      let err: unknown;
      try {
        csvToLabels(text, 'bad.csv');
      } catch (e) {
        err = e;
      }
      expect(err).toBeInstanceOf(DecorumError);
      expect((err as Error).message).toMatch(re);
    };
    bad(
      'frame,label\n0,appropriate\n1,rude\n',
      /^bad\.csv, line 3, field "label": must be "appropriate" or "inappropriate", got "rude"/,
    );
    bad('frame,label,parts\n0,inappropriate,tail\n', /line 2, field "parts": "tail" is not a body part/);
    bad('frame,label\n-1,appropriate\n', /line 2, field "frame"/);
    bad('frame,label\n1.5,appropriate\n', /line 2, field "frame"/);
    bad('frame,time,label\n1,soon,appropriate\n', /line 2, field "time"/);
    bad('time,label\n0,appropriate\n', /no "frame" column/);
    bad('', /empty file/);
    bad('frame,label,note\n0,inappropriate,"never closed\n', /line 2: a quoted field is never closed/);
    expect(() => csvToLabels('frame,label\n9,inappropriate\n', 'c.csv', { frameCount: 5 })).toThrow(
      /frame 9 is past the recording's 5 frames/,
    );
  });

  it('parses RFC 4180 quoting, including newlines inside quotes, and keeps line numbers', () => {
    expect(parseCsv('a,"b ""c"", d"\n"x\ny",z', 't')).toEqual([
      { cells: ['a', 'b "c", d'], line: 1 },
      { cells: ['x\ny', 'z'], line: 2 },
    ]);
  });
});
