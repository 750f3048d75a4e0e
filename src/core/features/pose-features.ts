import type { Quat } from '../math/quat.js';
import {
  conjugate,
  fromBasis,
  fromRotationVector,
  fromUnitVectors,
  multiply,
  rotate,
  rotationY,
  slerp,
  toRotationVector,
} from '../math/quat.js';
import type { Vec3 } from '../math/vec3.js';
import { cross, normalize, readVec3, sub } from '../math/vec3.js';
import { FEATURE_SIZE, J, JOINT_COUNT, PARENT, TOPOLOGICAL_ORDER } from '../skeleton/joints.js';
import { REST_DIRECTION } from '../skeleton/rest.js';

/**
 * Pose features: the paper's 75 values (25 joints x 3), derived from joint positions alone so that every
 * source, including the webcam, gives the same numbers.
 *
 * - Slot SpineBase holds the root's tilt: the body frame (hips left-right, spine up) with its heading
 *   about world Y removed, so features do not depend on where the performer faces.
 * - Every other slot j holds the local rotation of bone PARENT[j] -> j: the shortest arc, in the parent
 *   bone's frame, from the rest direction to the current direction. Twist is carried down from the body
 *   frame by these shortest arcs (positions say nothing about a bone's own twist), which makes it stable.
 * - Each is a rotation vector (axis * angle). The T-pose rest keeps reachable poses below 180 degrees, so
 *   the vectors are continuous over time.
 * Positions and heading travel beside the features as the RootTransform.
 */
export interface RootTransform {
  /** SpineBase in world metres. */
  position: Vec3;
  /** Rotation of the body about world +Y, radians; 0 when facing +Z. */
  heading: number;
}

/** World rotation of each bone's frame, indexed by child joint (root: the body frame). */
export type BoneFrames = Quat[];

/** Body frame from hips and spine: x towards the performer's left, y up the spine, z forward. */
export function bodyFrame(positions: ArrayLike<number>): Quat {
  const base = readVec3(positions, J.SpineBase);
  let x = normalize(sub(readVec3(positions, J.HipLeft), readVec3(positions, J.HipRight)));
  let up = normalize(sub(readVec3(positions, J.SpineMid), base));
  if (up[0] === 0 && up[1] === 0 && up[2] === 0) up = [0, 1, 0];
  if (x[0] === 0 && x[1] === 0 && x[2] === 0) x = [1, 0, 0];
  let z = normalize(cross(x, up));
  if (z[0] === 0 && z[1] === 0 && z[2] === 0) z = [0, 0, 1];
  const y = cross(z, x);
  return fromBasis(x, normalize(y), z);
}

export function headingOf(frame: Quat): number {
  const fwd = rotate(frame, [0, 0, 1]);
  return Math.atan2(fwd[0], fwd[2]);
}

/**
 * Positions (75 values, world metres) -> features (written to out, 75 values) and the root transform.
 * Bones of zero length (a joint on top of its parent) encode as the rest direction.
 */
export function encodePose(
  positions: ArrayLike<number>,
  out: { [i: number]: number; length: number } = new Float64Array(FEATURE_SIZE),
  frames?: BoneFrames,
): RootTransform {
  const F: Quat[] = frames ?? new Array<Quat>(JOINT_COUNT);
  const root = bodyFrame(positions);
  const heading = headingOf(root);
  const tilt = multiply(rotationY(-heading), root);
  F[J.SpineBase] = root;
  writeRotation(out, J.SpineBase, toRotationVector(tilt));
  for (const j of TOPOLOGICAL_ORDER) {
    const p = PARENT[j]!;
    if (p < 0) continue;
    const d = normalize(sub(readVec3(positions, j), readVec3(positions, p)));
    const Fp = F[p]!;
    let local: Quat;
    if (d[0] === 0 && d[1] === 0 && d[2] === 0) local = [0, 0, 0, 1];
    else local = fromUnitVectors(REST_DIRECTION[j]!, normalize(rotate(conjugate(Fp), d)));
    F[j] = multiply(Fp, local);
    writeRotation(out, j, toRotationVector(local));
  }
  return { position: readVec3(positions, J.SpineBase), heading };
}

/**
 * Forward kinematics: features + root transform + bone lengths (indexed by child joint) -> positions.
 * Optionally fills the world frame of every bone (for the avatar).
 */
export function decodePose(
  features: ArrayLike<number>,
  root: RootTransform,
  boneLength: ArrayLike<number>,
  out: { [i: number]: number; length: number } = new Float64Array(FEATURE_SIZE),
  frames?: BoneFrames,
): typeof out {
  const F: Quat[] = frames ?? new Array<Quat>(JOINT_COUNT);
  F[J.SpineBase] = multiply(rotationY(root.heading), fromRotationVector(readRotation(features, J.SpineBase)));
  writeRotation(out, J.SpineBase, root.position);
  for (const j of TOPOLOGICAL_ORDER) {
    const p = PARENT[j]!;
    if (p < 0) continue;
    const Fj = multiply(F[p]!, fromRotationVector(readRotation(features, j)));
    F[j] = Fj;
    const d = rotate(Fj, REST_DIRECTION[j]!);
    const L = boneLength[j]!;
    const o = p * 3;
    out[j * 3] = out[o]! + d[0] * L;
    out[j * 3 + 1] = out[o + 1]! + d[1] * L;
    out[j * 3 + 2] = out[o + 2]! + d[2] * L;
  }
  return out;
}

const readRotation = (f: ArrayLike<number>, j: number): Vec3 => [f[j * 3]!, f[j * 3 + 1]!, f[j * 3 + 2]!];
function writeRotation(out: { [i: number]: number }, j: number, v: Vec3): void {
  out[j * 3] = v[0];
  out[j * 3 + 1] = v[1];
  out[j * 3 + 2] = v[2];
}

/** Local rotation of joint j in the feature row starting at `offset` (75 values per row). */
export function jointRotation(features: ArrayLike<number>, offset: number, j: number): Quat {
  const o = offset + j * 3;
  return fromRotationVector([features[o]!, features[o + 1]!, features[o + 2]!]);
}

/**
 * The pose u of the way from pose a to pose b (u in [0, 1]): each joint's rotation slerped (a rotation
 * vector lerp would take a wrong path for large rotations), the root position lerped, the heading the
 * short way round. Features go into `out`; the root comes back. The stage's frame interpolation and the
 * bridge over a short gap of nobody (gap-bridge.ts) both move between poses this way.
 */
export function blendPose(
  a: ArrayLike<number>,
  rootA: RootTransform,
  b: ArrayLike<number>,
  rootB: RootTransform,
  u: number,
  out: { [i: number]: number },
): RootTransform {
  for (let j = 0; j < JOINT_COUNT; j++) {
    const v = toRotationVector(
      slerp(fromRotationVector(readRotation(a, j)), fromRotationVector(readRotation(b, j)), u),
    );
    writeRotation(out, j, v);
  }
  const pa = rootA.position;
  const pb = rootB.position;
  let dh = rootB.heading - rootA.heading;
  dh = Math.atan2(Math.sin(dh), Math.cos(dh));
  return {
    position: [pa[0] + (pb[0] - pa[0]) * u, pa[1] + (pb[1] - pa[1]) * u, pa[2] + (pb[2] - pa[2]) * u],
    heading: rootA.heading + dh * u,
  };
}
