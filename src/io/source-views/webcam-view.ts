import {
  add,
  cross,
  dot,
  emptyRecording,
  FEATURE_SIZE,
  J,
  JOINT_COUNT,
  normalize,
  Random,
  type Recording,
  scale,
  sub,
  type Vec3,
} from '../../core/index.js';
import type { LandmarkLike, MappedPose } from '../mediapipe-landmarks.js';
import { FOOT_AT, HAND_AT, HAND_TIP_AT, mapPoseLandmarks, MP, MP_LANDMARK_COUNT } from '../mediapipe-landmarks.js';
import { Pose } from './common.js';

export interface WebcamViewOptions {
  /** Gaussian landmark noise (correlated over frames), metres sd along the camera's depth axis (true: DEFAULT_DEPTH_NOISE_M);
   * off by default. Across the image the sd is WEBCAM.lateralNoise of it. */
  depthNoise?: number | boolean;
  /** Seed of the noise (src/core/random.ts); default 1. */
  seed?: number;
}

/** The depth noise `depthNoise: true` gives: 3 cm sd, about what BlazePose's world z scatters by (its
 * frame-to-frame correlation: WEBCAM.noiseCorrelation). */
export const DEFAULT_DEPTH_NOISE_M = 0.03;

/**
 * The virtual webcam and the landmark placements (metres). Head frame: Pose.headAxes (left, up,
 * forward; Head = the centre of the skull).
 */
export const WEBCAM = {
  /** Camera 2.5 m in front of the performer's median SpineBase, 0.4 m above it (a screen-top webcam at
   * standing chest height), looking along world -Z at them: MediaPipe's axes are then world's turned half
   * about X, exactly the turn mapPoseLandmarks undoes. */
  distance: 2.5,
  height: 0.4,
  /** 640 x 480, 60 degrees across (focal length in image widths: 0.5 / tan 30 degrees). */
  aspect: 4 / 3,
  focal: 0.5 / Math.tan(Math.PI / 6),
  /** Ears at the head's sides, 15 cm apart: their midpoint is the head centre, as the mapping reads it. */
  earHalfWidth: 0.075,
  /** Nose 10 cm in front of the head centre, 1 cm below. [left, up, forward] */
  nose: [0, -0.01, 0.1] as Vec3,
  /** Eyes: inner / centre / outer 1.5, 3.2, 4.5 cm from the midline, 3.5 cm up, 8.5 cm forward. */
  eyes: [0.015, 0.032, 0.045] as const,
  eyeUp: 0.035,
  eyeForward: 0.085,
  /** Mouth corners 2.5 cm from the midline, 4 cm below, 8 cm forward. */
  mouth: [0.025, -0.04, 0.08] as Vec3,
  /** Index and pinky knuckles 2 cm either side of the knuckle midpoint, across the palm (index towards the thumb). */
  knuckleHalfSpread: 0.02,
  /** Heel 6 cm behind the ankle and 5 cm below it. */
  heelBack: 0.06,
  heelDown: 0.05,
  /** Across-the-image noise sd as a fraction of the depth sd (BlazePose sees x, y much better than z). */
  lateralNoise: 0.2,
  /** Frame-to-frame correlation of each landmark's noise (0: independent frames). The Pose Landmarker
   * smooths landmarks in video mode, so its error wanders; trained with 0.9 (about 0.3 s to forget),
   * validation nose-scratch recall fell from 0.82 to 0.68 (MODEL_CARD.md, design choices), so the
   * released models train and are measured with independent noise. */
  noiseCorrelation: 0,
} as const;

/**
 * BlazePose's 33 world landmarks (MediaPipe's axes: x image right, y down, z away from the camera,
 * origin between the hips, metres) for one pose of our skeleton (world metres). Each is placed so the
 * live view's mapping (mapPoseLandmarks) gives the joint back where it copies or derives it:
 * - shoulders, elbows, wrists, thumbs, hips, knees, ankles: copied (the mapping copies them; SpineBase and
 *   the trunk points it derives from hips and shoulders, so a neutral pose comes back as it was);
 * - ears at the head's sides (their midpoint is Head); eyes, nose, mouth in front of the head;
 * - index / pinky: the knuckle midpoint K that best gives back both Hand = w + HAND_AT (K - w) and
 *   HandTip = w + HAND_TIP_AT (K - w) (least squares), spread across the palm towards the thumb;
 * - foot index = ankle + (Foot - ankle) / FOOT_AT; the heel behind and below the ankle.
 */
