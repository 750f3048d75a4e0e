import { readFileSync, readdirSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { Recording } from '../../../src/core/recording/recording.js';
import { J, JOINT_COUNT, JOINT_PART, PART_JOINTS } from '../../../src/core/skeleton/joints.js';
import { readKinectReaderCsvText } from '../../../src/io/kinectreader-csv.js';
import { BaselineScorer } from '../../../src/pipeline/baseline.js';
import { guidingRecording, injectElbowFlip, injectJump, noseScratchRecording } from './pipeline-fixtures.js';

/** Baseline scores of every frame (frames without a body restart the motion rules, as in the pipeline). */
function scoreAll(rec: Recording): { scores: Float64Array[]; scorer: BaselineScorer; rules: string[][] } {
  const b = new BaselineScorer(rec.fps);
  const scores: Float64Array[] = [];
  const rules: string[][] = [];
  for (let i = 0; i < rec.frameCount; i++) {
    const out = new Float64Array(JOINT_COUNT);
    if (rec.present[i]) {
      b.score(rec.positions.subarray(i * 75, (i + 1) * 75), rec.confidence.subarray(i * 25, (i + 1) * 25), out);
      rules.push(Array.from({ length: JOINT_COUNT }, (_, j) => b.ruleOf(j)));
    } else {
      b.resetMotion();
      rules.push([]);
    }
    scores.push(out);
  }
  return { scores, scorer: b, rules };
}

const maxOver = (s: Float64Array, joints: readonly number[]): number => Math.max(...joints.map((j) => s[j]!));
const RIGHT_ARM = PART_JOINTS.right_arm;

describe('baseline (structure and motion rules)', () => {
  it('leaves a well-tracked nose scratch alone, on every joint of every frame', () => {
    const { rec } = noseScratchRecording(240);
    const { scores } = scoreAll(rec);
    const worst = Math.max(...scores.map((s) => Math.max(...s)));
    expect(worst).toBeLessThan(1);
  });

  it('flags an elbow flipped against its hinge for as long as it lasts', () => {
    const rec = guidingRecording(150);
    const clean = scoreAll(rec).scores;
    expect(Math.max(...clean.map((s) => Math.max(...s)))).toBeLessThan(1);
    injectElbowFlip(rec, 60, 90);
    const { scores, rules } = scoreAll(rec);
    for (let i = 60; i < 90; i++) expect(scores[i]![J.ElbowRight]!, `frame ${i}`).toBeGreaterThanOrEqual(1);
    // The jump in is motion; what holds the flag while the flip lasts is the hinge rule.
    for (let i = 62; i < 90; i++) expect(rules[i]![J.ElbowRight], `frame ${i}`).toBe('hinge');
    // Elsewhere the arm is fine again (the motion rules may fire on the two frames after the flip ends).
    for (let i = 0; i < 60; i++) expect(maxOver(scores[i]!, RIGHT_ARM), `frame ${i}`).toBeLessThan(1);
    for (let i = 93; i < 150; i++) expect(maxOver(scores[i]!, RIGHT_ARM), `frame ${i}`).toBeLessThan(1);
    // Other parts never.
    const others = Array.from({ length: JOINT_COUNT }, (_, j) => j).filter(
      (j) => JOINT_PART[j] !== JOINT_PART[J.ElbowRight],
    );
    for (const s of scores) expect(maxOver(s, others)).toBeLessThan(1);
  });

  it('flags a joint that jumps away and stays there', () => {
    const rec = guidingRecording(120);
    injectJump(rec, J.WristRight, 50, 56, [0.12, 0.25, 0.1]);
    const { scores, rules } = scoreAll(rec);
    for (let i = 50; i < 56; i++) {
      expect(scores[i]![J.WristRight]!, `frame ${i}`).toBeGreaterThanOrEqual(1);
      expect(rules[i]![J.HandRight]).toBe('boneLength');
    }
    for (let i = 0; i < 50; i++) expect(maxOver(scores[i]!, RIGHT_ARM)).toBeLessThan(1);
    for (let i = 60; i < 120; i++) expect(maxOver(scores[i]!, RIGHT_ARM)).toBeLessThan(1);
  });

  it('flags a whole hand subtree that teleports, by its motion alone', () => {
    const rec = guidingRecording(120);
    for (const j of [J.WristRight, J.HandRight, J.HandTipRight, J.ThumbRight])
      injectJump(rec, j, 50, 51, [0, 0.3, 0.15]);
    const { scores, rules } = scoreAll(rec);
    expect(scores[50]![J.WristRight]!).toBeGreaterThanOrEqual(1);
    expect(rules[50]![J.WristRight]).toMatch(/acceleration|velocity|boneLength/);
  });

  it('flags joints the sensor did not track, not those it inferred', () => {
    const rec = guidingRecording(40);
    rec.confidence[20 * 25 + J.KneeLeft] = 0;
    rec.confidence[21 * 25 + J.KneeLeft] = 0.5;
    const { scores, rules } = scoreAll(rec);
    expect(scores[20]![J.KneeLeft]!).toBeGreaterThanOrEqual(1);
    expect(rules[20]![J.KneeLeft]).toBe('confidence');
    expect(scores[21]![J.KneeLeft]!).toBeLessThan(1);
  });

  it('flags a knee bent forward (hyperextension) but not a knee bent normally', () => {
    const base = guidingRecording(2);
    const pos = base.positions;
    const knee = J.KneeLeft * 3;
    const ankle = J.AnkleLeft * 3;
    const foot = J.FootLeft * 3;
    const frame = (dz: number): Float32Array => {
      const p = pos.slice(0, 75);
      // Move ankle and foot forward (dz > 0: hyperextended) or back (dz < 0: normal flexion).
      const L = Math.hypot(p[ankle]! - p[knee]!, p[ankle + 1]! - p[knee + 1]!, p[ankle + 2]! - p[knee + 2]!);
      const a = Math.asin(Math.min(0.99, Math.abs(dz) / L)) * Math.sign(dz);
      p[ankle + 2] = p[knee + 2]! + L * Math.sin(a);
      p[ankle + 1] = p[knee + 1]! - L * Math.cos(a);
      p[foot + 1] = p[ankle + 1]! - 0.04;
      p[foot + 2] = p[ankle + 2]! + 0.12;
      return p;
    };
    const score = (p: Float32Array): number => {
      const b = new BaselineScorer();
      const out = new Float64Array(JOINT_COUNT);
      b.score(p, null, out);
      return out[J.KneeLeft]!;
    };
    expect(score(frame(0.25))).toBeGreaterThanOrEqual(1); // ~38 degrees forward
    expect(score(frame(-0.3))).toBeLessThan(1); // ~48 degrees of normal flexion
  });

  it('keeps the running bone-length median of the performer', () => {
    const rec = guidingRecording(31);
    const { scorer } = scoreAll(rec);
    const p = rec.positions;
    const forearm = Math.hypot(
      p[J.WristRight * 3]! - p[J.ElbowRight * 3]!,
      p[J.WristRight * 3 + 1]! - p[J.ElbowRight * 3 + 1]!,
      p[J.WristRight * 3 + 2]! - p[J.ElbowRight * 3 + 2]!,
    );
    expect(Math.abs(scorer.medianBoneLength(J.WristRight) - forearm)).toBeLessThan(0.002);
  });

  it('rarely flags the real Kinect v2 gestures (appropriate and mostly well tracked)', () => {
    const dir = new URL('../../../public/samples/labanotation/', import.meta.url);
    const rows: string[] = [];
    let frames = 0;
    let flaggedFrames = 0;
    for (const f of readdirSync(dir).filter((n) => /^Ges\d.*\.csv$/.test(n))) {
      const rec = readKinectReaderCsvText(readFileSync(new URL(f, dir), 'utf8'), f);
      const { scores } = scoreAll(rec);
      const n = scores.filter((s, i) => rec.present[i] && Math.max(...s) >= 1).length;
      frames += rec.frameCount;
      flaggedFrames += n;
      rows.push(`${f}: ${n}/${rec.frameCount}`);
    }
    // Measured: 23 of 1,067 frames (2.2%), mostly a pointing forearm whose length the sensor gets wrong.
    expect(flaggedFrames / frames, rows.join(', ')).toBeLessThan(0.05);
  });
});
