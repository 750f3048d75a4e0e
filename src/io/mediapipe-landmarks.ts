import { applyJointDefinition, DecorumError, FEATURE_SIZE, J, JOINT_COUNT, PLACED_CONFIDENCE } from '../core/index.js';

/**
 * MediaPipe Pose Landmarker (BlazePose, 33 landmarks) -> our 25 Kinect v2 joints. Pure: the live
 * worker calls it on every detection, the tests call it on hand-made landmark sets.
 *
 * Axes. `worldLandmarks` are metres with the origin between the hips and the image's axes: +x towards
 * the image's right, +y down, +z away from the camera (a performer facing the camera faces -z). The
 * camera image is not mirrored, so the performer's left (landmarks 11, 13, ...) is on the image's right,
 * +x. World (docs/architecture.md): Y up, facing +Z, left at +X. That is a half turn about X:
 * world = (x, -y, -z), the same turn the Azure Kinect reader makes (src/io/azure-joints.ts).
 *
 * Joints. Straight copies: Shoulder 11/12, Elbow 13/14, Wrist 15/16, Thumb 21/22, Hip 23/24, Knee 25/26,
 * Ankle 27/28. Derived (MediaPipe has no such point):
 * - SpineBase     = midpoint of the hips (23, 24), BlazePose's world origin, raised along the spine by
 *                   0.6 x half the hip width by the joint definition (below), as for every source: our
 *                   rest skeleton hangs the hip joints below SpineBase at that slope.
 * - Head          = midpoint of the ears (7, 8): the centre of the skull, where Kinect puts Head.
 * - SpineShoulder, SpineMid, Neck: placed by the one joint definition every source gets
 *                   (src/core/skeleton/joint-definition.ts): SpineShoulder above the shoulders' midpoint,
 *                   SpineMid on the trunk line, Neck on the trunk line above SpineShoulder, so a head tilt
 *                   is a Head rotation here as on Kinect v2 (never a Neck one, as the ear line would make it).
 * - Hand          = wrist + 0.75 * (K - wrist), K = midpoint of index (19/20) and pinky (17/18): those
 *                   two sit at the knuckles, Kinect's Hand is mid-palm.
 * - HandTip       = wrist + 1.6 * (K - wrist): past the knuckles by Kinect's hand-to-tip proportion
 *                   (MediaPipe Pose has no fingertips, so finger curl is not seen): a placed joint, its
 *                   confidence at most PLACED_CONFIDENCE, so no contact is read from it.
 * - Foot          = ankle + 0.65 * (foot index 31/32 - ankle): the ball of the foot, not the toe tip.
 * Face points (nose, eyes, mouth) and the heels are read only for confidence where noted below.
 *
 * Confidence. Each landmark's visibility times its presence (presence is absent in some builds: then
 * visibility alone); a derived joint takes the lowest of its sources, so it is never more certain than
 * the weakest landmark it is built from.
 *
 * Root. World landmarks always put the hips at the origin, so on their own a performer who walks across
 * the view stays put. With the normalised image landmarks and the image's aspect ratio, the hips' offset
 * from the image centre is turned into metres by the torso's world length over its length in the image
 * and added to X (sideways only: depth from a single camera is not measured).
 */
export interface LandmarkLike {
  x: number;
  y: number;
  z: number;
  visibility?: number;
  presence?: number;
}

export const MP_LANDMARK_COUNT = 33;

/** BlazePose landmark indices. */
export const MP = {
  nose: 0,
  leftEyeInner: 1,
  leftEye: 2,
  leftEyeOuter: 3,
  rightEyeInner: 4,
  rightEye: 5,
  rightEyeOuter: 6,
  leftEar: 7,
  rightEar: 8,
  mouthLeft: 9,
  mouthRight: 10,
  leftShoulder: 11,
  rightShoulder: 12,
  leftElbow: 13,
  rightElbow: 14,
  leftWrist: 15,
  rightWrist: 16,
  leftPinky: 17,
  rightPinky: 18,
  leftIndex: 19,
  rightIndex: 20,
  leftThumb: 21,
  rightThumb: 22,
  leftHip: 23,
  rightHip: 24,
  leftKnee: 25,
  rightKnee: 26,
  leftAnkle: 27,
  rightAnkle: 28,
  leftHeel: 29,
  rightHeel: 30,
  leftFootIndex: 31,
  rightFootIndex: 32,
} as const;

