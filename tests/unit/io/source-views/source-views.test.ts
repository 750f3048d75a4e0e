import { beforeAll, describe, expect, it } from 'vitest';
import { encodePose } from '../../../../src/core/features/pose-features.js';
import type { Quat } from '../../../../src/core/math/quat.js';
import type { Vec3 } from '../../../../src/core/math/vec3.js';
import { cross, distance, dot, normalize, readVec3, sub } from '../../../../src/core/math/vec3.js';
import type { Recording } from '../../../../src/core/recording/recording.js';
import { FEATURE_SIZE, J, JOINT_COUNT, JOINT_NAMES } from '../../../../src/core/skeleton/joints.js';
import { PLACED_CONFIDENCE } from '../../../../src/core/skeleton/joint-definition.js';
import { AZURE_JOINT_NAMES } from '../../../../src/io/azure-joints.js';
import { collectText } from '../../../../src/io/azure-json-writer.js';
import { readRecordingFile } from '../../../../src/io/node/read-recording-file.js';
import { Pose } from '../../../../src/io/source-views/common.js';
import {
  asAzure,
  asBvh,
  asKinect1,
  asKinect2,
  asSource,
  asWebcam,
  azurePoints,
  BVH_RIG,
  DEFAULT_DEPTH_NOISE_M,
  SOURCE_VIEWS,
  writeRigBvh,
} from '../../../../src/io/source-views/index.js';

/** A real Kinect v2 recording (Labanotation Suite, MIT): 156 frames, two of them filled, 13 joints inferred. */
const SAMPLE = new URL('../../../../public/samples/labanotation/Ges01_wavehand.csv', import.meta.url).pathname;
let rec: Recording;
beforeAll(async () => {
  rec = await readRecordingFile(SAMPLE);
});

const LIMBS = (['Left', 'Right'] as const).flatMap((s) => [
  J[`Shoulder${s}`],
  J[`Elbow${s}`],
  J[`Wrist${s}`],
  J[`Hip${s}`],
  J[`Knee${s}`],
  J[`Ankle${s}`],
  J[`Foot${s}`],
]);
const HANDS = [J.HandLeft, J.HandRight];
const at = (r: Recording, f: number, j: number): Vec3 =>
  readVec3(r.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE), j);
const hipsMid = (r: Recording, f: number): Vec3 => {
  const a = at(r, f, J.HipLeft);
  const b = at(r, f, J.HipRight);
  return [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2];
};
/** Largest and mean distance of joint j between two recordings over the frames both track. */
function gap(a: Recording, b: Recording, j: number, relativeToHips = false): { max: number; mean: number } {
  let max = 0;
  let sum = 0;
  let n = 0;
  for (let f = 0; f < a.frameCount; f++) {
    if (!a.present[f] || !b.present[f]) continue;
    const pa = relativeToHips ? sub(at(a, f, j), hipsMid(a, f)) : at(a, f, j);
    const pb = relativeToHips ? sub(at(b, f, j), hipsMid(b, f)) : at(b, f, j);
    const d = distance(pa, pb);
    max = Math.max(max, d);
    sum += d;
    n++;
  }
  expect(n).toBeGreaterThan(100);
  return { max, mean: sum / n };
}

describe('source views: every view', () => {
  it('keeps the frame count and fps and is deterministic', async () => {
    expect(rec.frameCount).toBe(156);
    for (const view of SOURCE_VIEWS) {
      const a = await asSource(rec, view);
      const b = await asSource(rec, view);
      expect(a.frameCount, view).toBe(rec.frameCount);
      expect(a.fps, view).toBe(rec.fps);
      expect(a.present, view).toEqual(rec.present);
      expect(a.positions, view).toEqual(b.positions);
      expect(a.info.source, view).toBe(rec.info.source);
    }
  });
});

