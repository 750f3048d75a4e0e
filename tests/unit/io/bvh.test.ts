import { readFileSync } from 'node:fs';
import {
  applyJointDefinition,
  NECK_PER_TRUNK,
  SHOULDER_DROP,
  SPINE_MID_AT,
} from '../../../src/core/skeleton/joint-definition.js';
import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { decodePose, encodePose } from '../../../src/core/features/pose-features.js';
import { fromRotationVector } from '../../../src/core/math/quat.js';
import type { Recording } from '../../../src/core/recording/recording.js';
import { emptyRecording } from '../../../src/core/recording/recording.js';
import { Random } from '../../../src/core/random.js';
import { FEATURE_SIZE, J, JOINT_COUNT, JOINT_NAMES } from '../../../src/core/skeleton/joints.js';
import { DEFAULT_BONE_LENGTH } from '../../../src/core/skeleton/rest.js';
import { collectText } from '../../../src/io/azure-json-writer.js';
import { readBvhText } from '../../../src/io/bvh.js';
import { BVH_NAME_PROFILES, extendBvhNames, normalizeBvhName } from '../../../src/io/bvh-names.js';
import { writeBvh } from '../../../src/io/bvh-writer.js';
import { eulerToQuat, quatToEulerZXY } from '../../../src/io/euler.js';
import { readKinectReaderCsvText } from '../../../src/io/kinectreader-csv.js';

const FIXTURES = new URL('../../fixtures/', import.meta.url);
const MIXAMO = readFileSync(new URL('bvh-mixamo-cm.bvh', FIXTURES), 'utf8');
const BLENDER = readFileSync(new URL('bvh-blender-m-6ch.bvh', FIXTURES), 'utf8');

const at = (rec: Recording, f: number, joint: number): number[] =>
  Array.from(rec.positions.subarray((f * JOINT_COUNT + joint) * 3, (f * JOINT_COUNT + joint) * 3 + 3));
function expectAt(rec: Recording, f: number, joint: number, want: number[]): void {
  at(rec, f, joint).forEach((v, k) => expect(v, `${JOINT_NAMES[joint]} frame ${f}`).toBeCloseTo(want[k]!, 5));
}

/**
 * SpineBase is placed from the hips by the joint definition (above their midpoint by the rest hip slope),
 * so it sits within about a centimetre of the rig's Hips joint, not on it.
 */
function expectBaseAt(rec: Recording, f: number, want: number[]): void {
  const got = at(rec, f, J.SpineBase);
  expect(Math.hypot(got[0]! - want[0]!, got[1]! - want[1]!, got[2]! - want[2]!), `SpineBase frame ${f}`).toBeLessThan(
    0.012,
  );
}

function error(fn: () => unknown): DecorumError {
  try {
    fn();
  } catch (e) {
    if (e instanceof DecorumError) return e;
    throw e;
  }
  throw new Error('expected a DecorumError');
}

/** The Mixamo fixture with LeftArm's channel order and its angles in frame 0 replaced. */
function withLeftArm(channels: string, angles: [number, number, number]): string {
  const lines = MIXAMO.split('\n');
  const arm = lines.findIndex((l) => l.includes('JOINT mixamorig:LeftArm'));
  lines[arm + 3] = lines[arm + 3]!.replace(/CHANNELS 3 .*/, `CHANNELS 3 ${channels}`);
  const motion = lines.indexOf('MOTION');
  const v = lines[motion + 3]!.split(' ');
  v.splice(24, 3, ...angles.map(String)); // LeftArm is the 8th joint: values 6 + 6 * 3 = 24..26
  lines[motion + 3] = v.join(' ');
  return lines.join('\n');
}

