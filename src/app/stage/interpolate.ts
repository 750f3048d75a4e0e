import { blendPose, FEATURE_SIZE } from '../../core/index.js';
import type { AvatarPose } from '../avatar/avatar-types.js';

/**
 * The pose between two 30 fps frames at t in [0, 1], for rendering at the display's rate (blendPose: each
 * joint's rotation slerped, the root lerped, the heading the short way round). `out` is reused when given.
 */
export function interpolatePose(a: AvatarPose, b: AvatarPose, t: number, out?: AvatarPose): AvatarPose {
  const u = Math.min(1, Math.max(0, t));
  const features = out?.features ?? new Float32Array(FEATURE_SIZE);
  const root = blendPose(a.features, a.root, b.features, b.root, u, features);
  const result: AvatarPose = out ?? { features, root };
  result.features = features;
  result.root = root;
  const bl = u < 0.5 ? a.boneLengths : b.boneLengths;
  if (bl) result.boneLengths = bl;
  else delete result.boneLengths;
  return result;
}
