import { describe, expect, it } from 'vitest';
import { FEATURE_SIZE, J, JOINT_COUNT, PART_COUNT } from '../../../src/core/skeleton/joints.js';
import {
  FLAG_BASELINE,
  FLAG_GUESS,
  FLAG_PROPOSED,
  ScoreTrack,
  type TrackChunk,
} from '../../../src/scoring/score-track.js';

function chunk(start: number, count: number, fill: (c: TrackChunk, k: number) => void): TrackChunk {
  const c: TrackChunk = {
    start,
    count,
    scores: new Float32Array(count * JOINT_COUNT),
    baselineScores: new Float32Array(count * JOINT_COUNT),
    present: new Uint8Array(count).fill(1),
    jointFlags: new Uint8Array(count * JOINT_COUNT),
    partFlags: new Uint8Array(count * PART_COUNT),
    untracked: new Uint8Array(count * PART_COUNT),
    segment: new Int16Array(count).fill(-1),
    tau: new Int32Array(count),
    idle: new Uint8Array(count),
    features: new Float32Array(count * FEATURE_SIZE),
    rootPos: new Float32Array(count * 3),
    heading: new Float32Array(count),
  };
  for (let k = 0; k < count; k++) fill(c, k);
  return c;
}

describe('ScoreTrack', () => {
  it('keeps chunks of the current job only, and knows stale from fresh', () => {
    const t = new ScoreTrack(10);
    t.currentJob = 1;
    expect(
      t.write(
        1,
        chunk(0, 5, () => {}),
      ),
    ).toBe(true);
    expect(t.has(4)).toBe(true);
    expect(t.has(5)).toBe(false);
    t.currentJob = 2;
    expect(
      t.write(
        1,
        chunk(5, 5, () => {}),
      ),
    ).toBe(false); // an older job's late chunk
    expect(t.has(5)).toBe(false);
    expect(t.isFresh(0)).toBe(false); // scored, but under the old settings
    expect(t.has(0)).toBe(true);
    expect(
      t.write(
        2,
        chunk(8, 5, () => {}),
      ),
    ).toBe(false); // out of range
    expect(
      t.write(
        2,
        chunk(0, 3, () => {}),
      ),
    ).toBe(true);
    expect(t.freshCount()).toBe(3);
    expect(t.scoredCount()).toBe(5);
  });

  it('gives back the untracked parts a chunk put in, frame by frame', () => {
    const t = new ScoreTrack(8);
    t.currentJob = 1;
    t.write(
      1,
      chunk(2, 4, (c, k) => {
        if (k === 1) c.untracked[k * PART_COUNT + 4] = 1; // frame 3: left leg
        if (k === 3) c.untracked.fill(1, k * PART_COUNT + 2, k * PART_COUNT + 4); // frame 5: both arms
      }),
    );
    expect(Array.from(t.untrackedAt(3))).toEqual([0, 0, 0, 0, 1, 0]);
    expect(Array.from(t.untrackedAt(5))).toEqual([0, 0, 1, 1, 0, 0]);
    expect(Array.from(t.untrackedAt(2))).toEqual([0, 0, 0, 0, 0, 0]);
    expect(Array.from(t.untrackedAt(4))).toEqual([0, 0, 0, 0, 0, 0]);
    expect(t.untrackedAt(7).length).toBe(PART_COUNT);
    // A newer job's chunk replaces them.
    t.currentJob = 2;
    t.write(
      2,
      chunk(3, 1, () => {}),
    );
    expect(Array.from(t.untrackedAt(3))).toEqual([0, 0, 0, 0, 0, 0]);
  });

  it('finds flagged runs with the methods that held them, and segment changes', () => {
    const t = new ScoreTrack(12);
    t.currentJob = 1;
    t.write(
      1,
      chunk(0, 12, (c, k) => {
        if (k >= 3 && k < 6) c.partFlags[k * PART_COUNT + 3] = FLAG_PROPOSED;
        if (k === 6) c.partFlags[k * PART_COUNT + 3] = FLAG_BASELINE;
        if (k >= 9) c.partFlags[k * PART_COUNT + 3] = FLAG_PROPOSED | FLAG_BASELINE;
        c.segment[k] = k >= 3 && k < 7 ? 4 : k >= 9 ? 2 : -1;
      }),
    );
    expect(t.flaggedRuns(3)).toEqual([
      { start: 3, end: 7, flags: FLAG_PROPOSED | FLAG_BASELINE },
      { start: 9, end: 12, flags: FLAG_PROPOSED | FLAG_BASELINE },
    ]);
    expect(t.flaggedRuns(0)).toEqual([]);
    // Held by the sensor's guess alone (the legs' guard) is a run of its own, beside a method's.
    const g = new ScoreTrack(8);
    g.currentJob = 1;
    g.write(
      1,
      chunk(0, 8, (c, k) => {
        if (k >= 1 && k < 3) c.partFlags[k * PART_COUNT + 4] = FLAG_GUESS;
        if (k >= 3 && k < 5) c.partFlags[k * PART_COUNT + 4] = FLAG_GUESS | FLAG_PROPOSED;
        if (k === 5) c.partFlags[k * PART_COUNT + 4] = FLAG_PROPOSED;
        if (k === 6) c.partFlags[k * PART_COUNT + 4] = FLAG_GUESS;
      }),
    );
    expect(g.flaggedRuns(4)).toEqual([
      { start: 1, end: 3, flags: FLAG_GUESS },
      { start: 3, end: 6, flags: FLAG_GUESS | FLAG_PROPOSED },
      { start: 6, end: 7, flags: FLAG_GUESS },
    ]);
    expect(t.segmentChanges()).toEqual([
      { frame: 3, segment: 4 },
      { frame: 7, segment: -1 },
      { frame: 9, segment: 2 },
    ]);
  });

  it('explains a joint by the method in use, and under both by the one nearer its threshold', () => {
    const t = new ScoreTrack(1);
    t.currentJob = 1;
    t.write(
      1,
      chunk(0, 1, (c) => {
        c.scores[J.HandRight] = 0.5;
        c.baselineScores[J.HandRight] = 0.9;
      }),
    );
    t.thresholds[J.HandRight] = 0.25;
    t.baselineThreshold = 1;
    t.method = 'proposed';
    expect(t.explain(0, J.HandRight)).toEqual({ method: 'proposed', score: 0.5, threshold: 0.25, ratio: 2 });
    t.method = 'baseline';
    expect(t.explain(0, J.HandRight).method).toBe('baseline');
    expect(t.ratio(0, J.HandRight)).toBeCloseTo(0.9, 6);
    t.method = 'both';
    expect(t.explain(0, J.HandRight).method).toBe('proposed');
    expect(t.ratio(0, J.HandRight)).toBe(2);
  });
});