/** Fractions along the derived segments (see the header). */
export const HAND_AT = 0.75;
export const HAND_TIP_AT = 1.6;
export const FOOT_AT = 0.65;

export interface MappedPose {
  /** 75 values, world metres. */
  positions: Float32Array;
  /** 25 values in [0, 1]. */
  confidence: Float32Array;
}

export interface MapOptions {
  /** The same pose's normalised image landmarks (x, y in [0, 1] of the image), for the sideways root. */
  image?: ArrayLike<LandmarkLike> | null;
  /** Image width / height; needed with `image`. */
  aspect?: number;
  /** Where to write (reused across frames); fresh arrays when absent. */
  out?: MappedPose;
  /** Frame number, for error messages. */
  frame?: number;
}

/** One pose's world landmarks (33) -> positions and confidence of our 25 joints. */
export function mapPoseLandmarks(world: ArrayLike<LandmarkLike>, options: MapOptions = {}): MappedPose {
  const frame = options.frame;
  if (world.length !== MP_LANDMARK_COUNT) {
    throw new DecorumError(`needs ${MP_LANDMARK_COUNT} landmarks, got ${world.length}`, {
      frame,
      field: 'worldLandmarks',
    });
  }
  const out = options.out ?? { positions: new Float32Array(FEATURE_SIZE), confidence: new Float32Array(JOINT_COUNT) };
  const pos = out.positions;
  const conf = out.confidence;
  const wx = new Float64Array(MP_LANDMARK_COUNT);
  const wy = new Float64Array(MP_LANDMARK_COUNT);
  const wz = new Float64Array(MP_LANDMARK_COUNT);
  const wc = new Float64Array(MP_LANDMARK_COUNT);
  for (let i = 0; i < MP_LANDMARK_COUNT; i++) {
    const l = world[i]!;
    if (!Number.isFinite(l.x) || !Number.isFinite(l.y) || !Number.isFinite(l.z)) {
      throw new DecorumError('not a finite number', { frame, field: `worldLandmarks[${i}]` });
    }
    // The half turn about X: image axes (x right, y down, z away) -> world (Y up, facing +Z).
    wx[i] = l.x;
    wy[i] = -l.y;
    wz[i] = -l.z;
    wc[i] = landmarkConfidence(l);
  }

  const copy = (j: number, i: number): void => {
    pos[j * 3] = wx[i]!;
    pos[j * 3 + 1] = wy[i]!;
    pos[j * 3 + 2] = wz[i]!;
    conf[j] = wc[i]!;
  };
  /** Joint j at a + t * (b - a), where a and b are landmark midpoints [i1, i2] (i1 === i2: one landmark). */
  const along = (j: number, a: readonly [number, number], b: readonly [number, number], t: number): void => {
    for (let k = 0; k < 3; k++) {
      const w = k === 0 ? wx : k === 1 ? wy : wz;
      const pa = 0.5 * (w[a[0]]! + w[a[1]]!);
      const pb = 0.5 * (w[b[0]]! + w[b[1]]!);
      pos[j * 3 + k] = pa + t * (pb - pa);
    }
    conf[j] = Math.min(wc[a[0]]!, wc[a[1]]!, wc[b[0]]!, wc[b[1]]!);
  };

  const hips = [MP.leftHip, MP.rightHip] as const;
  const ears = [MP.leftEar, MP.rightEar] as const;
  // The hips' midpoint for now: the joint definition below raises it above the hip line.
  along(J.SpineBase, hips, hips, 0);
  along(J.Head, ears, ears, 0);

  for (const side of ['Left', 'Right'] as const) {
    const s = side === 'Left' ? 0 : 1;
    const m = (left: number): number => left + s; // right landmarks follow their left ones
    copy(J[`Shoulder${side}`], m(MP.leftShoulder));
    copy(J[`Elbow${side}`], m(MP.leftElbow));
    copy(J[`Wrist${side}`], m(MP.leftWrist));
    copy(J[`Thumb${side}`], m(MP.leftThumb));
    copy(J[`Hip${side}`], m(MP.leftHip));
    copy(J[`Knee${side}`], m(MP.leftKnee));
    copy(J[`Ankle${side}`], m(MP.leftAnkle));
    const wrist = [m(MP.leftWrist), m(MP.leftWrist)] as const;
    const knuckles = [m(MP.leftIndex), m(MP.leftPinky)] as const;
    along(J[`Hand${side}`], wrist, knuckles, HAND_AT);
    along(J[`HandTip${side}`], wrist, knuckles, HAND_TIP_AT);
    // Extrapolated past the knuckles, the tip is placed, not seen: the contact channels leave it out.
    conf[J[`HandTip${side}`]] = Math.min(conf[J[`HandTip${side}`]]!, PLACED_CONFIDENCE);
    const ankle = [m(MP.leftAnkle), m(MP.leftAnkle)] as const;
    const toe = [m(MP.leftFootIndex), m(MP.leftFootIndex)] as const;
    along(J[`Foot${side}`], ankle, toe, FOOT_AT);
  }

  applyJointDefinition(pos, conf);

  const image = options.image;
  if (image) {
    const dx = sidewaysOffset(image, options.aspect ?? 4 / 3, world, frame);
    for (let j = 0; j < JOINT_COUNT; j++) pos[j * 3] = pos[j * 3]! + dx;
  }
  return out;
}

