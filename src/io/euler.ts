import { multiply, normalizeQuat, type Quat } from '../core/index.js';

export type Axis = 'X' | 'Y' | 'Z';

const DEG = Math.PI / 180;

/** Rotation of `degrees` about one axis. */
export function axisRotation(axis: Axis, degrees: number): Quat {
  const h = (degrees * DEG) / 2;
  const s = Math.sin(h);
  const c = Math.cos(h);
  return axis === 'X' ? [s, 0, 0, c] : axis === 'Y' ? [0, s, 0, c] : [0, 0, s, c];
}

/**
 * BVH rotation channels as listed, e.g. "Zrotation Xrotation Yrotation" = Rz * Rx * Ry: the first listed
 * is the outermost, so a vector is turned about Y first. This is how BVH readers (Blender, Maya,
 * MotionBuilder) apply the CHANNELS line.
 */
export function eulerToQuat(axes: readonly Axis[], degrees: ArrayLike<number>): Quat {
  let q: Quat = [0, 0, 0, 1];
  for (let i = 0; i < axes.length; i++) q = multiply(q, axisRotation(axes[i]!, degrees[i]!));
  return normalizeQuat(q);
}

/**
 * q as Z, X, Y angles in degrees with q = Rz * Rx * Ry (the channel order the BVH writer uses). X is in
 * [-90, 90]; at the poles Y is set to 0.
 */
export function quatToEulerZXY(q: Quat): [number, number, number] {
  const [x, y, z, w] = q;
  const m12 = 2 * (x * y - w * z);
  const m22 = 1 - 2 * (x * x + z * z);
  const m31 = 2 * (x * z - w * y);
  const m32 = 2 * (y * z + w * x);
  const m33 = 1 - 2 * (x * x + y * y);
  const rx = Math.asin(Math.max(-1, Math.min(1, m32)));
  let ry: number;
  let rz: number;
  if (Math.abs(m32) < 0.9999999) {
    ry = Math.atan2(-m31, m33);
    rz = Math.atan2(-m12, m22);
  } else {
    const m11 = 1 - 2 * (y * y + z * z);
    const m21 = 2 * (x * y + w * z);
    ry = 0;
    rz = Math.atan2(m21, m11);
  }
  return [rz / DEG, rx / DEG, ry / DEG];
}

/** The angle equal to `a` (mod 360) nearest to `previous`, so exported curves do not jump by 360. */
export const unwrapDegrees = (a: number, previous: number): number => a + 360 * Math.round((previous - a) / 360);
