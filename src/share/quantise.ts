import {
  cross,
  dot,
  fromRotationVector,
  J,
  JOINT_COUNT,
  multiply,
  normalize,
  PARENT,
  type Quat,
  REST_DIRECTION,
  rotate,
  toRotationVector,
  type Vec3,
} from '../core/index.js';

/**
 * How link format v1 turns pose features into small integers, and back. Never change these numbers: old
 * links must decode to the same recording forever (a new format version gets new constants).
 *
 * The aim is that encodePose of the DECODED positions gives back the decoded features, so the bound
 * below holds for what the receiver's pipeline computes, not just for the numbers in the link:
 * - A bone's feature is the shortest arc from its rest direction r, so its axis is perpendicular to r:
 *   two numbers (its coordinates in a fixed basis e1, e2 perpendicular to r) carry it, and the decoded
 *   rotation has no twist, so re-encoding the decoded positions gives the same rotation back.
 * - The root tilt (heading removed) keeps the body's forward axis in the Y-Z plane: it is Rx(alpha)Rz(beta),
 *   two angles.
 * - The hips define the body frame (its x axis is HipLeft - HipRight), so with one bone length per clip
 *   the frame would turn whenever the tracker's hip lengths wobble (measured: up to 6 degrees on real
 *   Kinect clips). Instead the left hip travels as its offset in the body frame and the right hip as the
 *   hip width along that frame's x axis: the decoded hips give back exactly the decoded frame.
 * Each rotation coordinate is rounded to ROTATION_STEP, an error of at most STEP/2 in each of two
 * perpendicular directions. For a bone, the rotation vector moves by at most STEP/sqrt(2), and rotations
 * are never further apart than their rotation vectors; for the tilt, two perpendicular rotations of at
 * most STEP/2 compose to at most STEP/sqrt(2) (spherical Pythagoras). So every decoded rotation is within
 * STEP/sqrt(2) = 0.486 degrees of the original; the hips, from 0.2 mm offsets, within about 0.3 degrees.
 */
export const ROTATION_STEP = 0.012; // radians
/** Heading: 8192 steps a turn (0.044 degrees; keeps joints within ~1 mm at arm's length). */
export const HEADING_STEPS = 8192;
export const HEADING_STEP = (2 * Math.PI) / HEADING_STEPS;
/** Root position in millimetres. */
export const POSITION_STEP = 0.001;
/** Hip offsets and hip width, metres per step. */
export const HIP_STEP = 0.0002;
/** Bone lengths in tenths of a millimetre. */
export const BONE_STEP = 0.0001;
/** Tracking confidence in 1/240 (exact for 0, 1/2, 1/3, 1/4 ... the values readers produce). */
export const CONFIDENCE_STEPS = 240;
/**
 * Decoded positions are snapped to a 2^-20 m (~1 micrometre) grid before they become float32, so a
 * last-bit difference in Math.sin between JavaScript engines almost never shows in the recording.
 */
export const POSITION_GRID = 2 ** 20;

/** Basis (e1, e2) perpendicular to each bone's rest direction; for the root, unused. */
export const SWING_BASIS: readonly (readonly [Vec3, Vec3])[] = REST_DIRECTION.map((r) => {
  // Helper axis: the world axis least aligned with r, so the cross product is well conditioned.
  const a = [Math.abs(r[0]), Math.abs(r[1]), Math.abs(r[2])];
  const helper: Vec3 = a[0]! <= a[1]! && a[0]! <= a[2]! ? [1, 0, 0] : a[1]! <= a[2]! ? [0, 1, 0] : [0, 0, 1];
  const e1 = normalize(cross(r, helper));
  const e2 = normalize(cross(r, e1));
  return [e1, e2] as const;
});

/** Bones carried as two swing coordinates: all but the root and the two hips. */
export const SWING_BONES: readonly number[] = Array.from({ length: JOINT_COUNT }, (_, j) => j).filter(
  (j) => PARENT[j]! >= 0 && j !== J.HipLeft && j !== J.HipRight,
);
/** Bones whose length is stored once per clip (the hips' lengths travel with every frame). */
export const FIXED_LENGTH_BONES = SWING_BONES;

/**
 * Channels per present frame: root x, y, z, heading, tilt alpha, tilt beta, left hip offset x, y, z in
 * the body frame, hip width, then two per swing bone.
 */
export const CHANNELS = 10 + 2 * SWING_BONES.length;

const rotX = (a: number): Quat => [Math.sin(a / 2), 0, 0, Math.cos(a / 2)];
const rotZ = (a: number): Quat => [0, 0, Math.sin(a / 2), Math.cos(a / 2)];

/** Root tilt rotation vector -> (alpha, beta) with tilt = Rx(alpha) Rz(beta). */
export function tiltAngles(tilt: Vec3): [number, number] {
  const q = fromRotationVector(tilt);
  const f = rotate(q, [0, 0, 1]);
  const alpha = Math.atan2(-f[1], f[2]);
  const rest = multiply(rotX(-alpha), q); // a rotation about z (up to rounding)
  const s = rest[3] < 0 ? -1 : 1;
  const beta = 2 * Math.atan2(s * rest[2], s * rest[3]);
  return [alpha, beta];
}

export function tiltVector(alpha: number, beta: number): Vec3 {
  return toRotationVector(multiply(rotX(alpha), rotZ(beta)));
}

/** Bone feature (rotation vector, axis perpendicular to rest) -> its two swing coordinates. */
export function swingCoords(j: number, v: Vec3): [number, number] {
  const [e1, e2] = SWING_BASIS[j]!;
  return [dot(v, e1), dot(v, e2)];
}

export function swingVector(j: number, a: number, b: number): Vec3 {
  const [e1, e2] = SWING_BASIS[j]!;
  return [a * e1[0] + b * e2[0], a * e1[1] + b * e2[1], a * e1[2] + b * e2[2]];
}

/** Nearest heading step k' = k + m * HEADING_STEPS to prev, so heading does not jump at +-pi. */
export function unwrapHeading(k: number, prev: number): number {
  const d = k - prev;
  const m = Math.round(d / HEADING_STEPS);
  return k - m * HEADING_STEPS;
}

export function snapPosition(x: number): number {
  return Math.fround(Math.round(x * POSITION_GRID) / POSITION_GRID);
}