export function landmarksOf(pos: ArrayLike<number>, origin: Vec3 | null = null): Vec3[] {
  const W = WEBCAM;
  const pose = new Pose(pos);
  const lm = new Array<Vec3>(MP_LANDMARK_COUNT);
  const put = (i: number, v: Vec3): void => {
    lm[i] = v;
  };
  const h = pose.headAxes();
  const head = pose.at(J.Head);
  const inHead = (l: number, u: number, f: number): Vec3 =>
    add(add(add(head, scale(h.left, l)), scale(h.up, u)), scale(h.forward, f));
  put(MP.leftEar, inHead(W.earHalfWidth, 0, 0));
  put(MP.rightEar, inHead(-W.earHalfWidth, 0, 0));
  put(MP.nose, inHead(W.nose[0], W.nose[1], W.nose[2]));
  const eyes = [
    [MP.leftEyeInner, MP.leftEye, MP.leftEyeOuter],
    [MP.rightEyeInner, MP.rightEye, MP.rightEyeOuter],
  ] as const;
  for (const [s, side] of [
    [1, 0],
    [-1, 1],
  ] as const) {
    eyes[side].forEach((i, k) => put(i, inHead(s * W.eyes[k]!, W.eyeUp, W.eyeForward)));
    put(side === 0 ? MP.mouthLeft : MP.mouthRight, inHead(s * W.mouth[0], W.mouth[1], W.mouth[2]));
  }
  for (const [side, o] of [
    ['Left', 0],
    ['Right', 1],
  ] as const) {
    for (const [lmi, j] of [
      [MP.leftShoulder, J[`Shoulder${side}`]],
      [MP.leftElbow, J[`Elbow${side}`]],
      [MP.leftWrist, J[`Wrist${side}`]],
      [MP.leftThumb, J[`Thumb${side}`]],
      [MP.leftHip, J[`Hip${side}`]],
      [MP.leftKnee, J[`Knee${side}`]],
      [MP.leftAnkle, J[`Ankle${side}`]],
    ] as const)
      put(lmi + o, pose.at(j));
    const w = pose.at(J[`Wrist${side}`]);
    const a = sub(pose.at(J[`Hand${side}`]), w);
    const b = sub(pose.at(J[`HandTip${side}`]), w);
    // argmin_v |HAND_AT v - a|^2 + |HAND_TIP_AT v - b|^2
    const v = scale(add(scale(a, HAND_AT), scale(b, HAND_TIP_AT)), 1 / (HAND_AT * HAND_AT + HAND_TIP_AT * HAND_TIP_AT));
    const k = add(w, v);
    const t = sub(pose.at(J[`Thumb${side}`]), w);
    const vn = normalize(v);
    let across = normalize(sub(t, scale(vn, dot(t, vn))));
    if (!across[0] && !across[1] && !across[2]) across = normalize(cross(vn, h.up));
    put(MP.leftIndex + o, add(k, scale(across, W.knuckleHalfSpread)));
    put(MP.leftPinky + o, add(k, scale(across, -W.knuckleHalfSpread)));
    const ankle = pose.at(J[`Ankle${side}`]);
    const toe = add(ankle, scale(sub(pose.at(J[`Foot${side}`]), ankle), 1 / FOOT_AT));
    put(MP.leftFootIndex + o, toe);
    const fwd = sub(toe, ankle);
    fwd[1] = 0;
    const back = normalize(fwd);
    put(MP.leftHeel + o, add(ankle, [-back[0] * W.heelBack, -W.heelDown, -back[2] * W.heelBack]));
  }
  // World -> MediaPipe's axes (the half turn about X), about the hips' midpoint (or `origin`).
  const o = origin ?? scale(add(pose.at(J.HipLeft), pose.at(J.HipRight)), 0.5);
  return lm.map((p) => [p[0] - o[0], -(p[1] - o[1]), -(p[2] - o[2])] as Vec3);
}

/**
 * The recording as the live webcam view would see it: BlazePose world landmarks (landmarksOf), with
 * optional seeded noise mostly along the camera's depth axis, and the normalised image landmarks of a
 * virtual camera (WEBCAM) for the sideways root, mapped back to our joints by the live view's own
 * function (mapPoseLandmarks). As live: Y and Z are about the hips' midpoint (a single camera measures
 * neither height nor depth of the root), X is the hips' offset from the camera's axis; visibility 1.
 * Frames without a body stay without one (no detection).
 */