describe('BVH reader', () => {
  it("places Head from the head's own rotation when its End Site has no length", () => {
    // The Mixamo fixture with a zero-length head End Site and, in frame 1, the head pitched 30 degrees.
    const lines = MIXAMO.replace(
      /(JOINT mixamorig:Head[\s\S]*?End Site\s*\{\s*OFFSET )[^\n]*/,
      '$10.000000 0.000000 0.000000',
    ).split('\n');
    const motion = lines.indexOf('MOTION');
    const v = lines[motion + 4]!.split(' ');
    v.splice(19, 1, '30'); // Head: channels 18..20 (Z, X, Y rotation); its X rotation
    lines[motion + 4] = v.join(' ');
    const rec = readBvhText(lines.join('\n'), 'no-head-end.bvh');
    expect(rec.info.warnings.join()).toMatch(/mixamorig:Head has no usable End Site/);
    // The skull base (the Head joint) is at 1.57 m; Head, the middle of the head, 0.1 m above it ...
    expectAt(rec, 0, J.Head, [0, 1.67, 0]);
    // ... and turned with the head (frame 1's root moved by (0.1, 0, 0.05)): X rotation +30 tips +Y to +Z.
    expectAt(rec, 1, J.Head, [0.1, 1.57 + 0.1 * Math.cos(Math.PI / 6), 0.05 + 0.1 * Math.sin(Math.PI / 6)]);
  });

  it('reads a Mixamo-named rig in centimetres, joints at the start of their bones', () => {
    const rec = readBvhText(MIXAMO, 'mixamo.bvh');
    expect(rec.frameCount).toBe(3);
    expect(rec.info).toMatchObject({ format: 'bvh', resampled: false, sourceFps: 30 });
    expect(rec.info.warnings.join()).toMatch(/units taken as cm/);
    // Frame 0, rest pose: offsets add up (cm -> m).
    expectBaseAt(rec, 0, [0, 1, 0]);
    // The trunk points follow the joint definition, not the rig's Spine1 / Neck: SpineShoulder above the
    // shoulders' midpoint by 0.15 x half their width, SpineMid and Neck on the trunk line.
    const ss = 1.42 + SHOULDER_DROP * 0.17;
    const base = at(rec, 0, J.SpineBase)[1]!;
    expectAt(rec, 0, J.SpineShoulder, [0, ss, 0]);
    expectAt(rec, 0, J.SpineMid, [0, base + SPINE_MID_AT * (ss - base), 0]);
    expectAt(rec, 0, J.Neck, [0, ss + NECK_PER_TRUNK * (ss - base), 0]);
    expectAt(rec, 0, J.Head, [0, 1.66, 0]); // halfway from Head to its End Site
    expectAt(rec, 0, J.ShoulderLeft, [0.17, 1.42, 0]); // LeftArm, not the clavicle
    expectAt(rec, 0, J.WristLeft, [0.69, 1.42, 0]); // LeftHand sits at the wrist
    expectAt(rec, 0, J.HandLeft, [0.78, 1.42, 0]);
    expectAt(rec, 0, J.HandTipLeft, [0.86, 1.42, 0]);
    expectAt(rec, 0, J.FootRight, [-0.09, 0.07, 0.12]);
    // Frame 1: root moved, LeftArm Zrotation -90 points the arm down.
    expectBaseAt(rec, 1, [0.1, 1, 0.05]);
    expectAt(rec, 1, J.ElbowLeft, [0.27, 1.15, 0.05]);
    expectAt(rec, 1, J.WristLeft, [0.27, 0.9, 0.05]);
    // Frame 2: Hips Yrotation 90 turns the body to face +X.
    expectAt(rec, 2, J.ShoulderLeft, [0, 1.42, -0.17]);
    expectAt(rec, 2, J.FootLeft, [0.12, 0.07, -0.09]);
    // Thumbs are not in the rig: placed, with confidence 0.5.
    expect(rec.confidence[J.ThumbLeft]).toBe(0.5);
    expect(rec.confidence[J.WristLeft]).toBe(1);
    expect(rec.info.warnings.join()).toMatch(/no BVH joint for ThumbLeft, ThumbRight/);
  });

  it('applies rotation channels in the order the CHANNELS line lists them', () => {
    // R = Rx(90) Ry(90) turns the forearm offset (27, 0, 0) to (0, 27, 0); R = Ry(90) Rx(90) to (0, 0, -27).
    const xy = readBvhText(withLeftArm('Xrotation Yrotation Zrotation', [90, 90, 0]));
    expectAt(xy, 0, J.ElbowLeft, [0.17, 1.42 + 0.27, 0]);
    const yx = readBvhText(withLeftArm('Yrotation Xrotation Zrotation', [90, 90, 0]));
    expectAt(yx, 0, J.ElbowLeft, [0.17, 1.42, -0.27]);
    const zxy = readBvhText(withLeftArm('Zrotation Xrotation Yrotation', [-90, 0, 0]));
    expectAt(zxy, 0, J.ElbowLeft, [0.17, 1.15, 0]);
  });

  it('reads 6-channel joints in metres: position channels replace the OFFSET', () => {
    const rec = readBvhText(BLENDER, 'blender.bvh');
    expect(rec.info.warnings.join()).toMatch(/units taken as m /);
    expectBaseAt(rec, 0, [0, 0.95, 0]);
    expectAt(rec, 0, J.ElbowLeft, [0.45, 1.45, 0]);
    expectAt(rec, 0, J.KneeRight, [-0.1, 0.48, 0]);
    expectBaseAt(rec, 1, [0.5, 0.95, -0.2]);
    expectAt(rec, 1, J.ElbowLeft, [0.5 + 0.17 + 0.3, 1.45, -0.2]); // upper arm stretched to 0.30
    expect(rec.info.warnings.join()).toMatch(
      /no BVH joint for HandLeft, HandRight, HandTipLeft, ThumbLeft, HandTipRight, ThumbRight/,
    );
    // Placed hands continue the forearm.
    const hand = at(rec, 0, J.HandLeft);
    expect(hand[0]!).toBeGreaterThan(0.7);
    expect(hand[1]!).toBeCloseTo(1.45, 5);
  });

  it('takes units from the option when given', () => {
    const rec = readBvhText(MIXAMO, 'x.bvh', { unitScale: 0.001 });
    expectBaseAt(rec, 0, [0, 0.1, 0]);
  });

  it('resamples a 60 fps BVH to 30 fps', () => {
    const rec = readBvhText(MIXAMO.replace('Frame Time: 0.0333333', 'Frame Time: 0.0166667'));
    expect(rec.frameCount).toBe(2);
    expect(rec.info).toMatchObject({ resampled: true, sourceFps: 60 });
    expectAt(rec, 1, J.ShoulderLeft, [0, 1.42, -0.17]); // = source frame 2 at t = 1/30 s
  });

  it('maps names through an extendable table', () => {
    expect(normalizeBvhName('mixamorig:LeftForeArm')).toBe('leftforearm');
    expect(normalizeBvhName('UpperArm_L')).toBe('upperarml');
    expect(normalizeBvhName('Bip01 L Thigh')).toBe('lthigh');
    const german = MIXAMO.replace('ROOT mixamorig:Hips', 'ROOT Becken');
    const e = error(() => readBvhText(german, 'de.bvh'));
    expect(e.message).toMatch(
      /^de\.bvh, field "SpineBase": no BVH joint for SpineBase \(joints: Becken, mixamorig:Spine/,
    );
    const studio = extendBvhNames('studio', [{ joint: 'SpineBase', name: 'Becken' }]);
    const rec = readBvhText(german, 'de.bvh', { profiles: [studio, ...BVH_NAME_PROFILES] });
    expectBaseAt(rec, 1, [0.1, 1, 0.05]);
    expect(rec.info.warnings.join()).toMatch(/"studio" name table/);
  });

  it('treats a bad motion line as a no-body frame', () => {
    const lines = MIXAMO.trimEnd().split('\n');
    const n = lines.length;
    const shortLine = [...lines.slice(0, n - 2), lines[n - 2]!.split(' ').slice(0, 70).join(' '), lines[n - 1]!].join(
      '\n',
    );
    const rec = readBvhText(shortLine, 'x.bvh');
    expect(Array.from(rec.present)).toEqual([1, 0, 1]);
    expect(rec.info.warnings.join()).toMatch(/line \d+, frame 1: 70 values, expected 75/);
    const nan = [...lines.slice(0, n - 1), lines[n - 1]!.replace(/^0 100 0/, '0 nan 0')].join('\n');
    const r2 = readBvhText(nan, 'x.bvh');
    expect(Array.from(r2.present)).toEqual([1, 1, 0]);
    expect(r2.info.warnings.join()).toMatch(/frame 2, field "mixamorig:Hips yposition": not a finite number: "nan"/);
  });

  it('fails on whole-file problems', () => {
    const lines = MIXAMO.trimEnd().split('\n');
    expect(error(() => readBvhText(lines.slice(0, -1).join('\n'), 'cut.bvh')).message).toMatch(
      /^cut\.bvh, line \d+, frame 2: truncated: "Frames: 3" but the file ends after 2 frames/,
    );
    expect(error(() => readBvhText(lines.slice(0, 40).join('\n'), 'cut.bvh')).message).toMatch(
      /truncated: the file ends before MOTION/,
    );
    expect(error(() => readBvhText(MIXAMO.replace('MOTION', '}\nMOTION'), 'x.bvh')).message).toMatch(
      /expected "ROOT", got "}"/,
    );
    expect(
      error(() =>
        readBvhText(MIXAMO.replace('Zrotation Xrotation Yrotation', 'Zrotation Xrotation Wrotation'), 'x.bvh'),
      ).message,
    ).toMatch(/x\.bvh, line 5, field "CHANNELS": mixamorig:Hips: unknown channel "Wrotation"/);
    expect(
      error(() => readBvhText(MIXAMO.replace('Frame Time: 0.0333333', 'Frame Time: soon'), 'x.bvh')).message,
    ).toMatch(/Frame Time/);
    expect(
      error(() =>
        readBvhText(MIXAMO.replace('OFFSET 12.000000 0.000000 0.000000', 'OFFSET 12.000000 zero 0.000000'), 'x.bvh'),
      ).message,
    ).toMatch(/field "mixamorig:LeftArm OFFSET": mixamorig:LeftArm OFFSET must be a number, got "zero"/);
  });
});

describe('Euler angles', () => {
  it('quatToEulerZXY inverts eulerToQuat for Zrotation Xrotation Yrotation', () => {
    const rnd = new Random(3);
    for (let i = 0; i < 200; i++) {
      const v: [number, number, number] = [rnd.uniform(-2, 2), rnd.uniform(-2, 2), rnd.uniform(-2, 2)];
      const q = fromRotationVector(v);
      const back = eulerToQuat(['Z', 'X', 'Y'], quatToEulerZXY(q));
      const dot = Math.abs(q[0] * back[0] + q[1] * back[1] + q[2] * back[2] + q[3] * back[3]);
      expect(dot).toBeGreaterThan(1 - 1e-9);
    }
  });
});

/** A recording made by FK from smooth random features: every bone has a constant length. */
function fkRecording(frames: number): { rec: Recording } {
  const rnd = new Random(11);
  const base = Float64Array.from({ length: FEATURE_SIZE }, () => rnd.uniform(-0.5, 0.5));
  const rec = emptyRecording(frames, {
    format: 'test',
    bodiesSeen: ['0'],
    bodyChosen: '0',
    sourceFps: 30,
    resampled: false,
    warnings: [],
  });
  for (let f = 0; f < frames; f++) {
    const feat = base.map((v, i) => v + 0.3 * Math.sin(f / 7 + i));
    rec.positions.set(
      decodePose(
        feat,
        { position: [0.3 * Math.sin(f / 9), 1, (0.1 * f) / frames], heading: f / 20 },
        DEFAULT_BONE_LENGTH,
      ) as Float64Array,
      f * 75,
    );
    rec.present[f] = 1;
    rec.confidence.fill(1, f * 25, f * 25 + 25);
    applyJointDefinition(rec.positions, rec.confidence, f); // as every reader leaves a recording
  }
  return { rec };
}

describe('BVH writer', () => {
  it('round-trips real Kinect v2 data (bones that stretch) within 1 mm', () => {
    const csv = readFileSync(
      new URL('../../../public/samples/labanotation/Ges04_comehere.csv', import.meta.url),
      'utf8',
    );
    const rec = readKinectReaderCsvText(csv);
    const text = collectText(writeBvh(rec));
    expect(text).toMatch(/^HIERARCHY\nROOT SpineBase\n/);
    for (const name of JOINT_NAMES) expect(text).toMatch(new RegExp(`(ROOT|JOINT) ${name}\\n`));
    expect(text).toMatch(/Frame Time: 0\.0333333\n/);
    const back = readBvhText(text, 'x.bvh');
    expect(back.frameCount).toBe(rec.frameCount);
    let worst = 0;
    for (let i = 0; i < rec.positions.length; i++)
      worst = Math.max(worst, Math.abs(back.positions[i]! - rec.positions[i]!));
    expect(worst).toBeLessThan(1e-3);
  });

  it('gives a constant-length skeleton rotation-only joints whose angles are the pose features', () => {
    const { rec } = fkRecording(60);
    const text = collectText(writeBvh(rec));
    const header = text.slice(0, text.indexOf('MOTION'));
    // Branch points keep position channels; chain joints with constant bones have 3 rotation channels.
    const channels = (name: string): string =>
      new RegExp(`JOINT ${name}\\n\\s*\\{\\n\\s*OFFSET [^\\n]*\\n\\s*CHANNELS (\\d)`).exec(header)![1]!;
    expect(channels('ElbowLeft')).toBe('3');
    expect(channels('KneeRight')).toBe('3');
    expect(channels('HipLeft')).toBe('6');
    expect(channels('ThumbRight')).toBe('6');
    const back = readBvhText(text);
    for (let i = 0; i < rec.positions.length; i++)
      expect(Math.abs(back.positions[i]! - rec.positions[i]!)).toBeLessThan(1e-3);

    // ElbowLeft's rotation is the local rotation of the bone Elbow -> Wrist: feature slot WristLeft.
    const order: string[] = [
      ...header.matchAll(/(?:ROOT|JOINT) (\w+)\n\s*\{\n\s*OFFSET [^\n]*\n\s*CHANNELS (\d)/g),
    ].map((m) => `${m[1]}:${m[2]}`);
    let start = 0;
    for (const o of order) {
      const [name, n] = o.split(':');
      if (name === 'ElbowLeft') break;
      start += Number(n);
    }
    const frame = 17;
    const values = text.slice(text.indexOf('Frame Time')).split('\n')[1 + frame]!.split(' ').map(Number);
    // The features of the recorded positions (encodePose's canonical form, which drops bone twist).
    const f = new Float64Array(FEATURE_SIZE);
    encodePose(rec.positions.subarray(frame * 75, frame * 75 + 75), f);
    const q = fromRotationVector([f[J.WristLeft * 3]!, f[J.WristLeft * 3 + 1]!, f[J.WristLeft * 3 + 2]!]);
    const fromFile = eulerToQuat(['Z', 'X', 'Y'], values.slice(start, start + 3));
    expect(Math.abs(q[0] * fromFile[0] + q[1] * fromFile[1] + q[2] * fromFile[2] + q[3] * fromFile[3])).toBeGreaterThan(
      1 - 1e-7,
    );
  });

  it('holds the nearest tracked pose where there is no body, and refuses a recording without one', () => {
    const { rec } = fkRecording(10);
    rec.present.fill(0, 0, 3);
    const back = readBvhText(collectText(writeBvh(rec)));
    for (let f = 0; f < 3; f++)
      expect(
        at(back, f, J.HandLeft)
          .map((v, k) => Math.abs(v - at(rec, 3, J.HandLeft)[k]!))
          .every((d) => d < 1e-3),
      ).toBe(true);
    rec.present.fill(0);
    expect(() => collectText(writeBvh(rec))).toThrow(/no frame has a body/);
  });
});
