/*
 * The one joint definition (src/core/skeleton/joint-definition.ts) and the measured-evidence mask
 * (src/pipeline/measured-evidence.ts): the trunk points every source gets, and scores read only from
 * measured joints.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { encodePose } from '../../../../src/core/features/pose-features.js';
import {
  applyJointDefinition,
  DEFINED_JOINTS,
  isMeasured,
  measuredSlots,
  NECK_PER_TRUNK,
  PLACED_CONFIDENCE,
  SPINE_MID_AT,
} from '../../../../src/core/skeleton/joint-definition.js';
import { FEATURE_SIZE, J, JOINT_COUNT, PART_NAMES } from '../../../../src/core/skeleton/joints.js';
import { placeCollapsedJoints } from '../../../../src/io/place-missing-joints.js';
import { readRecording } from '../../../../src/io/read-recording.js';
import { MeasuredEvidence, evidenceOf } from '../../../../src/pipeline/measured-evidence.js';
import {
  CONTACT_CHANNELS,
  type ContactKind,
  contactChannels,
  LEGS_CROSSED_AT,
  LEGS_CROSSED_WIDTH,
} from '../../../../src/core/features/contact-channels.js';

const GES01 = readFileSync(
  new URL('../../../../public/samples/labanotation/Ges01_wavehand.csv', import.meta.url),
  'utf8',
);
const v = (p: ArrayLike<number>, j: number): number[] => [p[j * 3]!, p[j * 3 + 1]!, p[j * 3 + 2]!];
const dist = (a: number[], b: number[]): number => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);

describe('joint definition', () => {
  it('is what every reader leaves: SpineMid and Neck on the trunk line, SpineShoulder above the shoulders', async () => {
    const rec = await readRecording({ name: 'Ges01_wavehand.csv', data: GES01 });
    let checked = 0;
    for (let f = 0; f < rec.frameCount; f++) {
      if (!rec.present[f]) continue;
      const p = rec.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE);
      const base = v(p, J.SpineBase);
      const ss = v(p, J.SpineShoulder);
      const along = (t: number): number[] => base.map((b, k) => b + t * (ss[k]! - b));
      expect(dist(v(p, J.SpineMid), along(SPINE_MID_AT))).toBeLessThan(1e-6);
      expect(dist(v(p, J.Neck), along(1 + NECK_PER_TRUNK))).toBeLessThan(1e-6);
      // Idempotent: the definition applied again moves nothing.
      const again = Float64Array.from(p);
      applyJointDefinition(again);
      for (let i = 0; i < FEATURE_SIZE; i++) expect(Math.abs(again[i]! - p[i]!)).toBeLessThan(1e-6);
      checked++;
    }
    expect(checked).toBeGreaterThan(100);
  });

  it('puts a head tilt in the Head slot and none in the Neck slot, whatever the source says about the neck', () => {
    const pos = new Float64Array(FEATURE_SIZE);
    const put = (j: number, x: number, y: number, z: number): void => {
      pos.set([x, y, z], j * 3);
    };
    put(J.SpineBase, 0, 1, 0);
    put(J.HipLeft, 0.08, 0.95, 0);
    put(J.HipRight, -0.08, 0.95, 0);
    put(J.ShoulderLeft, 0.18, 1.45, 0);
    put(J.ShoulderRight, -0.18, 1.45, 0);
    // A webcam-like neck: half way to a head tilted 20 degrees to the performer's left.
    const tilt = (20 * Math.PI) / 180;
    put(J.Head, 0.2 * Math.sin(tilt), 1.48 + 0.2 * Math.cos(tilt), 0);
    put(J.Neck, 0.1 * Math.sin(tilt), 1.48 + 0.1 * Math.cos(tilt), 0);
    put(J.SpineMid, 0.02, 1.25, -0.03); // a lumbar point off the line, as Kinect v1's "Spine"
    put(J.SpineShoulder, 0, 1.4, 0.02); // Azure's SPINE_CHEST, below the base of the neck
    const conf = new Float64Array(JOINT_COUNT).fill(1);
    conf[J.ShoulderRight] = 0.5;
    conf[J.HipLeft] = 0.2; // with the right hip at 1: SpineBase 0.6
    applyJointDefinition(pos, conf);
    const f = new Float64Array(FEATURE_SIZE);
    encodePose(pos, f);
    const angle = (j: number): number => Math.hypot(f[j * 3]!, f[j * 3 + 1]!, f[j * 3 + 2]!);
    expect(angle(J.Neck)).toBeLessThan(1e-6);
    expect(angle(J.SpineShoulder)).toBeLessThan(1e-6);
    expect(angle(J.Head)).toBeGreaterThan(tilt * 0.8);
    // The placed points are as certain as the hips' mean (SpineBase) and the shoulders' mean: min(0.6, 0.75).
    for (const j of DEFINED_JOINTS) expect(conf[j]).toBeCloseTo(0.6, 6);
    const c2 = new Float64Array(JOINT_COUNT).fill(1);
    c2[J.ShoulderLeft] = 0.5;
    applyJointDefinition(pos, c2);
    expect(c2[J.SpineBase]).toBe(1);
    for (const j of [J.SpineShoulder, J.SpineMid, J.Neck]) expect(c2[j]).toBe(0.75);
  });

  it('counts a bone as measured only when both its joints are', () => {
    const conf = new Float64Array(JOINT_COUNT).fill(1);
    conf[J.AnkleLeft] = 0.5;
    const out = measuredSlots(conf, new Uint8Array(JOINT_COUNT));
    expect(out[J.AnkleLeft]).toBe(0); // Knee -> Ankle
    expect(out[J.FootLeft]).toBe(0); // Ankle -> Foot
    expect(out[J.KneeLeft]).toBe(1);
    expect(isMeasured(0.75)).toBe(true);
    expect(isMeasured(0.5)).toBe(false);
  });
});

describe('measured evidence', () => {
  const kinds: (ContactKind | null)[] = new Array(JOINT_COUNT).fill(null);
  kinds[J.HandTipLeft] = kinds[J.HandTipRight] = 'face';
  kinds[J.ThumbLeft] = kinds[J.ThumbRight] = 'rest';
  kinds[J.FootLeft] = kinds[J.FootRight] = 'legs';

  it('reads each score from the joints it is made of', () => {
    expect(evidenceOf(J.AnkleLeft, null)).toEqual([J.AnkleLeft, J.KneeLeft]);
    expect(evidenceOf(J.SpineBase, null)).toEqual([J.SpineBase, J.HipLeft, J.HipRight]);
    expect(evidenceOf(J.HandTipRight, 'face')).toEqual([J.WristRight]);
    expect(evidenceOf(J.ThumbLeft, 'rest')).toEqual([J.WristLeft, J.HandLeft]);
    expect(evidenceOf(J.FootRight, 'legs')).toEqual([J.HipLeft, J.HipRight, J.AnkleLeft, J.AnkleRight]);
  });

  it('drops a score while its joints are inferred and for the frames its average still sees them', () => {
    const e = new MeasuredEvidence(kinds, 10, 5);
    e.reset();
    const tracked = new Float64Array(JOINT_COUNT).fill(1);
    for (let f = 0; f < 12; f++) e.push(tracked);
    expect(e.usable[J.AnkleLeft]).toBe(1);
    const inferred = Float64Array.from(tracked);
    inferred[J.AnkleLeft] = 0.5;
    inferred[J.Head] = 0.5; // a hand over the face: Kinect infers the head
    e.push(inferred);
    expect(e.usable[J.AnkleLeft]).toBe(0);
    expect(e.usable[J.FootLeft]).toBe(0); // the legs contact reads both ankles
    expect(e.usable[J.FootRight]).toBe(0);
    expect(e.usable[J.KneeLeft]).toBe(1);
    expect(e.usable[J.HandTipLeft]).toBe(1); // the face contact does not need the head
    const scores = new Float32Array(JOINT_COUNT).fill(7);
    e.mask(scores);
    expect(scores[J.AnkleLeft]).toBe(0);
    expect(scores[J.KneeLeft]).toBe(7);
    // Back to tracked: usable again only once the 10 frames the score averages are all measured.
    for (let f = 0; f < 9; f++) e.push(tracked);
    expect(e.usable[J.AnkleLeft]).toBe(0);
    e.push(tracked);
    expect(e.usable[J.AnkleLeft]).toBe(1);
    expect(e.untracked.every((u) => u === 0)).toBe(true);
  });

  it('lets a guessed knee stand: moved 15 cm any way, it barely moves the crossing the legs score reads', async () => {
    // The legs contact reads the ankles' sideways places, decoded on the canonical skeleton: a knee out of
    // place turns the thigh and the shin about equally the opposite ways, so the ankle hardly moves. An
    // ankle moved as far moves the crossing seven times as much: that is why the ankles must be measured.
    const rec = await readRecording({ name: 'Ges01_wavehand.csv', data: GES01 });
    const standing = Float64Array.from(rec.positions.subarray(40 * FEATURE_SIZE, 41 * FEATURE_SIZE));
    const crossing = (p: Float64Array): number => {
      const features = new Float64Array(FEATURE_SIZE);
      encodePose(p, features);
      const ch = new Float64Array(CONTACT_CHANNELS);
      contactChannels(features, 0, ch, 0);
      const y = ch[4]!;
      return LEGS_CROSSED_AT + LEGS_CROSSED_WIDTH * Math.log(y / (1 - y)); // hip widths past each other
    };
    // The same person with the right shin over the left: the right ankle 0.45 hip widths past the left one.
    const crossed = Float64Array.from(standing);
    const hl = v(standing, J.HipLeft);
    const hr = v(standing, J.HipRight);
    const side = [hl[0]! - hr[0]!, 0, hl[2]! - hr[2]!];
    const w = Math.hypot(side[0]!, side[2]!);
    const hipWidth = dist(hl, hr);
    const al = v(standing, J.AnkleLeft);
    const ar = v(standing, J.AnkleRight);
    for (const j of [J.AnkleRight, J.FootRight])
      for (const a of [0, 2]) crossed[j * 3 + a]! += al[a]! + (side[a]! / w) * 0.45 * hipWidth - ar[a]!;
    const c0 = { standing: crossing(standing), crossed: crossing(crossed) };
    expect(c0.standing).toBeLessThan(-0.5);
    expect(c0.crossed).toBeGreaterThan(0.3);
    const moved = (p: Float64Array, j: number, dir: number[]): Float64Array => {
      const m = Float64Array.from(p);
      for (let a = 0; a < 3; a++) m[j * 3 + a]! += dir[a]! * 0.15;
      return m;
    };
    const dirs = [
      [1, 0, 0],
      [-1, 0, 0],
      [0, 1, 0],
      [0, -1, 0],
      [0, 0, 1],
      [0, 0, -1],
    ];
    for (const dir of dirs) {
      expect(Math.abs(crossing(moved(standing, J.KneeLeft, dir)) - c0.standing)).toBeLessThan(0.2);
      expect(Math.abs(crossing(moved(crossed, J.KneeLeft, dir)) - c0.crossed)).toBeLessThan(0.2);
      expect(crossing(moved(crossed, J.KneeLeft, dir))).toBeGreaterThan(LEGS_CROSSED_AT); // still crossed
    }
    const sideways = [side[0]! / w, 0, side[2]! / w];
    expect(Math.abs(crossing(moved(crossed, J.AnkleLeft, sideways)) - c0.crossed)).toBeGreaterThan(0.9);
  });

  it('calls a part untracked when none of its scores is usable', () => {
    const e = new MeasuredEvidence(kinds, 1, 1);
    e.reset();
    const c = new Float64Array(JOINT_COUNT).fill(1);
    for (const j of [J.HipLeft, J.KneeLeft, J.AnkleLeft, J.FootLeft]) c[j] = 0.5;
    e.push(c);
    expect(PART_NAMES.filter((_, q) => e.untracked[q])).toEqual(['left_leg']);
  });
});

describe('collapsed extremities', () => {
  it('places a hand tip copied onto its hand (a converter filling a joint it lacks) and marks it placed', async () => {
    const rec = await readRecording({ name: 'Ges01_wavehand.csv', data: GES01 });
    const f = 40;
    const pos = rec.positions;
    const conf = rec.confidence;
    const at = (j: number): number[] => v(pos.subarray(f * FEATURE_SIZE), j);
    pos.set(at(J.HandLeft), (f * JOINT_COUNT + J.HandTipLeft) * 3);
    const before = at(J.HandRight);
    expect(placeCollapsedJoints(pos, conf, rec.present, rec.frameCount, PLACED_CONFIDENCE)).toBe(1);
    // The tip continues the wrist -> hand line by a hand tip's length, and is not measured any more.
    const hand = at(J.HandLeft);
    const wrist = at(J.WristLeft);
    const tip = at(J.HandTipLeft);
    const dir = hand.map((h, k) => h - wrist[k]!);
    const ext = tip.map((t, k) => t - hand[k]!);
    const cos = dir.reduce((s, d, k) => s + d * ext[k]!, 0) / (Math.hypot(...dir) * Math.hypot(...ext));
    expect(cos).toBeGreaterThan(0.999);
    expect(Math.hypot(...ext)).toBeGreaterThan(0.03);
    expect(conf[f * JOINT_COUNT + J.HandTipLeft]).toBe(PLACED_CONFIDENCE);
    expect(isMeasured(conf[f * JOINT_COUNT + J.HandTipLeft]!)).toBe(false);
    expect(at(J.HandRight)).toEqual(before); // nothing else moves
  });
});
