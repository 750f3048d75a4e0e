import { FEATURE_SIZE, J } from '../../core/index.js';
import type { AvatarPose } from '../avatar/avatar-types.js';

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
export const armsDownPose = (): AvatarPose =>
  pose((f) => {
    put(f, J.ElbowLeft, 0.06, 0, -1.32);
    put(f, J.ElbowRight, 0.06, 0, 1.32);
    put(f, J.WristLeft, 0, -0.22, 0);
    put(f, J.WristRight, 0, 0.22, 0);
    put(f, J.HandLeft, 0, -0.1, -0.1);
    put(f, J.HandRight, 0, 0.1, 0.1);
  });

/** A polite bow of about 35 degrees, hands together in front. */
export const bowPose = (): AvatarPose =>
  pose((f) => {
    put(f, J.SpineMid, 0.32, 0, 0);
    put(f, J.SpineShoulder, 0.22, 0, 0);
    put(f, J.Head, 0.12, 0, 0);
    put(f, J.ElbowLeft, 0.35, -0.1, -1.2);
    put(f, J.ElbowRight, 0.35, 0.1, 1.2);
    put(f, J.WristLeft, 0, -0.9, 0);
    put(f, J.WristRight, 0, 0.9, 0);
  });

/** A wave with the right hand: upper arm out, forearm up. */
export const wavePose = (): AvatarPose =>
  pose((f) => {
    put(f, J.ElbowLeft, 0.06, 0, -1.32);
    put(f, J.WristLeft, 0, -0.22, 0);
    put(f, J.ElbowRight, 0, 0.3, 0.35);
    put(f, J.WristRight, 0, 0, -1.7);
    put(f, J.Head, 0, 0, -0.08);
  });

/** Right knee raised: thigh forward and up, shin hanging down (a step onto a stair). */
export const kneeUpPose = (): AvatarPose =>
  pose((f) => {
    put(f, J.ElbowLeft, 0.06, 0, -1.32);
    put(f, J.ElbowRight, 0.06, 0, 1.32);
    put(f, J.WristLeft, 0, -0.22, 0);
    put(f, J.WristRight, 0, 0.22, 0);
    put(f, J.KneeRight, -1.2, 0, 0);
    put(f, J.AnkleRight, 1.1, 0, 0);
  });

/**
 * A stand-in idle motion, written out rather than taken from the library: the stage plays it from the
 * first frame, while the models, the pose estimator or a recording's scores are still loading, so the
 * avatar is never a frozen figure on an empty stage (the library's idle motion takes over with the first
 * scored frame). Relaxed standing with slow breathing, a small weight shift and the head looking about;
 * `t` in seconds. Writes into `into` when given.
 */
export function idlePose(t: number, into: AvatarPose = armsDownPose()): AvatarPose {
  const f = into.features;
  f.fill(0);
  const w = (period: number, phase = 0): number => Math.sin((2 * Math.PI * t) / period + phase);
  const breath = w(4.2);
  put(f, J.SpineBase, 0, 0, 0.012 * w(7.3));
  put(f, J.SpineMid, 0.02 + 0.012 * breath, 0, -0.01 * w(7.3));
  put(f, J.SpineShoulder, 0.01 * w(4.2, 0.6), 0, 0);
  put(f, J.Head, 0.03 * w(6.5, 1), 0.09 * w(9.1), 0.015 * w(11));
  put(f, J.ElbowLeft, 0.06 + 0.02 * w(5.3), 0, -1.32 + 0.025 * breath);
  put(f, J.ElbowRight, 0.06 + 0.02 * w(5.9, 2), 0, 1.32 - 0.025 * breath);
  put(f, J.WristLeft, 0.04 * w(5.3, 0.4), -0.22, 0);
  put(f, J.WristRight, 0.04 * w(5.9, 2.4), 0.22, 0);
  put(f, J.HandLeft, 0, -0.1, -0.1);
  put(f, J.HandRight, 0, 0.1, 0.1);
  into.root = { position: [0.015 * w(7.3), 0.95, 0], heading: 0.05 * w(13) };
  return into;
}