export function asWebcam(rec: Recording, options: WebcamViewOptions = {}): Recording {
  const W = WEBCAM;
  const sd =
    options.depthNoise === true
      ? DEFAULT_DEPTH_NOISE_M
      : typeof options.depthNoise === 'number'
        ? options.depthNoise
        : 0;
  if (!(sd >= 0) || !Number.isFinite(sd))
    throw new RangeError(`depthNoise must be a finite number of metres >= 0, got ${options.depthNoise}`);
  const rng = new Random(options.seed ?? 1);
  const out = emptyRecording(
    rec.frameCount,
    {
      format: 'webcam',
      source: rec.info.source,
      bodiesSeen: rec.info.bodyChosen === null ? [] : ['0'],
      bodyChosen: rec.info.bodyChosen === null ? null : '0',
      sourceFps: rec.fps,
      resampled: false,
      warnings: sd > 0 ? [`webcam view with ${sd} m depth noise (seed ${options.seed ?? 1})`] : [],
    },
    rec.fps,
  );
  out.timestamps.set(rec.timestamps);

  // The camera: in front of the performer's median SpineBase (world), looking along -Z.
  const xs: number[] = [];
  const ys: number[] = [];
  const zs: number[] = [];
  for (let f = 0; f < rec.frameCount; f++) {
    if (!rec.present[f]) continue;
    xs.push(rec.positions[f * FEATURE_SIZE]!);
    ys.push(rec.positions[f * FEATURE_SIZE + 1]!);
    zs.push(rec.positions[f * FEATURE_SIZE + 2]!);
  }
  const med = (v: number[]): number => (v.length ? [...v].sort((a, b) => a - b)[v.length >> 1]! : 0);
  const camera: Vec3 = [med(xs), med(ys) + W.height, med(zs) + W.distance];

  const world: LandmarkLike[] = Array.from({ length: MP_LANDMARK_COUNT }, () => ({ x: 0, y: 0, z: 0, visibility: 1 }));
  const image: LandmarkLike[] = Array.from({ length: MP_LANDMARK_COUNT }, () => ({ x: 0, y: 0, z: 0, visibility: 1 }));
  const mapped: MappedPose = { positions: new Float32Array(FEATURE_SIZE), confidence: new Float32Array(JOINT_COUNT) };
  const noise = new Float64Array(MP_LANDMARK_COUNT * 3);
  let started = false;
  for (let f = 0; f < rec.frameCount; f++) {
    if (!rec.present[f]) continue;
    const pos = rec.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE);
    const lm = landmarksOf(pos);
    const cam = landmarksOf(pos, camera);
    if (sd > 0) {
      // AR(1) per landmark and axis, stationary sd as stated (sd * lateralNoise across, sd along depth).
      const rho = W.noiseCorrelation;
      const fresh = Math.sqrt(1 - rho * rho);
      lm.forEach((p, i) => {
        for (let k = 0; k < 3; k++) {
          const s = k === 2 ? sd : sd * W.lateralNoise;
          const e = noise[i * 3 + k]!;
          noise[i * 3 + k] = started ? rho * e + fresh * rng.normal(0, s) : rng.normal(0, s);
          p[k] = p[k]! + noise[i * 3 + k]!;
        }
      });
      started = true;
      // BlazePose's world origin is always the hips' midpoint.
      const c = scale(add(lm[MP.leftHip]!, lm[MP.rightHip]!), 0.5);
      for (const p of lm) {
        p[0] -= c[0];
        p[1] -= c[1];
        p[2] -= c[2];
      }
    }
    for (let i = 0; i < MP_LANDMARK_COUNT; i++) {
      const p = lm[i]!;
      world[i]!.x = p[0];
      world[i]!.y = p[1];
      world[i]!.z = p[2];
      // Pinhole projection (camera axes), normalised: x in image widths, y in image heights.
      const q = cam[i]!;
      const z = Math.max(q[2], 0.1);
      image[i]!.x = 0.5 + (W.focal * q[0]) / z;
      image[i]!.y = 0.5 + (W.focal * W.aspect * q[1]) / z;
      image[i]!.z = 0;
    }
    mapPoseLandmarks(world, { image, aspect: W.aspect, out: mapped, frame: f });
    out.present[f] = 1;
    out.positions.set(mapped.positions, f * FEATURE_SIZE);
    out.confidence.set(mapped.confidence, f * JOINT_COUNT);
  }
  return out;
}
