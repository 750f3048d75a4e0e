import type { Random } from '../core/random.js';
import { J, JOINT_COUNT } from '../core/skeleton/joints.js';
import { DEFAULT_BONE_LENGTH, REST_DIRECTION } from '../core/skeleton/rest.js';
import { clamp } from './curves.js';

/**
 * A synthetic performer: body size and proportions, handedness and movement style. Everything a real
 * sensor would see differ between two people is drawn here, once per recording.
 *
 * Floor convention (the generator's room frame): the floor is y = 0. Standing straight, SpineBase is at
 * `standHeight` = ankle height + shin + thigh + the hip joints' drop below SpineBase, about 0.53 x body
 * height (0.94 m for 1.78 m); relaxed knees put it 5-12 mm lower. The ankle joints sit `ankleHeight`
 * (about 7.5 cm) above the floor and the Foot joints about 3.5 cm above it.
 */
export interface Performer {
  /** Standing height, floor to crown, metres. */
  height: number;
  /** Bone lengths indexed by child joint (0 for the root). */
  boneLength: Float64Array;
  handedness: 'left' | 'right';
  /** Multiplies gesture speed (1 = typical; larger is faster). */
  speed: number;
  /** Multiplies gesture amplitude. */
  amplitude: number;
  standHeight: number;
  ankleHeight: number;
  /** Half the distance between the ankles at rest. */
  stanceHalfWidth: number;
  /** Toe-out of each foot, radians. */
  toeOut: number;
  /** One foot ahead of the other at rest (+: the left), metres. */
  stagger: number;
  /** Head size relative to an average adult (face landmarks scale with it). */
  headScale: number;
  style: {
    /** Upper-back rounding, radians (forward). */
    slouch: number;
    /** Habitual head pitch, radians (forward positive). */
    headPitch: number;
    /** Habitual sideways head tilt and turn, radians (real people rarely hold the head square). */
    headRoll: number;
    headYaw: number;
    /** Forward lean of the whole (straight) trunk over the legs, radians, the head kept level. On real Kinect
     * v2 files the thighs point about 8 degrees behind the SpineBase->SpineMid line, the spine itself straight. */
    lean: number;
    /** Habitual toes-down pitch of the feet (the Kinect v2 foot joint sits low and close to the ankle). */
    footPitch: number;
    /** Arm abduction at rest, radians. */
    armAbduct: number;
    /** Elbow flexion at rest, radians (real Kinect v2 files rest at about 20-30 degrees). */
    elbowFlex: number;
    /** Wrist flexion at rest, radians (real Kinect v2 files: about 12-17 degrees). */
    wristFlex: number;
    /** Habitual sideways tilt of the hip line against the (upright) spine, radians: people favour one leg,
     * and the sensor's hip joints are not level either (real Kinect v2 files: up to about 4 degrees). */
    hipTilt: number;
    breathHz: number;
    /** Scales idle sway and fidgeting. */
    restless: number;
  };
}

export interface PerformerOptions {
  height?: number;
  handedness?: 'left' | 'right';
  speed?: number;
  amplitude?: number;
}

export const MIN_HEIGHT = 1.5;
export const MAX_HEIGHT = 1.95;
/** Head joint (centre of the head) to crown, for an average head. */
const HEAD_TOP = 0.11;
const ANKLE_HEIGHT = 0.075;

/** Drop of the hip joint below SpineBase along its rest direction. */
function hipDrop(L: ArrayLike<number>): number {
  const d = REST_DIRECTION[J.HipLeft]!;
  return -d[1] * L[J.HipLeft]!;
}

/** Height of the crown above the floor for a straight standing body with these bone lengths. */
export function standingHeight(L: ArrayLike<number>, headScale: number, ankleHeight: number): number {
  return (
    ankleHeight + L[J.AnkleLeft]! + L[J.KneeLeft]! + hipDrop(L) +
    L[J.SpineMid]! + L[J.SpineShoulder]! + L[J.Neck]! + L[J.Head]! + HEAD_TOP * headScale
  );
}