describe('asKinect2', () => {
  it('is the KinectReader CSV read back: every joint within 0.1 mm (6 significant digits)', async () => {
    const out = await asKinect2(rec);
    expect(out.info.format).toBe('kinectreader-csv');
    for (let j = 0; j < JOINT_COUNT; j++) expect(gap(rec, out, j).max, JOINT_NAMES[j]).toBeLessThan(1e-4);
    expect(out.confidence).toEqual(rec.confidence);
  });

  it("puts the frames back on the input's when the recording starts without a body", async () => {
    const late: Recording = {
      ...rec,
      present: rec.present.slice(),
      positions: rec.positions.slice(),
      confidence: rec.confidence.slice(),
    };
    for (let f = 0; f < 20; f++) {
      late.present[f] = 0;
      late.positions.fill(0, f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE);
    }
    const out = await asKinect2(late);
    expect(out.frameCount).toBe(156);
    expect(Array.from(out.present.subarray(0, 21))).toEqual([...new Array(20).fill(0), 1]);
    expect(distance(at(out, 20, J.HandRight), at(rec, 20, J.HandRight))).toBeLessThan(1e-4);
    expect(distance(at(out, 155, J.HandRight), at(rec, 155, J.HandRight))).toBeLessThan(1e-4);
  });
});

describe('asAzure', () => {
  it("places Azure's own points where the SDK figure has them", () => {
    const f = 60;
    const pos = rec.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE);
    const F: Quat[] = new Array<Quat>(JOINT_COUNT);
    encodePose(pos, new Float64Array(FEATURE_SIZE), F);
    const { positions, orientations } = azurePoints(pos, F);
    expect(positions).toHaveLength(32);
    expect(orientations).toHaveLength(32);
    const A = (n: (typeof AZURE_JOINT_NAMES)[number]): Vec3 => positions[AZURE_JOINT_NAMES.indexOf(n)]!;
    const pose = new Pose(pos);
    const base = pose.at(J.SpineBase);
    const ss = pose.at(J.SpineShoulder);
    const trunk = sub(ss, base);
    const up = normalize(trunk);
    const frac = (p: Vec3): number => dot(sub(p, base), trunk) / dot(trunk, trunk);
    expect(A('PELVIS')).toEqual(base);
    expect(frac(A('SPINE_NAVEL'))).toBeGreaterThan(0.25);
    expect(frac(A('SPINE_NAVEL'))).toBeLessThan(0.45);
    // SPINE_CHEST at mid chest, clearly below Kinect v2's SpineShoulder (> 10 cm on this performer).
    expect(frac(A('SPINE_CHEST'))).toBeGreaterThan(0.6);
    expect(frac(A('SPINE_CHEST'))).toBeLessThan(0.7);
    expect(dot(sub(ss, A('SPINE_CHEST')), up)).toBeGreaterThan(0.1);
    // NECK at the base of the neck: just above SpineShoulder, below Kinect's Neck.
    const neckRise = dot(sub(A('NECK'), ss), up);
    expect(neckRise).toBeGreaterThan(0);
    expect(neckRise).toBeLessThan(dot(sub(pose.at(J.Neck), ss), up));
    // Clavicles between the base of the neck and each shoulder, left on the left.
    const left = normalize(sub(pose.at(J.ShoulderLeft), pose.at(J.ShoulderRight)));
    expect(dot(sub(A('CLAVICLE_LEFT'), ss), left)).toBeGreaterThan(0.01);
    expect(dot(sub(A('CLAVICLE_RIGHT'), ss), left)).toBeLessThan(-0.01);
    expect(distance(A('CLAVICLE_LEFT'), ss)).toBeLessThan(distance(pose.at(J.ShoulderLeft), ss) / 2);
    // Copied points.
    for (const [a, j] of [
      ['HEAD', J.Head],
      ['HAND_RIGHT', J.HandRight],
      ['KNEE_LEFT', J.KneeLeft],
      ['THUMB_LEFT', J.ThumbLeft],
    ] as const) {
      expect(A(a)).toEqual(pose.at(j));
    }
    // Face: nose and eyes in front of the head (the head frame's forward is the body's, roughly), ears at its sides.
    const h = pose.headAxes();
    expect(dot(h.forward, pose.forward())).toBeGreaterThan(0.7);
    expect(dot(sub(A('NOSE'), A('HEAD')), h.forward)).toBeCloseTo(0.1, 6);
    expect(dot(sub(A('EYE_LEFT'), A('HEAD')), h.forward)).toBeGreaterThan(0.05);
    expect(dot(sub(A('EYE_LEFT'), A('EYE_RIGHT')), h.left)).toBeCloseTo(0.064, 6);
    expect(dot(sub(A('EAR_LEFT'), A('EAR_RIGHT')), h.left)).toBeCloseTo(0.15, 6);
    expect(Math.abs(dot(sub(A('EAR_LEFT'), A('HEAD')), h.forward))).toBeLessThan(1e-9);
  });

  it('reads back through the Azure reader: measured joints within 1e-5 m, inferred ones still inferred', async () => {
    const out = await asAzure(rec);
    expect(out.info.format).toBe('azure-json');
    for (const j of [...LIMBS, ...HANDS, J.Head, J.SpineBase, J.HandTipLeft, J.ThumbRight]) {
      expect(gap(rec, out, j).max, JOINT_NAMES[j]).toBeLessThan(1e-5);
    }
    for (const j of [...LIMBS, ...HANDS]) {
      for (let f = 0; f < rec.frameCount; f++)
        expect(out.confidence[f * JOINT_COUNT + j]).toBe(rec.confidence[f * JOINT_COUNT + j]);
    }
    expect(rec.confidence.some((c) => c === 0.5)).toBe(true);
  });
});

