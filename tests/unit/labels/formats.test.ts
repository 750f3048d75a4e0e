import { describe, expect, it } from 'vitest';
import { detectLabelFormat, readLabels, writeLabels } from '../../../src/labels/formats.js';
import { frameMask, partMask, type LabelFile } from '../../../src/labels/label-file.js';

const LABELS: LabelFile = {
  version: 1,
  frameCount: 120,
  fps: 30,
  segments: [
    { start: 3, end: 40, label: 'inappropriate', parts: ['left_arm'], annotator: 'kim', note: 'cheek' },
    { start: 70, end: 71, label: 'inappropriate', annotator: 'kim' },
  ],
};

describe('label formats', () => {
  it('detects the format by extension, else by content', () => {
    expect(detectLabelFormat('a.JSON', '')).toBe('json');
    expect(detectLabelFormat('a.eaf', '')).toBe('eaf');
    expect(detectLabelFormat('a.csv', '{')).toBe('csv');
    expect(detectLabelFormat('labels', '\ufeff  {"version":1}')).toBe('json');
    expect(detectLabelFormat('labels', '<?xml')).toBe('eaf');
    expect(detectLabelFormat('labels', 'frame,label')).toBe('csv');
  });

  it('writes each format and reads it back against the recording to the same masks', () => {
    for (const format of ['json', 'csv', 'eaf'] as const) {
      const text = writeLabels(LABELS, format);
      const r = readLabels(text, `x.${format}`, { frameCount: 120, fps: 30 });
      expect(r.format).toBe(format);
      expect([...frameMask(r.labels)]).toEqual([...frameMask(LABELS)]);
      expect([...partMask(r.labels)]).toEqual([...partMask(LABELS)]);
      expect(r.labels.segments[0]?.note).toBe('cheek');
    }
  });

  it('refuses labels made for another recording', () => {
    expect(() => readLabels(writeLabels(LABELS, 'json'), 'x.json', { frameCount: 121, fps: 30 })).toThrow(
      /x\.json, field "frameCount": the labels are for 120 frames but the recording has 121/,
    );
    expect(() => readLabels(writeLabels(LABELS, 'eaf'), 'x.eaf', { frameCount: 50, fps: 30 })).toThrow(
      /reach frame 71 but the recording has 50/,
    );
    expect(() => readLabels(writeLabels(LABELS, 'csv'), 'x.csv', { frameCount: 50, fps: 30 })).toThrow(
      /past the recording's 50 frames/,
    );
  });
});