/** visibility x presence, each clamped to [0, 1]; a missing score counts as 1. */
export function landmarkConfidence(l: LandmarkLike): number {
  const v = l.visibility;
  const p = l.presence;
  const c01 = (x: number | undefined): number =>
    x === undefined || !Number.isFinite(x) ? 1 : Math.min(1, Math.max(0, x));
  return c01(v) * c01(p);
}

/**
 * Metres from the image centre to the hips, sideways, in world X (+X = the image's right = the
 * performer's left). Scale: hips-to-shoulders length in world metres over its length in image widths,
 * both between the same landmark midpoints.
 */
export function sidewaysOffset(
  image: ArrayLike<LandmarkLike>,
  aspect: number,
  world: ArrayLike<LandmarkLike>,
  frame?: number,
): number {
  if (image.length !== MP_LANDMARK_COUNT) {
    throw new DecorumError(`needs ${MP_LANDMARK_COUNT} landmarks, got ${image.length}`, { frame, field: 'landmarks' });
  }
  if (!(aspect > 0) || !Number.isFinite(aspect))
    throw new DecorumError('needs a positive aspect ratio', { frame, field: 'aspect' });
  const mid = (set: ArrayLike<LandmarkLike>, a: number, b: number, k: 'x' | 'y' | 'z'): number =>
    0.5 * (set[a]![k] + set[b]![k]);
  const hx = mid(image, MP.leftHip, MP.rightHip, 'x');
  const hy = mid(image, MP.leftHip, MP.rightHip, 'y');
  const sx = mid(image, MP.leftShoulder, MP.rightShoulder, 'x');
  const sy = mid(image, MP.leftShoulder, MP.rightShoulder, 'y');
  if (![hx, hy, sx, sy].every(Number.isFinite)) return 0;
  // Image y is in image heights; one height is 1 / aspect widths.
  const torsoImage = Math.hypot(sx - hx, (sy - hy) / aspect);
  const d = (k: 'x' | 'y' | 'z'): number =>
    mid(world, MP.leftShoulder, MP.rightShoulder, k) - mid(world, MP.leftHip, MP.rightHip, k);
  const torsoWorld = Math.hypot(d('x'), d('y'), d('z'));
  // A torso seen end-on (leaning at the camera) or a degenerate detection says nothing about scale.
  if (torsoImage < 0.02 || !(torsoWorld > 0)) return 0;
  return (hx - 0.5) * (torsoWorld / torsoImage);
}

