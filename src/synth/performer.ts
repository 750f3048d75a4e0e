import { DEFAULT_BONE_LENGTH, J, JOINT_COUNT, type Random, REST_DIRECTION } from '../core/index.js';
import { clamp } from './curves.js';

/**
 * Named movement styles, one per performer: how big, fast and upright they move and where they hold
 * their hands and feet. Every behaviour (polite or not) reads the performer's style through `speed`,
 * `amplitude`, `style` and `manner`, so a tired performer bows, waves and idles tiredly.
 */
export const MOVEMENT_STYLES = ['neutral', 'energetic', 'tired', 'feminine', 'masculine', 'elderly'] as const;
export type MovementStyle = (typeof MOVEMENT_STYLES)[number];

/** How wide the feet stand: together (ankles ~6-10 cm apart), about hip width, or wide. */
export type StanceWidth = 'together' | 'hip' | 'wide';

/** What the style does to behaviours and to the idle layer (beyond speed and amplitude). */
export interface Manner {
  /** Multiplies bow depths. */
  bowDepth: number;
  /** Multiplies how far gesturing hands go out to the side (talking, waving, guiding). */
  spread: number;
  /** Raises (+) or lowers hands held in front of the body (clasped, talking), metres for a 1.78 m body. */
  handHeight: number;
  /** Chance of clasping the hands for a bow. */
  claspBow: number;
  /** Multiplies the hip drop and sideways shift of weight shifts. */
  hipSway: number;
  /** Multiplies the changing head tilts (listening). */
  headTilt: number;
  /** Share of a head tilt seen at the Neck joint (the rest at the Head), as real sensors place it. */
  neckShare: number;
  /** Mean seconds between stance changes (steps and shifts of the feet). */
  stanceChange: number;
  /** Relative chances of each stance width. */
  stanceWidth: Record<StanceWidth, number>;
  /** Chance that a stance has one foot ahead of the other. */
  staggerChance: number;
  /** Chance that a stance rests on one leg (hip dropped on the other side, that knee bent). */
  oneLegChance: number;
  /** Extra bend of both knees, metres the hips sink (elderly, tired). */
  kneeBend: number;
}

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
  /** Half the distance between the ankles in the home stance (the idle layer changes stance now and then). */
  stanceHalfWidth: number;
  /** Toe-out of each foot in the home stance, radians. */
  toeOut: number;
  /** One foot ahead of the other in the home stance (+: the left), metres. */
  stagger: number;
  /** Head size relative to an average adult (face landmarks scale with it). */
  headScale: number;
  /** The named movement style, drawn per performer. */
  movement: MovementStyle;
  manner: Manner;
  style: {
    /** Upper-back rounding, radians (forward; -0.05 to 0.25 across styles). The head is lifted back
     * towards level for most of it (forward head posture). */
    slouch: number;
    /** Habitual head pitch, radians (forward positive). */
    headPitch: number;
    /** Habitual forward pitch of the neck (head carried forward), radians. */
    neckPitch: number;
    /** Forward inclination of the whole trunk at the hips (stooping), radians; the eyes stay about level. */
    stoop: number;
    /** Habitual sideways lean of the trunk over the pelvis, radians (+: towards the performer's right). */
    trunkRoll: number;
    /** Habitual twist of the upper trunk, radians. */
    trunkYaw: number;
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
  /** Movement style (default: drawn). */
  movement?: MovementStyle;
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
    ankleHeight +
    L[J.AnkleLeft]! +
    L[J.KneeLeft]! +
    hipDrop(L) +
    L[J.SpineMid]! +
    L[J.SpineShoulder]! +
    L[J.Neck]! +
    L[J.Head]! +
    HEAD_TOP * headScale
  );
}

interface StyleDraw {
  speed: number;
  amplitude: number;
  slouch: number;
  headPitch: number;
  neckPitch: number;
  stoop: number;
  lean: number;
  armAbduct: [number, number];
  elbowFlex: [number, number];
  restless: number;
  stanceHalf: [number, number];
  toeOut: [number, number];
  manner: Manner;
}

/** Relative chances of the styles. */
const STYLE_WEIGHT: Record<MovementStyle, number> = {
  neutral: 0.26,
  energetic: 0.15,
  tired: 0.15,
  feminine: 0.16,
  masculine: 0.16,
  elderly: 0.12,
};

