import type { Vec3 } from '../math/vec3.js';
import { normalize } from '../math/vec3.js';
import { J, JOINT_COUNT, PARENT } from './joints.js';

/**
 * Rest pose: a T-pose facing +Z (the performer's left is +X), Y up. Each entry is the unit direction of
 * the bone PARENT[j] -> j in its parent's frame at rest. A T-pose keeps every reachable arm and leg pose
 * well away from 180 degrees of swing, where a rotation vector would wrap.
 */
const D: Vec3[] = new Array(JOINT_COUNT).fill(null).map(() => [0, 1, 0] as Vec3);
const set = (j: number, v: Vec3): void => {
  D[j] = normalize(v);
};
set(J.SpineBase, [0, 1, 0]); // unused: the root has no bone
set(J.SpineMid, [0, 1, 0]);
set(J.SpineShoulder, [0, 1, 0]);
set(J.Neck, [0, 1, 0]);
set(J.Head, [0, 1, 0]);
for (const [side, s] of [
  ['Left', 1],
  ['Right', -1],
] as const) {
  set(J[`Shoulder${side}`], [s, -0.15, 0]);
  set(J[`Elbow${side}`], [s, 0, 0]);
  set(J[`Wrist${side}`], [s, 0, 0]);
  set(J[`Hand${side}`], [s, 0, 0]);
  set(J[`HandTip${side}`], [s, 0, 0]);
  set(J[`Thumb${side}`], [s, 0, 1]);
  set(J[`Hip${side}`], [s, -0.6, 0]);
  set(J[`Knee${side}`], [0, -1, 0]);
  set(J[`Ankle${side}`], [0, -1, 0]);
  set(J[`Foot${side}`], [0, -0.3, 1]);
}
export const REST_DIRECTION: readonly Vec3[] = D;

/**
 * Typical adult bone lengths in metres (Kinect v2 style joint placement), used by the generator, the
 * default avatar and wherever a recording's own lengths are not known.
 */
export const DEFAULT_BONE_LENGTH: readonly number[] = (() => {
  const L = new Array<number>(JOINT_COUNT).fill(0);
  L[J.SpineMid] = 0.3;
  L[J.SpineShoulder] = 0.22;
  L[J.Neck] = 0.07;
  L[J.Head] = 0.14;
  for (const side of ['Left', 'Right'] as const) {
    L[J[`Shoulder${side}`]] = 0.18;
    L[J[`Elbow${side}`]] = 0.27;
    L[J[`Wrist${side}`]] = 0.25;
    L[J[`Hand${side}`]] = 0.07;
    L[J[`HandTip${side}`]] = 0.08;
    L[J[`Thumb${side}`]] = 0.06;
    L[J[`Hip${side}`]] = 0.09;
    L[J[`Knee${side}`]] = 0.42;
    L[J[`Ankle${side}`]] = 0.4;
    L[J[`Foot${side}`]] = 0.13;
  }
  return L;
})();

/** Bones as [parent, child] pairs (24). */
export const BONES: readonly (readonly [number, number])[] = PARENT.flatMap((p, c) =>
  p >= 0 ? [[p, c] as const] : [],
);