/**
 * The inverse, for benchmarks and tests: 33 world landmarks (MediaPipe's axes) that map back onto the
 * given 25 joints (exactly, where the pose keeps the hips and shoulders at their rest slopes and the
 * spine, neck and fingers straight, as the rules above assume). Face points and heels are placed, not
 * measured. `visibility` is given to every landmark.
 */
export function landmarksFromSkeleton(positions: ArrayLike<number>, visibility = 1): LandmarkLike[] {
  const lm: LandmarkLike[] = Array.from({ length: MP_LANDMARK_COUNT }, () => ({ x: 0, y: 0, z: 0, visibility }));
  const at = (j: number): [number, number, number] => [positions[j * 3]!, positions[j * 3 + 1]!, positions[j * 3 + 2]!];
  const put = (i: number, v: readonly number[]): void => {
    lm[i] = { x: v[0]!, y: -v[1]!, z: -v[2]!, visibility };
  };
  const plus = (a: readonly number[], b: readonly number[], s = 1): number[] => [
    a[0]! + s * b[0]!,
    a[1]! + s * b[1]!,
    a[2]! + s * b[2]!,
  ];
  const minus = (a: readonly number[], b: readonly number[]): number[] => plus(a, b, -1);
  const unit = (a: readonly number[]): number[] => {
    const n = Math.hypot(a[0]!, a[1]!, a[2]!) || 1;
    return [a[0]! / n, a[1]! / n, a[2]! / n];
  };
  const cross = (a: readonly number[], b: readonly number[]): number[] => [
    a[1]! * b[2]! - a[2]! * b[1]!,
    a[2]! * b[0]! - a[0]! * b[2]!,
    a[0]! * b[1]! - a[1]! * b[0]!,
  ];
  const side = unit(minus(at(J.HipLeft), at(J.HipRight)));
  const up = unit(minus(at(J.Head), at(J.Neck)));
  const forward = unit(cross(side, up));
  put(MP.leftEar, plus(at(J.Head), side, 0.07));
  put(MP.rightEar, plus(at(J.Head), side, -0.07));
  put(MP.nose, plus(at(J.Head), forward, 0.1));
  for (const [i, dx, dy] of [
    [MP.leftEyeInner, 0.015, 0.03],
    [MP.leftEye, 0.03, 0.03],
    [MP.leftEyeOuter, 0.045, 0.03],
    [MP.rightEyeInner, -0.015, 0.03],
    [MP.rightEye, -0.03, 0.03],
    [MP.rightEyeOuter, -0.045, 0.03],
    [MP.mouthLeft, 0.025, -0.04],
    [MP.mouthRight, -0.025, -0.04],
  ] as const) {
    put(i, plus(plus(plus(at(J.Head), forward, 0.08), side, dx), up, dy));
  }
  for (const s of ['Left', 'Right'] as const) {
    const o = s === 'Left' ? 0 : 1;
    put(MP.leftShoulder + o, at(J[`Shoulder${s}`]));
    put(MP.leftElbow + o, at(J[`Elbow${s}`]));
    put(MP.leftWrist + o, at(J[`Wrist${s}`]));
    put(MP.leftThumb + o, at(J[`Thumb${s}`]));
    put(MP.leftHip + o, at(J[`Hip${s}`]));
    put(MP.leftKnee + o, at(J[`Knee${s}`]));
    put(MP.leftAnkle + o, at(J[`Ankle${s}`]));
    const w = at(J[`Wrist${s}`]);
    const k = plus(w, minus(at(J[`Hand${s}`]), w), 1 / HAND_AT);
    const spread = unit(cross(minus(k, w), minus(at(J[`Thumb${s}`]), w)));
    put(MP.leftIndex + o, plus(k, spread, 0.02));
    put(MP.leftPinky + o, plus(k, spread, -0.02));
    const a = at(J[`Ankle${s}`]);
    const toe = plus(a, minus(at(J[`Foot${s}`]), a), 1 / FOOT_AT);
    put(MP.leftFootIndex + o, toe);
    put(MP.leftHeel + o, plus(a, minus(a, toe), 0.3));
  }
  return lm;
}