/** The style's parameters, drawn from rng (ranges per style). */
function drawStyle(rng: Random, name: MovementStyle): StyleDraw {
  const u = (lo: number, hi: number) => rng.uniform(lo, hi);
  const manner = (o: Partial<Manner>): Manner => ({
    bowDepth: u(0.9, 1.1),
    spread: u(0.9, 1.1),
    handHeight: u(-0.02, 0.02),
    claspBow: 0.45,
    hipSway: u(0.8, 1.3),
    headTilt: u(0.7, 1.2),
    neckShare: u(0.25, 0.6),
    stanceChange: u(10, 30),
    stanceWidth: { together: 0.2, hip: 0.55, wide: 0.25 },
    staggerChance: 0.3,
    oneLegChance: 0.35,
    kneeBend: u(0, 0.004),
    ...o,
  });
  switch (name) {
    case 'energetic':
      return {
        speed: u(1.15, 1.35),
        amplitude: u(1.15, 1.35),
        slouch: u(-0.05, 0.05),
        headPitch: u(-0.12, 0.08),
        neckPitch: u(-0.04, 0.04),
        stoop: u(-0.02, 0.02),
        lean: u(-0.05, 0.15),
        armAbduct: [0.06, 0.16],
        elbowFlex: [0.15, 0.5],
        restless: u(1.1, 1.6),
        stanceHalf: [0.8, 2.4],
        toeOut: [0, 0.4],
        manner: manner({
          bowDepth: u(1.0, 1.15),
          spread: u(1.1, 1.3),
          stanceChange: u(7, 18),
          oneLegChance: 0.25,
          stanceWidth: { together: 0.15, hip: 0.5, wide: 0.35 },
        }),
      };
    case 'tired':
      return {
        speed: u(0.7, 0.85),
        amplitude: u(0.7, 0.85),
        slouch: u(0.1, 0.22),
        headPitch: u(0.02, 0.2),
        neckPitch: u(0.02, 0.12),
        stoop: u(0, 0.07),
        lean: u(0, 0.25),
        armAbduct: [0.03, 0.1],
        elbowFlex: [0.1, 0.4],
        restless: u(0.6, 1.2),
        stanceHalf: [0.7, 2.2],
        toeOut: [0, 0.45],
        manner: manner({
          bowDepth: u(0.8, 0.95),
          spread: u(0.8, 0.95),
          handHeight: u(-0.04, 0),
          claspBow: 0.35,
          kneeBend: u(0.002, 0.007),
          oneLegChance: 0.6,
          stanceChange: u(8, 22),
          stanceWidth: { together: 0.15, hip: 0.5, wide: 0.35 },
        }),
      };
    case 'feminine':
      return {
        speed: u(0.95, 1.12),
        amplitude: u(0.85, 1.02),
        slouch: u(-0.04, 0.08),
        headPitch: u(-0.1, 0.15),
        neckPitch: u(-0.03, 0.06),
        stoop: u(-0.02, 0.03),
        lean: u(-0.05, 0.2),
        armAbduct: [0.03, 0.09],
        elbowFlex: [0.25, 0.7],
        restless: u(0.7, 1.4),
        stanceHalf: [0.45, 1.3],
        toeOut: [0.05, 0.5],
        manner: manner({
          spread: u(0.75, 0.92),
          handHeight: u(0.02, 0.06),
          claspBow: 0.7,
          hipSway: u(1.5, 2.3),
          headTilt: u(1.1, 1.6),
          staggerChance: 0.5,
          oneLegChance: 0.45,
          stanceWidth: { together: 0.55, hip: 0.4, wide: 0.05 },
        }),
      };
    case 'masculine':
      return {
        speed: u(0.88, 1.08),
        amplitude: u(1.0, 1.2),
        slouch: u(-0.03, 0.1),
        headPitch: u(-0.12, 0.15),
        neckPitch: u(-0.03, 0.06),
        stoop: u(-0.02, 0.04),
        lean: u(-0.05, 0.25),
        armAbduct: [0.1, 0.22],
        elbowFlex: [0.15, 0.5],
        restless: u(0.6, 1.3),
        stanceHalf: [1.1, 2.6],
        toeOut: [0.1, 0.55],
        manner: manner({
          spread: u(1.1, 1.35),
          handHeight: u(-0.06, -0.01),
          claspBow: 0.3,
          hipSway: u(0.5, 0.85),
          headTilt: u(0.5, 0.9),
          staggerChance: 0.25,
          oneLegChance: 0.25,
          stanceWidth: { together: 0.05, hip: 0.45, wide: 0.5 },
        }),
      };
    case 'elderly':
      return {
        speed: u(0.6, 0.78),
        amplitude: u(0.7, 0.85),
        slouch: u(0.15, 0.25),
        headPitch: u(0, 0.15),
        neckPitch: u(0.08, 0.18),
        stoop: u(0.06, 0.16),
        lean: u(-0.05, 0.2),
        armAbduct: [0.06, 0.16],
        elbowFlex: [0.25, 0.6],
        restless: u(0.5, 1.0),
        stanceHalf: [0.9, 2.3],
        toeOut: [0.1, 0.5],
        manner: manner({
          bowDepth: u(0.65, 0.85),
          spread: u(0.85, 1.0),
          kneeBend: u(0.003, 0.01),
          stanceChange: u(15, 40),
          oneLegChance: 0.2,
          stanceWidth: { together: 0.1, hip: 0.5, wide: 0.4 },
        }),
      };
    default:
      return {
        speed: 1,
        amplitude: 1,
        slouch: u(-0.02, 0.12),
        headPitch: u(-0.12, 0.2),
        neckPitch: u(-0.03, 0.08),
        stoop: u(-0.02, 0.04),
        lean: u(-0.05, 0.3),
        armAbduct: [0.05, 0.16],
        elbowFlex: [0.15, 0.6],
        restless: u(0.6, 1.5),
        stanceHalf: [0.6, 2.1],
        toeOut: [-0.02, 0.45],
        manner: manner({}),
      };
  }
}

