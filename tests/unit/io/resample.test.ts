import { describe, expect, it } from 'vitest';
import { JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { Random } from '../../../src/core/random.js';
import type { SourceFrames } from '../../../src/io/build-recording.js';
import { buildTimeline, sourceFrames } from '../../../src/io/build-recording.js';
import { WarningLog } from '../../../src/io/warnings.js';

const META = { format: 'test', bodiesSeen: ['0'], bodyChosen: '0' };
const P = JOINT_COUNT * 3;

/** Frames at the given times whose every coordinate moves linearly: value = 1 + 2 t + 0.01 i. */
function linear(times: number[], present?: number[]): SourceFrames {
  const s = sourceFrames(times.length);
  times.forEach((t, f) => {
    s.times[f] = t;
    s.present[f] = present ? present[f]! : 1;
    for (let i = 0; i < P; i++) s.positions[f * P + i] = 1 + 2 * (t - times[0]!) + 0.01 * i;
    s.confidence.fill(f % 2, f * JOINT_COUNT, (f + 1) * JOINT_COUNT);
  });
  return s;
}
const value = (rec: { positions: Float32Array }, f: number, i = 0): number => rec.positions[f * P + i]!;
// The timeline alone: these positions are not skeletons, so the joint definition would move them.
const build = (s: SourceFrames) => buildTimeline(s, META, new WarningLog('t'));

describe('30 fps timeline', () => {
  it('keeps frames on the 30 fps grid as they are (jitter under 2 ms), from any clock origin', () => {
    const rnd = new Random(1);
    const times = Array.from({ length: 90 }, (_, k) => 5000 + k / 30 + rnd.uniform(-0.0015, 0.0015));
    const s = linear(times);
    const rec = build(s);
    expect(rec.frameCount).toBe(90);
    expect(rec.info).toMatchObject({ resampled: false, sourceFps: 30, warnings: [] });
    expect(rec.positions).toEqual(s.positions);
    expect(rec.timestamps[0]).toBe(0);
    expect(rec.timestamps[89]).toBeCloseTo(89 / 30, 12);
  });

  it('fills frames the sensor dropped, up to 0.1 s, and leaves longer gaps as no body for scoring to bridge', () => {
    const slots = [0, 1, 2, 4, 5, 20, 21];
    const rec = build(linear(slots.map((k) => k / 30)));
    expect(rec.frameCount).toBe(22);
    expect(rec.info.resampled).toBe(true);
    expect(rec.present[3]).toBe(1);
    expect(value(rec, 3)).toBeCloseTo(1 + 2 * (3 / 30), 5);
    expect(Array.from(rec.present.subarray(6, 20)).every((p) => p === 0)).toBe(true);
    expect(rec.info.warnings).toEqual([
      '1 frame dropped by the sensor filled by interpolating positions',
      '14 frames missing from the timestamps (gaps over 0.1 s or next to no body) left as no body (up to 1 s between two bodies, scoring bridges them as placed joints)',
    ]);
  });

  it('counts as measured only frames between measured ones 0.1 s apart at most: a longer dropout is not read as measured', () => {
    // Two frames dropped (0.1 s between the frames either side): blended, measured. Four dropped (0.167 s):
    // nothing measured them, so they stay no body here and the gap bridge places them when scored.
    const rec = build(linear([0, 1, 2, 5, 6, 11, 12].map((k) => k / 30)));
    expect(Array.from(rec.present)).toEqual([1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 1, 1]);
    expect(value(rec, 4)).toBeCloseTo(1 + 2 * (4 / 30), 5);
  });

  it('does not bring back a frame the source marked as no body', () => {
    const rec = build(
      linear(
        [0, 1, 2, 3].map((k) => k / 30),
        [1, 0, 1, 1],
      ),
    );
    expect(Array.from(rec.present)).toEqual([1, 0, 1, 1]);
    expect(rec.info.resampled).toBe(false);
  });

  it('resamples 60 fps, 15 fps and irregular clocks by linear interpolation', () => {
    for (const [times, fps] of [
      [Array.from({ length: 121 }, (_, k) => k / 60), 60],
      [Array.from({ length: 31 }, (_, k) => k / 15), 15],
      [Array.from({ length: 25 }, (_, k) => k * 0.04), 25],
    ] as const) {
      const rec = build(linear([...times]));
      const last = times[times.length - 1]!;
      expect(rec.frameCount).toBe(Math.floor(last * 30 + 1e-6) + 1);
      expect(rec.info).toMatchObject({ resampled: true, sourceFps: fps });
      expect(rec.info.warnings[0]).toBe(`resampled from ${fps} fps to 30 fps by linear interpolation of positions`);
      // A linear motion is reproduced exactly at every output time.
      for (let f = 0; f < rec.frameCount; f++) expect(value(rec, f, 7)).toBeCloseTo(1 + (2 * f) / 30 + 0.07, 5);
    }
    const rnd = new Random(2);
    let t = 0;
    const irregular = Array.from({ length: 60 }, () => (t += rnd.uniform(0.02, 0.045)));
    const rec = build(linear(irregular));
    expect(rec.info.warnings[0]).toMatch(/\(irregular timestamps\) to 30 fps/);
    for (let f = 0; f < rec.frameCount; f++) expect(value(rec, f)).toBeCloseTo(1 + (2 * f) / 30, 5);
    // Confidence is interpolated too (it alternates 0, 1 in the source).
    expect(Array.from(rec.confidence).some((c) => c > 0 && c < 1)).toBe(true);
  });

  it('does not interpolate across a dropout when resampling, only between the source’s own frames', () => {
    const rec = build(linear([0, 0.04, 0.08, 0.5, 0.54]));
    expect(rec.info.resampled).toBe(true);
    const absent = Array.from(rec.present)
      .map((p, f) => (p ? -1 : f))
      .filter((f) => f >= 0);
    // Output frames more than half a frame from a source frame inside the gap (0.08 s .. 0.5 s).
    expect(absent).toEqual([3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]);
    expect(rec.info.warnings.join()).toMatch(
      /in gaps longer than 0.1 s left as no body \(up to 1 s between two bodies/,
    );
    // An 8 fps source is interpolated between its own frames (125 ms apart), not left as gaps.
    const slow = build(linear(Array.from({ length: 17 }, (_, k) => k / 8)));
    expect(slow.info.sourceFps).toBe(8);
    expect(Array.from(slow.present).every((p) => p === 1)).toBe(true);
  });

  it('places frames without a timestamp between their neighbours and drops frames that go back in time', () => {
    const s = linear(
      [0, 1, 2, 3, 4, 5].map((k) => k / 30),
      [1, 0, 1, 1, 1, 1],
    );
    s.times[1] = NaN;
    s.times[4] = 2 / 30;
    const log = new WarningLog('t');
    const rec = buildTimeline(s, META, log);
    expect(rec.frameCount).toBe(6);
    expect(Array.from(rec.present)).toEqual([1, 0, 1, 1, 1, 1]);
    expect(rec.info.warnings).toContain('1 frame without a usable timestamp placed in time between their neighbours');
    expect(rec.info.warnings).toContain("1 frame with a timestamp not after the previous frame's dropped");
  });

  it('fails when no frame has a body', () => {
    const log = new WarningLog('none.json');
    log.badFrame({ frame: 0, field: 'bodies', message: 'bodies must be an array' });
    expect(() => buildTimeline(linear([0, 1 / 30], [0, 0]), META, log)).toThrow(
      'none.json, frame 0, field "bodies": no body in any frame (first problem: bodies must be an array)',
    );
  });
});
