import { readdirSync, readFileSync } from 'node:fs';
import { DEFINED_JOINTS } from '../../../src/core/skeleton/joint-definition.js';
import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { J, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { collectText } from '../../../src/io/azure-json-writer.js';
import { readKinectReaderCsvText, writeKinectReaderCsv } from '../../../src/io/kinectreader-csv.js';

const SAMPLES = new URL('../../../public/samples/labanotation/', import.meta.url);
const FIXTURES = new URL('../../fixtures/', import.meta.url);
const REAL = readdirSync(SAMPLES).filter((f) => f.endsWith('.csv'));
const read = (name: string): string => readFileSync(new URL(name, SAMPLES), 'utf8');

describe('KinectReader CSV reader on the real Labanotation recordings', () => {
  it('finds all seven recordings', () => {
    expect(REAL.length).toBe(7);
  });

  for (const name of REAL) {
    it(`reads ${name}: every frame tracked, 30 fps over the file's own duration, a standing performer facing +Z`, () => {
      const text = read(name);
      const lines = text.split('\n').filter((l) => l.trim());
      const ticks = lines.map((l) => Number(l.split(',')[0]));
      const rec = readKinectReaderCsvText(text, name);
      expect(rec.info.format).toBe('kinectreader-csv');
      expect(rec.fps).toBe(30);
      const seconds = (ticks[ticks.length - 1]! - ticks[0]!) / 1e7;
      expect(Math.abs(rec.frameCount - (Math.round(seconds * 30) + 1))).toBeLessThanOrEqual(1);
      expect(rec.frameCount).toBeGreaterThanOrEqual(lines.length);
      expect(rec.present.every((p) => p === 1)).toBe(true);
      for (let f = 0; f < rec.frameCount; f++) {
        const p = (j: number, k: number): number => rec.positions[(f * JOINT_COUNT + j) * 3 + k]!;
        expect(p(J.Head, 1)).toBeGreaterThan(p(J.SpineBase, 1) + 0.4);
        expect(p(J.ShoulderLeft, 0)).toBeGreaterThan(p(J.ShoulderRight, 0));
        expect(p(J.SpineBase, 2)).toBeLessThan(-0.5); // in front of the sensor, which looks along -Z
      }
      for (const c of rec.confidence) expect(c >= 0 && c <= 1).toBe(true);
      if (!rec.info.resampled) expect(rec.info.warnings).toEqual([]);
    });
  }

  it('maps camera space to world as (-x, y, -z) and TrackingState 1 to confidence 0.5', () => {
    const text = read('KinectReader_sample_joints.csv');
    const rec = readKinectReaderCsvText(text);
    const first = text.split('\n')[0]!.split(',').map(Number);
    for (let j = 0; j < JOINT_COUNT; j++) {
      if (DEFINED_JOINTS.includes(j)) continue; // the trunk points follow the joint definition (joint-definition.test.ts)
      expect(rec.positions[j * 3]).toBeCloseTo(-first[1 + j * 4]!, 6);
      expect(rec.positions[j * 3 + 1]).toBeCloseTo(first[2 + j * 4]!, 6);
      expect(rec.positions[j * 3 + 2]).toBeCloseTo(-first[3 + j * 4]!, 6);
      expect(rec.confidence[j]).toBe(first[4 + j * 4]! / 2);
    }
    expect(Array.from(rec.confidence.subarray(0, JOINT_COUNT))).toContain(0.5);
  });

  it('reads CRLF line endings the same as LF', () => {
    const text = read('Ges02_balancinghands.csv');
    const a = readKinectReaderCsvText(text);
    const b = readKinectReaderCsvText(text.replace(/\n/g, '\r\n'));
    expect(b.positions).toEqual(a.positions);
  });
});

describe('KinectReader CSV bad input', () => {
  it('turns bad lines into no-body frames with line and field in the warning', () => {
    const rec = readKinectReaderCsvText(
      readFileSync(new URL('kinectreader-bad-lines.csv', FIXTURES), 'utf8'),
      'bad.csv',
    );
    expect(rec.frameCount).toBe(12);
    expect(Array.from(rec.present)).toEqual([1, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1]);
    const w = rec.info.warnings.join('\n');
    expect(w).toMatch(/line 3, frame 2, field "ElbowLeft\.Y": not a finite number: "nan"/);
    expect(w).toMatch(/line 5, frame 4: wrong joint count: 61 fields, expected 101/);
    expect(w).toMatch(/line 7, frame 6, field "ElbowRight\.TrackingState": tracking state must be 0, 1 or 2, got "3"/);
    expect(w).toMatch(/line 9, frame 8, field "Timestamp"/);
    expect(w).toMatch(/1 frame with every joint NotTracked: no body/);
  });

  it('fails when no line has a body', () => {
    const untracked = read('Ges01_wavehand.csv')
      .split('\n')
      .slice(0, 5)
      .map((l) =>
        l
          .split(',')
          .map((v, i) => (i > 0 && i % 4 === 0 ? '0' : v))
          .join(','),
      );
    expect(() => readKinectReaderCsvText(untracked.join('\n'), 'none.csv')).toThrow(DecorumError);
    expect(() => readKinectReaderCsvText(untracked.join('\n'), 'none.csv')).toThrow(
      /^none\.csv: no body in any frame$/,
    );
    expect(() => readKinectReaderCsvText('1,2,3\n4,5,6\n', 'short.csv')).toThrow(
      /^short\.csv, line 1, frame 0: no body in any frame \(first problem: wrong joint count: 3 fields/,
    );
  });
});

describe('KinectReader CSV writer', () => {
  it('round-trips positions within 10 um and keeps tracking states', () => {
    const rec = readKinectReaderCsvText(read('Ges03_drawlines.csv'));
    const out = collectText(writeKinectReaderCsv(rec));
    expect(out.split('\n')[0]!.split(',').length).toBe(102); // trailing comma, as the tool writes
    const back = readKinectReaderCsvText(out);
    expect(back.frameCount).toBe(rec.frameCount);
    for (let i = 0; i < rec.positions.length; i++)
      expect(Math.abs(back.positions[i]! - rec.positions[i]!)).toBeLessThan(1e-5);
    for (let i = 0; i < rec.confidence.length; i++) {
      if (DEFINED_JOINTS.includes(i % JOINT_COUNT)) continue; // recomputed from the shoulders on reading
      const c = rec.confidence[i]!;
      expect(back.confidence[i]).toBe(c >= 0.75 ? 1 : c >= 0.25 ? 0.5 : 0);
    }
  });

  it('leaves frames without a body out, and they come back as no body', () => {
    const rec = readKinectReaderCsvText(read('Ges01_wavehand.csv'));
    rec.present.fill(0, 20, 40);
    const out = collectText(writeKinectReaderCsv(rec));
    expect(out.trim().split('\n').length).toBe(rec.frameCount - 20);
    const back = readKinectReaderCsvText(out);
    expect(Array.from(back.present.subarray(18, 42))).toEqual([1, 1, ...new Array(20).fill(0), 1, 1]);
  });
});
