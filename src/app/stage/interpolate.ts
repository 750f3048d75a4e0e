import { FEATURE_SIZE, fromRotationVector, JOINT_COUNT, type Quat, slerp, toRotationVector } from '../../core/index.js';
import type { AvatarPose } from '../avatar/avatar-types.js';

/**
 * The pose between two 30 fps frames at t in [0, 1], for rendering at the display's rate. Each joint's
 * rotation is slerped (a rotation vector lerp would take a wrong path for large rotations), the root
 * position is lerped and the heading takes the short way round. `out` is reused when given.
 */
export function interpolatePose(a: AvatarPose, b: AvatarPose, t: number, out?: AvatarPose): AvatarPose {
  const u = Math.min(1, Math.max(0, t));
  const features = out?.features ?? new Float32Array(FEATURE_SIZE);
  for (let j = 0; j < JOINT_COUNT; j++) {
    const qa = fromRotationVector(readRot(a.features, j));
    const qb = fromRotationVector(readRot(b.features, j));
    const v = toRotationVector(slerp(qa, qb, u) as Quat);
    features[j * 3] = v[0];
    features[j * 3 + 1] = v[1];
    features[j * 3 + 2] = v[2];
  }
  const pa = a.root.position;
  const pb = b.root.position;
  let dh = b.root.heading - a.root.heading;
  dh = Math.atan2(Math.sin(dh), Math.cos(dh));
  const root = {
    position: [pa[0] + (pb[0] - pa[0]) * u, pa[1] + (pb[1] - pa[1]) * u, pa[2] + (pb[2] - pa[2]) * u] as [
      number,
      number,
      number,
    ],
    heading: a.root.heading + dh * u,
  };
  const result: AvatarPose = out ?? { features, root };
  result.features = features;
  result.root = root;
  const bl = u < 0.5 ? a.boneLengths : b.boneLengths;
  if (bl) result.boneLengths = bl;
  else delete result.boneLengths;
  return result;
}

const readRot = (f: ArrayLike<number>, j: number): [number, number, number] => [
  f[j * 3]!,
  f[j * 3 + 1]!,
  f[j * 3 + 2]!,
];
