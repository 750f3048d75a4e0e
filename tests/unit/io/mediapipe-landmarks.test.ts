/*
 * MediaPipe's 33 landmarks -> our 25 joints: axes checked on hand-made landmark sets written in
 * MediaPipe's own convention (x image-right, y down, z away from the camera), derived joints against
 * their definitions, and a round trip positions -> landmarks -> positions -> encodePose.
 */
import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { bodyFrame, decodePose, encodePose, headingOf } from '../../../src/core/features/pose-features.js';
import { readVec3 } from '../../../src/core/math/vec3.js';
import type { Vec3 } from '../../../src/core/math/vec3.js';
import { FEATURE_SIZE, J, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { DEFAULT_BONE_LENGTH } from '../../../src/core/skeleton/rest.js';
import {
  HIP_DROP,
  NECK_PER_TRUNK,
  PLACED_CONFIDENCE,
  SHOULDER_DROP,
  SPINE_MID_AT,
} from '../../../src/core/skeleton/joint-definition.js';
import {
  FOOT_AT,
  HAND_AT,
  HAND_TIP_AT,
  MP,
  MP_LANDMARK_COUNT,
  landmarkConfidence,
  landmarksFromSkeleton,
  mapPoseLandmarks,
} from '../../../src/io/mediapipe-landmarks.js';
import type { LandmarkLike } from '../../../src/io/mediapipe-landmarks.js';
import { Random } from '../../../src/core/random.js';

type Lm = LandmarkLike & { visibility: number };

/** A person facing the camera in a T-pose, written directly in MediaPipe world coordinates (metres). */
function tPoseFacingCamera(): Lm[] {
  const lm: Lm[] = Array.from({ length: MP_LANDMARK_COUNT }, () => ({ x: 0, y: 0, z: 0, visibility: 0.99 }));
  const set = (i: number, x: number, y: number, z: number): void => {
    lm[i] = { x, y, z, visibility: 0.99 };
  };
  // Up is -y; towards the camera is -z; the performer's left is the image's right, +x.
  set(MP.nose, 0, -0.68, -0.1);
  set(MP.leftEar, 0.07, -0.66, 0);
  set(MP.rightEar, -0.07, -0.66, 0);
  for (const [s, sign] of [
    [0, 1],
    [1, -1],
  ] as const) {
    set(MP.leftShoulder + s, 0.18 * sign, -0.5, 0);
    set(MP.leftElbow + s, 0.45 * sign, -0.5, 0);
    set(MP.leftWrist + s, 0.7 * sign, -0.5, 0);
    set(MP.leftIndex + s, 0.79 * sign, -0.5, -0.02);
    set(MP.leftPinky + s, 0.79 * sign, -0.5, 0.02);
    set(MP.leftThumb + s, 0.74 * sign, -0.5, -0.04);
    set(MP.leftHip + s, 0.09 * sign, 0, 0);
    set(MP.leftKnee + s, 0.09 * sign, 0.42, 0);
    set(MP.leftAnkle + s, 0.09 * sign, 0.82, 0);
    set(MP.leftHeel + s, 0.09 * sign, 0.87, 0.05);
    set(MP.leftFootIndex + s, 0.09 * sign, 0.88, -0.15);
  }
  return lm;
}

const joint = (pos: ArrayLike<number>, j: number): Vec3 => readVec3(pos, j);

describe('mapPoseLandmarks: axes', () => {
  it("puts up at +Y, the performer's left at +X and their front at +Z", () => {
    const { positions } = mapPoseLandmarks(tPoseFacingCamera());
    // SpineBase sits above the hip line by HIP_DROP x half the hip width (0.09 m).
    joint(positions, J.SpineBase).forEach((v, k) => expect(v).toBeCloseTo([0, HIP_DROP * 0.09, 0][k]!, 6));
    expect(HIP_DROP).toBeCloseTo(0.6, 12);
    expect(SHOULDER_DROP).toBeCloseTo(0.15, 12);
    expect(joint(positions, J.Head)[1]).toBeCloseTo(0.66, 6);
    expect(joint(positions, J.WristLeft)[0]).toBeCloseTo(0.7, 6);
    expect(joint(positions, J.WristRight)[0]).toBeCloseTo(-0.7, 6);
    expect(joint(positions, J.KneeLeft)[1]).toBeCloseTo(-0.42, 6);
    // The toes point at the camera in MediaPipe (-z): forward, +Z, in ours.
    expect(joint(positions, J.FootLeft)[2]).toBeGreaterThan(0.05);
    // The thumbs sit in front of the hand (towards the camera).
    expect(joint(positions, J.ThumbLeft)[2]).toBeCloseTo(0.04, 6);
    // Facing the camera is facing +Z: heading 0, and a right-handed body frame.
    expect(headingOf(bodyFrame(positions))).toBeCloseTo(0, 6);
  });

  it('encodes a T-pose facing the camera as the rest pose for the spine, arms and legs', () => {
    const { positions } = mapPoseLandmarks(tPoseFacingCamera());
    const f = new Float64Array(FEATURE_SIZE);
    const root = encodePose(positions, f);
    expect(root.heading).toBeCloseTo(0, 6);
    for (const j of [
      J.SpineBase,
      J.SpineMid,
      J.SpineShoulder,
      J.Neck,
      J.Head,
      J.ElbowLeft,
      J.WristLeft,
      J.ElbowRight,
      J.WristRight,
      J.KneeLeft,
      J.AnkleLeft,
      J.KneeRight,
      J.AnkleRight,
    ]) {
      const angle = Math.hypot(f[j * 3]!, f[j * 3 + 1]!, f[j * 3 + 2]!);
      expect(angle, `joint ${j}`).toBeLessThan(1e-6);
    }
  });

  it("sees a raised right hand and a turn to the performer's left the right way round", () => {
    const lm = tPoseFacingCamera();
    // Right wrist straight up over the right shoulder (image left, -x; up, -y).
    lm[MP.rightElbow] = { x: -0.18, y: -0.77, z: 0, visibility: 1 };
    lm[MP.rightWrist] = { x: -0.18, y: -1.02, z: 0, visibility: 1 };
    const up = mapPoseLandmarks(lm).positions;
    expect(joint(up, J.WristRight)[1]).toBeCloseTo(1.02, 6);
    expect(joint(up, J.WristRight)[0]).toBeCloseTo(-0.18, 6);

    // Turning to their left by 90 degrees: the left hip comes towards the camera (-z), the right goes away.
    // Turning to their left brings their right hip towards the camera (-z).
    const turned = tPoseFacingCamera().map((l) => ({ ...l, x: -l.z, z: l.x }));
    const p = mapPoseLandmarks(turned).positions;
    const heading = headingOf(bodyFrame(p));
    // Facing +Z and turning left (counter-clockwise seen from above) faces +X: heading +90 degrees.
    expect(heading).toBeCloseTo(Math.PI / 2, 6);
    expect(joint(p, J.HipRight)[2]).toBeCloseTo(0.09, 6);
    expect(joint(p, J.HipLeft)[0]).toBeCloseTo(0, 6);
  });

  it('derives the joints MediaPipe lacks as documented', () => {
    const lm = tPoseFacingCamera();
    const p = mapPoseLandmarks(lm).positions;
    const mpToWorld = (i: number): Vec3 => [lm[i]!.x, -lm[i]!.y, -lm[i]!.z];
    const mid = (a: Vec3, b: Vec3): Vec3 => [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2];
    const lerp = (a: Vec3, b: Vec3, t: number): Vec3 => [
      a[0] + t * (b[0] - a[0]),
      a[1] + t * (b[1] - a[1]),
      a[2] + t * (b[2] - a[2]),
    ];
    const close = (got: Vec3, want: Vec3): void => got.forEach((v, k) => expect(v).toBeCloseTo(want[k]!, 6));
    // Facing the camera upright, "along the spine" is +Y.
    const hips = mid(mpToWorld(MP.leftHip), mpToWorld(MP.rightHip));
    hips[1] += HIP_DROP * 0.09;
    const sh = mid(mpToWorld(MP.leftShoulder), mpToWorld(MP.rightShoulder));
    sh[1] += SHOULDER_DROP * 0.18;
    const head = mid(mpToWorld(MP.leftEar), mpToWorld(MP.rightEar));
    close(joint(p, J.SpineBase), hips);
    close(joint(p, J.SpineShoulder), sh);
    close(joint(p, J.Head), head);
    close(joint(p, J.SpineMid), lerp(hips, sh, SPINE_MID_AT));
    // Neck on the trunk line above SpineShoulder (the one joint definition), not towards the head.
    close(joint(p, J.Neck), lerp(hips, sh, 1 + NECK_PER_TRUNK));
    const w = mpToWorld(MP.leftWrist);
    const k = mid(mpToWorld(MP.leftIndex), mpToWorld(MP.leftPinky));
    close(joint(p, J.HandLeft), lerp(w, k, HAND_AT));
    close(joint(p, J.HandTipLeft), lerp(w, k, HAND_TIP_AT));
    close(joint(p, J.ThumbLeft), mpToWorld(MP.leftThumb));
    close(joint(p, J.FootRight), lerp(mpToWorld(MP.rightAnkle), mpToWorld(MP.rightFootIndex), FOOT_AT));
    // The derived spine points keep the proportions of our rest skeleton.
    expect(SPINE_MID_AT).toBeCloseTo(
      DEFAULT_BONE_LENGTH[J.SpineMid]! / (DEFAULT_BONE_LENGTH[J.SpineMid]! + DEFAULT_BONE_LENGTH[J.SpineShoulder]!),
      12,
    );
  });
});

describe('mapPoseLandmarks: confidence', () => {
  it('is visibility x presence, and a derived joint takes its weakest source', () => {
    const lm = tPoseFacingCamera();
    lm[MP.leftElbow] = { ...lm[MP.leftElbow]!, visibility: 0.5, presence: 0.5 };
    lm[MP.leftPinky] = { ...lm[MP.leftPinky]!, visibility: 0.2 };
    lm[MP.rightEar] = { ...lm[MP.rightEar]!, visibility: 0.1, presence: 0.9 };
    const { confidence } = mapPoseLandmarks(lm);
    expect(confidence[J.ElbowLeft]).toBeCloseTo(0.25, 6);
    expect(confidence[J.HandLeft]).toBeCloseTo(0.2, 6);
    expect(confidence[J.HandTipLeft]).toBeCloseTo(0.2, 6);
    expect(confidence[J.WristLeft]).toBeCloseTo(0.99, 6);
    expect(confidence[J.Head]).toBeCloseTo(0.09, 6);
    // Neck is placed from the trunk (the joint definition), so a faint ear does not make it uncertain.
    expect(confidence[J.Neck]).toBeCloseTo(0.99, 6);
    expect(confidence[J.ShoulderRight]).toBeCloseTo(0.99, 6);
    expect(landmarkConfidence({ x: 0, y: 0, z: 0 })).toBe(1);
    expect(landmarkConfidence({ x: 0, y: 0, z: 0, visibility: 1.4, presence: -2 })).toBe(0);
  });
});

describe('mapPoseLandmarks: round trip', () => {
  it('positions -> landmarks -> positions -> encodePose gives back the pose', () => {
    const rng = new Random(7);
    const rand = (): number => rng.next();
    // The rules put HandTip on the wrist-hand line at HAND_TIP_AT / HAND_AT of the hand's length, and
    // SpineMid and Neck on the trunk line (the joint definition): poses with those bones straight map back exactly.
    const lengths = DEFAULT_BONE_LENGTH.slice();
    lengths[J.HandTipLeft] = lengths[J.HandTipRight] = lengths[J.HandLeft]! * (HAND_TIP_AT / HAND_AT - 1);
    lengths[J.SpineMid] = 0.3;
    lengths[J.SpineShoulder] = 0.3 * (1 / SPINE_MID_AT - 1);
    lengths[J.Neck] = NECK_PER_TRUNK * (lengths[J.SpineMid]! + lengths[J.SpineShoulder]!);
    // The hips and shoulders hang at their rest slopes (the raise of SpineBase and SpineShoulder assumes it).
    const straight = new Set([
      J.SpineShoulder,
      J.Neck,
      J.HandTipLeft,
      J.HandTipRight,
      J.HipLeft,
      J.HipRight,
      J.ShoulderLeft,
      J.ShoulderRight,
    ]);
    for (let trial = 0; trial < 20; trial++) {
      const f = new Float64Array(FEATURE_SIZE);
      for (let j = 0; j < JOINT_COUNT; j++) {
        if (straight.has(j)) continue;
        // The spine bends sideways only relative to the hips (bodyFrame takes "up" from it), and the
        // root's tilt has no turn about Y (that is the heading's).
        for (let k = j === J.SpineMid ? 2 : 0; k < 3; k++) {
          if (j === J.SpineBase && k === 1) continue;
          f[j * 3 + k] = (rand() - 0.5) * (j === J.SpineBase ? 0.4 : 1.2);
        }
      }
      const root = { position: [0.1, 0.95, -0.2] as Vec3, heading: (rand() - 0.5) * 2 };
      const pos = decodePose(f, root, lengths);
      const mapped = mapPoseLandmarks(landmarksFromSkeleton(pos));
      // The module's own inverse (benchmarks use it) lands on the same joints.
      const viaModule = mapPoseLandmarks(landmarksFromSkeleton(pos));
      for (let i = 0; i < FEATURE_SIZE; i++) expect(viaModule.positions[i]).toBeCloseTo(pos[i]!, 5);
      for (let i = 0; i < FEATURE_SIZE; i++) expect(mapped.positions[i]).toBeCloseTo(pos[i]!, 5);
      // Same positions, same features: the live input encodes exactly as a recording of that pose would.
      const want = new Float64Array(FEATURE_SIZE);
      const wantRoot = encodePose(pos, want);
      const back = new Float64Array(FEATURE_SIZE);
      const r = encodePose(mapped.positions, back);
      expect(r.heading).toBeCloseTo(wantRoot.heading, 4);
      for (let k = 0; k < 3; k++) expect(r.position[k]).toBeCloseTo(root.position[k]!, 5);
      for (let i = 0; i < FEATURE_SIZE; i++) expect(back[i], `feature ${i}`).toBeCloseTo(want[i]!, 3);
      // Every landmark seen; the hand tips, placed past the knuckles, are never more than placed.
      const placed = (j: number): boolean => j === J.HandTipLeft || j === J.HandTipRight;
      expect(Array.from(mapped.confidence)).toEqual(
        Array.from({ length: JOINT_COUNT }, (_, j) => (placed(j) ? PLACED_CONFIDENCE : 1)),
      );
    }
  });

  it('reuses the output arrays it is given', () => {
    const out = { positions: new Float32Array(FEATURE_SIZE), confidence: new Float32Array(JOINT_COUNT) };
    const r = mapPoseLandmarks(tPoseFacingCamera(), { out });
    expect(r.positions).toBe(out.positions);
    expect(out.positions[J.WristLeft * 3]).toBeCloseTo(0.7, 6);
  });
});

describe('mapPoseLandmarks: sideways root and bad input', () => {
  it("moves the whole body sideways by the hips' offset from the image centre, in metres", () => {
    const world = tPoseFacingCamera();
    const image = world.map(() => ({ x: 0.5, y: 0.5, z: 0, visibility: 1 }));
    // Hips three quarters across a 4:3 image; shoulders 0.3 image heights above them.
    image[MP.leftHip] = image[MP.rightHip] = { x: 0.75, y: 0.6, z: 0, visibility: 1 };
    image[MP.leftShoulder] = image[MP.rightShoulder] = { x: 0.75, y: 0.3, z: 0, visibility: 1 };
    const still = mapPoseLandmarks(world).positions;
    const moved = mapPoseLandmarks(world, { image, aspect: 4 / 3 }).positions;
    // Torso 0.5 m long and 0.3 heights = 0.225 widths tall: 0.25 widths right of centre = 0.5 * 0.25 / 0.225 m.
    const dx = (0.5 * 0.25) / 0.225;
    for (let j = 0; j < JOINT_COUNT; j++) {
      expect(moved[j * 3]! - still[j * 3]!).toBeCloseTo(dx, 5);
      expect(moved[j * 3 + 1]).toBe(still[j * 3 + 1]);
      expect(moved[j * 3 + 2]).toBe(still[j * 3 + 2]);
    }
    // Right of the image centre is the performer's left: +X.
    expect(dx).toBeGreaterThan(0);
  });

  it('throws DecorumError naming the field for a wrong count or a non-finite value', () => {
    expect(() => mapPoseLandmarks(tPoseFacingCamera().slice(0, 32), { frame: 4 })).toThrow(DecorumError);
    expect(() => mapPoseLandmarks(tPoseFacingCamera().slice(0, 32), { frame: 4 })).toThrow(
      /frame 4.*worldLandmarks.*33/,
    );
    const bad = tPoseFacingCamera();
    bad[MP.leftKnee] = { x: Number.NaN, y: 0, z: 0, visibility: 1 };
    expect(() => mapPoseLandmarks(bad)).toThrow(/worldLandmarks\[25\]/);
  });
});
