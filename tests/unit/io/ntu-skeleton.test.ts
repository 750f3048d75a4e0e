import { readFileSync } from 'node:fs';
import { DEFINED_JOINTS } from '../../../src/core/skeleton/joint-definition.js';
import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { J, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { readNtuSkeletonText } from '../../../src/io/ntu-skeleton.js';

const FIXTURES = new URL('../../fixtures/', import.meta.url);
const LF = readFileSync(new URL('ntu-S001C001P001R001A010.skeleton', FIXTURES), 'utf8');
const CRLF = readFileSync(new URL('ntu-crlf.skeleton', FIXTURES), 'utf8');
const MAIN = '72057594037931101';
const NOISE = '72057594037931358';

// Fixture layout (line numbers, 1-based): 1 frameCount; frame 0: 2 bodyCount, 3 body, 4 jointCount,
// 5-29 joints; frame 1: 30 bodyCount (0); frame 2: 31 bodyCount (2), 32 body, 33 jointCount, 34-58 joints.
const lines = LF.split('\n');
const edit = (line: number, f: (l: string) => string): string =>
  lines.map((l, i) => (i === line - 1 ? f(l) : l)).join('\n');

function error(fn: () => unknown): DecorumError {
  try {
    fn();
  } catch (e) {
    if (e instanceof DecorumError) return e;
    throw e;
  }
  throw new Error('expected a DecorumError');
}

describe('NTU RGB+D .skeleton reader', () => {
  it('reads the hand-written fixture: 0-body frames, 64-bit ids as strings, camera -> world', () => {
    expect(CRLF).toContain('\r\n');
    for (const text of [LF, CRLF]) {
      const rec = readNtuSkeletonText(text, 'S001C001P001R001A010.skeleton');
      expect(rec.frameCount).toBe(5);
      expect(Array.from(rec.present)).toEqual([1, 0, 1, 1, 1]);
      expect(rec.info).toMatchObject({
        format: 'ntu-skeleton',
        bodiesSeen: [MAIN, NOISE],
        bodyChosen: MAIN,
        resampled: false,
        sourceFps: 30,
      });
      for (let j = 0; j < JOINT_COUNT; j++) {
        // The trunk points follow the one joint definition instead (joint-definition.test.ts).
        if (DEFINED_JOINTS.includes(j)) continue;
        const [x, y, z] = lines[4 + j]!.split(' ').map(Number);
        expect(rec.positions[j * 3]).toBeCloseTo(-x!, 6);
        expect(rec.positions[j * 3 + 1]).toBeCloseTo(y!, 6);
        expect(rec.positions[j * 3 + 2]).toBeCloseTo(-z!, 6);
      }
      expect(rec.positions[J.ShoulderLeft * 3]!).toBeGreaterThan(rec.positions[J.ShoulderRight * 3]!);
    }
  });

  it('keeps the body whose joints vary most, not the noise skeleton', () => {
    const rec = readNtuSkeletonText(LF);
    expect(rec.info.warnings.join()).toMatch(/2 bodies seen/);
    // Frame 2 holds both; the main body's SpineBase is at x = 0.05 in camera space, the noise one 1.25.
    expect(rec.positions[(2 * JOINT_COUNT + J.SpineBase) * 3]).toBeCloseTo(-0.05, 6);
  });

  it('maps joint trackingState to confidence', () => {
    const rec = readNtuSkeletonText(LF);
    const c = (f: number, j: number): number => rec.confidence[f * JOINT_COUNT + j]!;
    expect(c(2, J.HandLeft)).toBe(0.5);
    expect(c(2, J.HandTipLeft)).toBe(0);
    expect(c(2, J.Head)).toBe(1);
  });

  it('drops a malformed body from its frame with line and field', () => {
    const cases: [string, RegExp][] = [
      [
        edit(6, (l) => l.replace(/^\S+/, 'nan')),
        /line 6, frame 0, field "SpineMid\.x": body 72057594037931101: not a finite number: "nan"/,
      ],
      [
        edit(7, (l) => l.split(' ').slice(0, 11).join(' ')),
        /line 7, frame 0, field "Neck": body 72057594037931101: joint Neck has 11 values, expected 12/,
      ],
      [edit(8, (l) => l.replace(/ 2$/, ' 7')), /line 8, frame 0, field "Head\.trackingState": .*got "7"/],
      [
        edit(3, (l) => l + ' 9'),
        /line 3, frame 0, field "body": body 72057594037931101: the body line has 11 values, expected 10/,
      ],
    ];
    for (const [text, message] of cases) {
      const rec = readNtuSkeletonText(text, 'bad.skeleton');
      expect(Array.from(rec.present)).toEqual([0, 0, 1, 1, 1]);
      expect(rec.info.warnings.join('\n')).toMatch(message);
    }
    // A body with 24 joints: its 24 lines are skipped and the file goes on.
    const short = lines.slice(0, 3).concat(['24'], lines.slice(4, 28), lines.slice(29)).join('\n');
    const rec = readNtuSkeletonText(short);
    expect(Array.from(rec.present)).toEqual([0, 0, 1, 1, 1]);
    expect(rec.info.warnings.join()).toMatch(
      /frame 0, field "jointCount": body 72057594037931101: wrong joint count: 24, expected 25/,
    );
  });

  it('fails on truncated files, broken counts and files without a body', () => {
    const cut = error(() => readNtuSkeletonText(lines.slice(0, 45).join('\n'), 'cut.skeleton'));
    expect(cut.message).toMatch(
      /^cut\.skeleton, line 45, frame 2: truncated: the header says 5 frames and the file ends in frame 2/,
    );
    expect(error(() => readNtuSkeletonText(lines.slice(0, 30).join('\n'), 'cut.skeleton')).where.frame).toBe(2);

    const count = error(() =>
      readNtuSkeletonText(
        edit(31, () => 'two'),
        'x.skeleton',
      ),
    );
    expect(count.message).toBe(
      'x.skeleton, line 31, frame 2, field "bodyCount": bodyCount must be a whole number, got "two"',
    );

    expect(error(() => readNtuSkeletonText('3\n0\n0\n0\n', 'none.skeleton')).message).toBe(
      'none.skeleton: no body in any frame',
    );
    expect(error(() => readNtuSkeletonText('', 'e.skeleton')).message).toMatch(/empty \.skeleton file/);
    expect(error(() => readNtuSkeletonText('0\n', 'z.skeleton')).message).toMatch(/0 frames/);
  });

  it('notes lines after the last frame', () => {
    const rec = readNtuSkeletonText(LF + '1\n');
    expect(rec.info.warnings).toContain('1 line after the last frame ignored');
  });
});
