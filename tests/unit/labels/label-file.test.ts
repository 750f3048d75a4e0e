import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import {
  annotators,
  frameMask,
  maskRanges,
  parseLabelFile,
  partMask,
  serializeLabelFile,
  singlePartMask,
  type LabelFile,
} from '../../../src/labels/label-file.js';
import { PART_COUNT, PART_NAMES } from '../../../src/core/skeleton/joints.js';

const SAMPLE: LabelFile = {
  version: 1,
  frameCount: 10,
  fps: 30,
  segments: [
    { start: 6, end: 8, label: 'inappropriate', annotator: 'bo' },
    {
      start: 2,
      end: 5,
      label: 'inappropriate',
      parts: ['right_arm', 'head'],
      annotator: 'ann',
      note: 'nose, "scratch"',
    },
    { start: 4, end: 6, label: 'inappropriate', parts: ['left_leg'], annotator: 'ann' },
  ],
};

function errorOf(text: string): DecorumError {
  try {
    parseLabelFile(text, 'my.json');
  } catch (e) {
    expect(e).toBeInstanceOf(DecorumError);
    return e as DecorumError;
  }
  throw new Error('parsed without error: ' + text);
}

describe('label file', () => {
  it('serialises and parses back to the same labels, parts in PART_NAMES order, segments sorted', () => {
    const text = serializeLabelFile(SAMPLE);
    const back = parseLabelFile(text, 'x.json');
    expect(back.frameCount).toBe(10);
    expect(back.segments.map((s) => [s.start, s.end])).toEqual([
      [2, 5],
      [4, 6],
      [6, 8],
    ]);
    expect(back.segments[0]).toEqual({
      start: 2,
      end: 5,
      label: 'inappropriate',
      parts: ['head', 'right_arm'],
      annotator: 'ann',
      note: 'nose, "scratch"',
    });
    expect(serializeLabelFile(back)).toBe(text);
    // The documented example shape parses.
    const doc = parseLabelFile(
      '{"version":1,"frameCount":90,"fps":30,"segments":[{"start":10,"end":40,"label":"inappropriate","parts":["right_arm"],"annotator":"kim","note":"nose"}]}',
    );
    expect(frameMask(doc).reduce((a, b) => a + b, 0)).toBe(30);
  });

  it('builds frame masks on [start, end) and part masks where no parts means the whole body', () => {
    expect([...frameMask(SAMPLE)]).toEqual([0, 0, 1, 1, 1, 1, 1, 1, 0, 0]);
    expect([...frameMask(SAMPLE, { annotator: 'ann' })]).toEqual([0, 0, 1, 1, 1, 1, 0, 0, 0, 0]);
    const parts = partMask(SAMPLE);
    const at = (f: number) => PART_NAMES.filter((_, p) => parts[f * PART_COUNT + p]);
    expect(at(1)).toEqual([]);
    expect(at(2)).toEqual(['head', 'right_arm']);
    expect(at(4)).toEqual(['head', 'right_arm', 'left_leg']);
    expect(at(5)).toEqual(['left_leg']);
    expect(at(6)).toEqual([...PART_NAMES]);
    expect([...singlePartMask(parts, PART_NAMES.indexOf('left_leg'))]).toEqual([0, 0, 0, 0, 1, 1, 1, 1, 0, 0]);
    // The frame mask is the OR of the part masks.
    const fm = frameMask(SAMPLE);
    for (let f = 0; f < 10; f++) expect(fm[f]).toBe(parts.subarray(f * 6, f * 6 + 6).some((v) => v === 1) ? 1 : 0);
    expect(annotators(SAMPLE)).toEqual(['ann', 'bo']);
    expect(maskRanges(fm)).toEqual([{ start: 2, end: 8 }]);
    expect(maskRanges([1, 0, 1, 1])).toEqual([
      { start: 0, end: 1 },
      { start: 2, end: 4 },
    ]);
  });

  it('rejects malformed files naming the file and the field', () => {
    const ok = { version: 1, frameCount: 10, fps: 30, segments: [{ start: 1, end: 3, label: 'inappropriate' }] };
    // The cases write wrong types into the file on purpose, so the file is untyped here.
    // biome-ignore lint/suspicious/noExplicitAny: a malformed file has no type to give it
    const variant = (patch: (o: any) => void) => {
      // biome-ignore lint/suspicious/noExplicitAny: as above
      const o = structuredClone(ok) as any;
      patch(o);
      return JSON.stringify(o);
    };
    const cases: [string, RegExp][] = [
      ['{"version":1,', /^my\.json: not valid JSON/],
      ['[1,2]', /^my\.json: a label file is a JSON object/],
      [variant((o) => (o.version = 2)), /field "version": must be 1, got 2/],
      [variant((o) => (o.frameCount = -1)), /field "frameCount"/],
      [variant((o) => (o.frameCount = 1.5)), /field "frameCount"/],
      [variant((o) => (o.fps = 0)), /field "fps"/],
      [variant((o) => (o.segments = {})), /field "segments": must be an array/],
      [variant((o) => (o.segments[0].start = '1')), /field "segments\[0\]\.start"/],
      [variant((o) => (o.segments[0].end = 1)), /field "segments\[0\]\.end".*\(1, 10\]/],
      [variant((o) => (o.segments[0].end = 11)), /field "segments\[0\]\.end"/],
      [
        variant((o) => (o.segments[0].label = 'rude')),
        /field "segments\[0\]\.label": must be one of inappropriate, got "rude"/,
      ],
      [variant((o) => (o.segments[0].parts = ['tail'])), /field "segments\[0\]\.parts\[0\]": must be one of head/],
      [variant((o) => (o.segments[0].parts = ['head', 'head'])), /segments\[0\]\.parts\[1\].*twice/],
      [variant((o) => (o.segments[0].parts = 'head')), /field "segments\[0\]\.parts": must be an array/],
      [variant((o) => (o.segments[0].annotator = 7)), /field "segments\[0\]\.annotator"/],
      [variant((o) => (o.segments[0].note = 'x'.repeat(10_001))), /field "segments\[0\]\.note"/],
      [variant((o) => (o.segments[0].prts = ['head'])), /field "segments\[0\]\.prts": unknown field/],
      [variant((o) => (o.frames = 3)), /field "frames": unknown field/],
      [variant((o) => (o.frameCount = 1e9)), /field "frameCount"/],
      [variant((o) => (o.segments[0] = null)), /field "segments\[0\]": must be an object/],
    ];
    for (const [text, re] of cases) expect(errorOf(text).message).toMatch(re);
    expect(errorOf(variant((o) => (o.version = 2))).where).toEqual({ file: 'my.json', field: 'version' });
  });
});