describe('asBvh', () => {
  it('writes a mocap rig: Hips root, curved spine, neck, skull-base head, clavicles, no finger joints', () => {
    const text = collectText(writeRigBvh(rec));
    const joints = [...text.matchAll(/^\s*(?:ROOT|JOINT) (\S+)$/gm)].map((m) => m[1]);
    expect(joints).toEqual([
      'Hips',
      'Spine',
      'Spine1',
      'Spine2',
      'Neck',
      'Head',
      'LeftShoulder',
      'LeftArm',
      'LeftForeArm',
      'LeftHand',
      'RightShoulder',
      'RightArm',
      'RightForeArm',
      'RightHand',
      'LeftUpLeg',
      'LeftLeg',
      'LeftFoot',
      'LeftToeBase',
      'RightUpLeg',
      'RightLeg',
      'RightFoot',
      'RightToeBase',
    ]);
    expect(text).not.toMatch(/Thumb|Index|Tip|Finger/);
    expect(text.match(/CHANNELS 6 /g)).toHaveLength(1);
    expect(text.match(/CHANNELS 3 /g)).toHaveLength(21);
    expect(text).toMatch(/Frames: 156\nFrame Time: 0\.0333333\n/);
    // The Head's End Site: the top of the head, ~ 19 cm from the skull base on this performer.
    const headEnd = /JOINT Head\n\s*\{\n\s*OFFSET [^\n]+\n[^\n]+\n\s*End Site\n\s*\{\n\s*OFFSET (\S+) (\S+) (\S+)/.exec(
      text,
    )!;
    expect(Number(headEnd[2])).toBeGreaterThan(15);
    expect(Number(headEnd[2])).toBeLessThan(25);
    const none = collectText(writeRigBvh(rec, { headEnd: 'none' }));
    expect(none).toMatch(
      /JOINT Head\n\s*\{\n\s*OFFSET [^\n]+\n[^\n]+\n\s*End Site\n\s*\{\n\s*OFFSET 0\.0000 0\.0000 0\.0000\n/,
    );
  });

  it('bends the spine chain off the straight SpineBase-SpineShoulder line by 1-3 cm', () => {
    const pose = new Pose(rec.positions.subarray(60 * FEATURE_SIZE, 61 * FEATURE_SIZE));
    const base = pose.at(J.SpineBase);
    const line = normalize(sub(pose.at(J.SpineShoulder), base));
    const off = (name: string): number => {
      const p = sub(BVH_RIG.find((r) => r.name === name)!.at(pose, {}), base);
      return Math.hypot(...cross(p, line));
    };
    for (const n of ['Spine', 'Spine1', 'Spine2']) {
      expect(off(n), n).toBeGreaterThan(0.008);
      expect(off(n), n).toBeLessThan(0.031);
    }
  });

  it('reads back with rigid bones: limbs within 3 cm on average, their directions kept, hands placed at 0.5', async () => {
    const out = await asBvh(rec);
    expect(out.info.format).toBe('bvh');
    for (const j of LIMBS) {
      const g = gap(rec, out, j);
      expect(g.mean, JOINT_NAMES[j]).toBeLessThan(0.03);
      expect(g.max, JOINT_NAMES[j]).toBeLessThan(0.08);
    }
    // Rotations carry the directions exactly (forearm, shin); lengths are the rig's, constant.
    const lengths: number[] = [];
    for (let f = 0; f < rec.frameCount; f++) {
      for (const [p, c] of [
        [J.ElbowRight, J.WristRight],
        [J.KneeLeft, J.AnkleLeft],
      ] as const) {
        const a = normalize(sub(at(rec, f, c), at(rec, f, p)));
        const b = normalize(sub(at(out, f, c), at(out, f, p)));
        expect((Math.acos(Math.min(1, dot(a, b))) * 180) / Math.PI).toBeLessThan(0.5);
      }
      lengths.push(distance(at(out, f, J.ElbowRight), at(out, f, J.WristRight)));
    }
    expect(Math.max(...lengths) - Math.min(...lengths)).toBeLessThan(1e-3);
    // The rig has no Hand / HandTip / Thumb: the reader places them (confidence 0.5); the rest are measured.
    for (let f = 0; f < rec.frameCount; f++) {
      for (const j of [J.HandLeft, J.HandTipLeft, J.ThumbLeft, J.HandRight, J.HandTipRight, J.ThumbRight]) {
        expect(out.confidence[f * JOINT_COUNT + j], JOINT_NAMES[j]).toBe(0.5);
      }
      for (const j of LIMBS) expect(out.confidence[f * JOINT_COUNT + j]).toBe(1);
    }
    expect(out.info.warnings.join(' ')).toMatch(/HandTipLeft/);
  });

  it('reads the zero-length head End Site variant too', async () => {
    const out = await asBvh(rec, { headEnd: 'none' });
    expect(out.frameCount).toBe(156);
    for (const j of LIMBS) expect(gap(rec, out, j).mean).toBeLessThan(0.03);
  });
});

describe('asWebcam', () => {
  it("gives back, through the live view's mapping, the landmarks it copies (hip-centred, as BlazePose)", () => {
    const out = asWebcam(rec);
    expect(out.info.format).toBe('webcam');
    for (const j of [...LIMBS.filter((j) => !JOINT_NAMES[j]!.startsWith('Foot')), J.ThumbLeft, J.ThumbRight, J.Head]) {
      expect(gap(rec, out, j, true).max, JOINT_NAMES[j]).toBeLessThan(1e-5);
    }
    // Hand and HandTip through the knuckles (least squares for both), the foot through the foot index.
    for (const j of [J.HandLeft, J.HandRight, J.HandTipLeft, J.HandTipRight])
      expect(gap(rec, out, j, true).max, JOINT_NAMES[j]).toBeLessThan(0.02);
    for (const j of [J.FootLeft, J.FootRight]) expect(gap(rec, out, j, true).max, JOINT_NAMES[j]).toBeLessThan(1e-5);
    // Visibility 1 everywhere, so every joint measured but the hand tips, which the mapping places past
    // the knuckles (MediaPipe Pose sees no finger tips); Y and Z at the hips' midpoint, as the live view.
    const tips: number[] = [J.HandTipLeft, J.HandTipRight];
    for (let i = 0; i < out.confidence.length; i++) {
      expect(out.confidence[i], JOINT_NAMES[i % 25]).toBe(tips.includes(i % 25) ? PLACED_CONFIDENCE : 1);
    }
    for (let f = 0; f < out.frameCount; f++) {
      const m = hipsMid(out, f);
      expect(Math.abs(m[1]) + Math.abs(m[2])).toBeLessThan(1e-6);
    }
  });

  it('adds seeded noise, mostly along the camera depth axis, only when asked', () => {
    const clean = asWebcam(rec);
    expect(asWebcam(rec, { depthNoise: 0, seed: 7 }).positions).toEqual(clean.positions);
    expect(asWebcam(rec, { seed: 7 }).positions).toEqual(clean.positions);
    const a = asWebcam(rec, { depthNoise: true, seed: 3 });
    expect(asWebcam(rec, { depthNoise: DEFAULT_DEPTH_NOISE_M, seed: 3 }).positions).toEqual(a.positions);
    const c = asWebcam(rec, { depthNoise: true, seed: 4 });
    expect(c.positions).not.toEqual(a.positions);
    // Per axis, mean |noisy - clean| of the wrists and knees (hip-centred): depth (world z) dominates.
    const mean: [number, number, number] = [0, 0, 0];
    let n = 0;
    for (let f = 0; f < rec.frameCount; f++) {
      for (const j of [J.WristLeft, J.WristRight, J.KneeLeft, J.KneeRight]) {
        const d = sub(sub(at(a, f, j), hipsMid(a, f)), sub(at(clean, f, j), hipsMid(clean, f)));
        mean[0] += Math.abs(d[0]);
        mean[1] += Math.abs(d[1]);
        mean[2] += Math.abs(d[2]);
        n++;
      }
    }
    const [mx, my, mz] = mean.map((m) => m / n) as Vec3;
    // |N(0, sd)| averages 0.8 sd; the hips' noise adds when re-centred.
    expect(mz).toBeGreaterThan(0.02);
    expect(mz).toBeLessThan(0.05);
    expect(mz).toBeGreaterThan(3 * mx);
    expect(mz).toBeGreaterThan(3 * my);
  });

  it('refuses a negative noise', () => {
    expect(() => asWebcam(rec, { depthNoise: -0.01 })).toThrow(/depthNoise/);
  });
});

describe('asKinect1', () => {
  it('converts the way a v1 -> Azure converter does (filled joints copy a neighbour at LOW), and the reader re-places them', async () => {
    const out = await asKinect1(rec);
    expect(out.info.format).toBe('azure-json');
    expect(out.info.warnings.join()).toMatch(/on top of its parent joint placed from the limb/);
    for (const j of [...LIMBS, ...HANDS, J.Head, J.SpineBase])
      expect(gap(rec, out, j).max, JOINT_NAMES[j]).toBeLessThan(1e-5);
    for (let f = 0; f < rec.frameCount; f++) {
      if (!out.present[f]) continue;
      for (const s of ['Left', 'Right'] as const) {
        // No hand tips or thumbs in Kinect v1: the converter writes the hand's point, LOW (-> 0.5); the
        // reader sees a zero-length bone and places them from the forearm instead, still not measured.
        expect(distance(at(out, f, J[`HandTip${s}`]), at(out, f, J[`Hand${s}`]))).toBeGreaterThan(0.03);
        expect(distance(at(out, f, J[`Thumb${s}`]), at(out, f, J[`Wrist${s}`]))).toBeGreaterThan(0.02);
        expect(out.confidence[f * JOINT_COUNT + J[`HandTip${s}`]]).toBe(0.5);
        expect(out.confidence[f * JOINT_COUNT + J[`Thumb${s}`]]).toBe(0.5);
      }
    }
  });
});

describe('the same pose, whichever source saw it', () => {
  it('gives the same features from every source for a standing frame (within a stated tolerance per joint)', async () => {
    // Frame 0 of the real recording: the performer stands, arms down, before the wave.
    const f = 0;
    const angleOf = (a: Float64Array, b: Float64Array, j: number): number => {
      // Angle between two rotation vectors' rotations, radians (small-angle: the vector difference).
      return Math.hypot(a[j * 3]! - b[j * 3]!, a[j * 3 + 1]! - b[j * 3 + 1]!, a[j * 3 + 2]! - b[j * 3 + 2]!);
    };
    const features = (r: Recording): Float64Array => {
      const out = new Float64Array(FEATURE_SIZE);
      encodePose(r.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE), out);
      return out;
    };
    const want = features(rec);
    // Tolerances, radians: the trunk and head follow one definition (SpineBase, SpineMid, SpineShoulder,
    // Neck placed by the same rule from the same hips and shoulders): within 0.02 (the mocap rig's rigid
    // head bone: 0.012). Arms and legs through each source's own points: within 0.03 (the rig: 0.02).
    // Hands, tips and thumbs are left out: the webcam builds them from knuckle landmarks, the rig and
    // Kinect v1 have none (placed, and not scored: src/pipeline/measured-evidence.ts).
    // Before SpineBase was placed by the rule, the webcam's hip and knee slots were 0.7 rad off here.
    const TRUNK = [J.SpineBase, J.SpineMid, J.SpineShoulder, J.Neck, J.Head];
    const ARMS_LEGS = [
      J.ShoulderLeft,
      J.ShoulderRight,
      J.ElbowLeft,
      J.ElbowRight,
      J.WristLeft,
      J.WristRight,
      J.HipLeft,
      J.HipRight,
      J.KneeLeft,
      J.KneeRight,
      J.AnkleLeft,
      J.AnkleRight,
      J.FootLeft,
      J.FootRight,
    ];
    for (const view of SOURCE_VIEWS) {
      const got = features(await asSource(rec, view));
      for (const j of TRUNK) expect(angleOf(got, want, j), `${view} ${JOINT_NAMES[j]}`).toBeLessThan(0.02);
      for (const j of ARMS_LEGS) expect(angleOf(got, want, j), `${view} ${JOINT_NAMES[j]}`).toBeLessThan(0.03);
    }
  });
});
