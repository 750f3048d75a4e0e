import { FEATURE_SIZE, J } from '../../core/skeleton/joints.js';
import type { AvatarPose } from '../avatar/types.js';

/**
 * A few poses written directly as features (local rotation vectors relative to the T-pose), for the
 * stage's first frame before any pose arrives and for the dev page. Axes: +X the performer's left,
 * +Y up, +Z forward; rotating about -Z lowers the left arm, about +X bends the spine forward.
 */
function pose(set: (f: Float32Array) => void): AvatarPose {
  const features = new Float32Array(FEATURE_SIZE);
  set(features);
  return { features, root: { position: [0, 0.95, 0], heading: 0 } };
}

const put = (f: Float32Array, j: number, x: number, y: number, z: number): void => {
  f[j * 3] = x;
  f[j * 3 + 1] = y;
  f[j * 3 + 2] = z;
};

export const tPose = (): AvatarPose => pose(() => {});

/** Standing relaxed: arms down with a slight bend at the elbows, hands a little forward. */
export const armsDownPose = (): AvatarPose => pose((f) => {
  put(f, J.ElbowLeft, 0.06, 0, -1.32);
  put(f, J.ElbowRight, 0.06, 0, 1.32);
  put(f, J.WristLeft, 0, -0.22, 0);
  put(f, J.WristRight, 0, 0.22, 0);
  put(f, J.HandLeft, 0, -0.1, -0.1);
  put(f, J.HandRight, 0, 0.1, 0.1);
});

/** A polite bow of about 35 degrees, hands together in front. */
export const bowPose = (): AvatarPose => pose((f) => {
  put(f, J.SpineMid, 0.32, 0, 0);
  put(f, J.SpineShoulder, 0.22, 0, 0);
  put(f, J.Head, 0.12, 0, 0);
  put(f, J.ElbowLeft, 0.35, -0.1, -1.2);
  put(f, J.ElbowRight, 0.35, 0.1, 1.2);
  put(f, J.WristLeft, 0, -0.9, 0);
  put(f, J.WristRight, 0, 0.9, 0);
});

/** A wave with the right hand: upper arm out, forearm up. */
export const wavePose = (): AvatarPose => pose((f) => {
  put(f, J.ElbowLeft, 0.06, 0, -1.32);
  put(f, J.WristLeft, 0, -0.22, 0);
  put(f, J.ElbowRight, 0, 0.3, 0.35);
  put(f, J.WristRight, 0, 0, -1.7);
  put(f, J.Head, 0, 0, -0.08);
});

/** Right knee raised: thigh forward and up, shin hanging down (a step onto a stair). */
export const kneeUpPose = (): AvatarPose => pose((f) => {
  put(f, J.ElbowLeft, 0.06, 0, -1.32);
  put(f, J.ElbowRight, 0.06, 0, 1.32);
  put(f, J.WristLeft, 0, -0.22, 0);
  put(f, J.WristRight, 0, 0.22, 0);
  put(f, J.KneeRight, -1.2, 0, 0);
  put(f, J.AnkleRight, 1.1, 0, 0);
});