function pickStyle(rng: Random): MovementStyle {
  let x = rng.next() * MOVEMENT_STYLES.reduce((a, k) => a + STYLE_WEIGHT[k], 0);
  for (const k of MOVEMENT_STYLES) {
    x -= STYLE_WEIGHT[k];
    if (x < 0) return k;
  }
  return 'neutral';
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
  const movement = opts.movement ?? pickStyle(rng);
  const d = drawStyle(rng, movement);
  const performer: Performer = {
    height,
    boneLength: L,
    handedness: leftHanded ? 'left' : 'right',
    speed: clamp(opts.speed ?? rng.uniform(0.82, 1.25) * d.speed, 0.3, 3),
    amplitude: clamp(opts.amplitude ?? rng.uniform(0.8, 1.15) * d.amplitude, 0.2, 2),
    standHeight: ankleHeight + L[J.AnkleLeft]! + L[J.KneeLeft]! + hipDrop(L),
    ankleHeight,
    stanceHalfWidth: L[J.HipLeft]! * rng.uniform(d.stanceHalf[0], d.stanceHalf[1]),
    toeOut: rng.uniform(d.toeOut[0], d.toeOut[1]),
    stagger: 0,
    headScale: hs,
    movement,
    manner: d.manner,
    style: {
      slouch: d.slouch,
      headPitch: d.headPitch,
      neckPitch: d.neckPitch,
      stoop: d.stoop,
      headRoll: clamp(rng.normal(0, 0.06), -0.12, 0.12),
      headYaw: clamp(rng.normal(0, 0.1), -0.25, 0.25),
      trunkRoll: clamp(rng.normal(0, 0.03), -0.07, 0.07),
      trunkYaw: clamp(rng.normal(0, 0.04), -0.1, 0.1),
      lean: d.lean,
      wristFlex: rng.uniform(0.08, 0.45),
      hipTilt: clamp(rng.normal(0, 0.05), -0.12, 0.12),
      footPitch: rng.uniform(-0.05, 0.4),
      armAbduct: rng.uniform(d.armAbduct[0], d.armAbduct[1]),
      elbowFlex: rng.uniform(d.elbowFlex[0], d.elbowFlex[1]),
      breathHz: rng.uniform(0.2, 0.32),
      restless: d.restless,
    },
  };
  // Home stance: feet together sometimes, one foot ahead sometimes (never crossed: see MIN_ANKLE_GAP).
  const w = performer.manner.stanceWidth;
  const together = rng.chance(w.together / (w.together + w.hip + w.wide));
  if (together) performer.stanceHalfWidth = rng.uniform(0.03, 0.05) * s;
  performer.stagger =
    (rng.chance(performer.manner.staggerChance)
      ? rng.pick([-1, 1]) * rng.uniform(0.1, 0.25)
      : rng.uniform(-0.04, 0.04)) * s;
  return performer;
}