export function makePerformer(rng: Random, opts: PerformerOptions = {}): Performer {
  const height = clamp(opts.height ?? rng.uniform(MIN_HEIGHT, MAX_HEIGHT), 1.2, 2.2);
  const prop = (sd: number) => clamp(rng.normal(1, sd), 1 - 2.5 * sd, 1 + 2.5 * sd);
  const legs = prop(0.035);
  const torso = prop(0.03);
  const arms = prop(0.035);
  const forearm = prop(0.02);
  const shoulders = prop(0.06);
  const hips = prop(0.07);
  const neck = prop(0.08);
  const headScale = prop(0.04);
  const hands = prop(0.05);
  const feet = prop(0.05);

  const L = new Float64Array(DEFAULT_BONE_LENGTH);
  L[J.SpineMid] = L[J.SpineMid]! * torso;
  L[J.SpineShoulder] = L[J.SpineShoulder]! * torso;
  L[J.Neck] = L[J.Neck]! * neck;
  L[J.Head] = L[J.Head]! * headScale;
  for (const side of ['Left', 'Right'] as const) {
    // A hair of left/right asymmetry, as in real people and in real Kinect bone lengths.
    const asym = () => 1 + clamp(rng.normal(0, 0.008), -0.02, 0.02);
    L[J[`Shoulder${side}`]] = L[J[`Shoulder${side}`]]! * shoulders * asym();
    L[J[`Elbow${side}`]] = L[J[`Elbow${side}`]]! * arms * asym();
    L[J[`Wrist${side}`]] = L[J[`Wrist${side}`]]! * arms * forearm * asym();
    L[J[`Hand${side}`]] = L[J[`Hand${side}`]]! * hands;
    L[J[`HandTip${side}`]] = L[J[`HandTip${side}`]]! * hands;
    L[J[`Thumb${side}`]] = L[J[`Thumb${side}`]]! * hands;
    L[J[`Hip${side}`]] = L[J[`Hip${side}`]]! * hips;
    L[J[`Knee${side}`]] = L[J[`Knee${side}`]]! * legs * asym();
    L[J[`Ankle${side}`]] = L[J[`Ankle${side}`]]! * legs * asym();
    L[J[`Foot${side}`]] = L[J[`Foot${side}`]]! * feet;
  }
  // Scale the whole body so that the crown lands exactly at the drawn height.
  const s = height / standingHeight(L, headScale, ANKLE_HEIGHT);
  for (let j = 0; j < JOINT_COUNT; j++) L[j] = L[j]! * s;
  const ankleHeight = ANKLE_HEIGHT * s;
  const hs = headScale * s;

  const leftHanded = opts.handedness ? opts.handedness === 'left' : rng.chance(0.12);
  const performer: Performer = {
    height,
    boneLength: L,
    handedness: leftHanded ? 'left' : 'right',
    speed: clamp(opts.speed ?? rng.uniform(0.78, 1.3), 0.3, 3),
    amplitude: clamp(opts.amplitude ?? rng.uniform(0.75, 1.2), 0.2, 2),
    standHeight: ankleHeight + L[J.AnkleLeft]! + L[J.KneeLeft]! + hipDrop(L),
    ankleHeight,
    stanceHalfWidth: L[J.HipLeft]! * rng.uniform(0.6, 2.1),
    toeOut: rng.uniform(-0.05, 0.45),
    stagger: 0,
    headScale: hs,
    style: {
      slouch: rng.uniform(-0.02, 0.09),
      headPitch: rng.uniform(-0.12, 0.2),
      headRoll: 0,
      headYaw: 0,
      lean: 0,
      wristFlex: 0.12,
      hipTilt: 0,
      footPitch: 0,
      armAbduct: rng.uniform(0.05, 0.16),
      elbowFlex: rng.uniform(0.15, 0.6),
      breathHz: rng.uniform(0.2, 0.32),
      restless: rng.uniform(0.6, 1.5),
    },
  };
  // Drawn last, so the draws above (and every recording made before they existed) stay as they were.
  performer.style.headRoll = clamp(rng.normal(0, 0.16), -0.45, 0.45);
  performer.style.headYaw = clamp(rng.normal(0, 0.1), -0.25, 0.25);
  performer.stagger = rng.uniform(-0.1, 0.1) * s;
  performer.style.lean = rng.uniform(-0.05, 0.3);
  performer.style.wristFlex = rng.uniform(0.08, 0.45);
  performer.style.hipTilt = clamp(rng.normal(0, 0.05), -0.12, 0.12);
  performer.style.footPitch = rng.uniform(-0.05, 0.4);
  return performer;
}
