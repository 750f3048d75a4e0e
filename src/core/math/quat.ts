import type { Vec3 } from './vec3.js';

/** Unit quaternion [x, y, z, w] (three.js order; Azure/NTU files are converted on read). */
export type Quat = [number, number, number, number];

export const IDENTITY: Readonly<Quat> = [0, 0, 0, 1];
export const identity = (): Quat => [0, 0, 0, 1];

export function multiply(a: Quat, b: Quat): Quat {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

export const conjugate = (q: Quat): Quat => [-q[0], -q[1], -q[2], q[3]];

export function normalizeQuat(q: Quat): Quat {
  const l = Math.hypot(q[0], q[1], q[2], q[3]);
  return l > 1e-12 ? [q[0] / l, q[1] / l, q[2] / l, q[3] / l] : identity();
}

export function rotate(q: Quat, v: Vec3): Vec3 {
  // v' = v + 2w(u x v) + 2 u x (u x v), u = vector part
  const [x, y, z, w] = q;
  const tx = 2 * (y * v[2] - z * v[1]);
  const ty = 2 * (z * v[0] - x * v[2]);
  const tz = 2 * (x * v[1] - y * v[0]);
  return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
}

export function fromAxisAngle(axis: Vec3, angle: number): Quat {
  const s = Math.sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}

/**
 * Shortest-arc rotation taking unit vector a onto unit vector b. Anti-parallel input has no unique
 * answer; we pick an axis perpendicular to a so the result is still a valid rotation.
 */
export function fromUnitVectors(a: Vec3, b: Vec3): Quat {
  const d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  if (d < -1 + 1e-10) {
    const axis: Vec3 = Math.abs(a[0]) < 0.9 ? [0, -a[2], a[1]] : [-a[1], a[0], 0];
    const l = Math.hypot(axis[0], axis[1], axis[2]);
    return [axis[0] / l, axis[1] / l, axis[2] / l, 0];
  }
  const c: Vec3 = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  return normalizeQuat([c[0], c[1], c[2], 1 + d]);
}

/** Rotation whose columns are the given orthonormal axes (world-from-local). */
export function fromBasis(x: Vec3, y: Vec3, z: Vec3): Quat {
  const m00 = x[0],
    m01 = y[0],
    m02 = z[0];
  const m10 = x[1],
    m11 = y[1],
    m12 = z[1];
  const m20 = x[2],
    m21 = y[2],
    m22 = z[2];
  const tr = m00 + m11 + m22;
  let q: Quat;
  if (tr > 0) {
    const s = 0.5 / Math.sqrt(tr + 1);
    q = [(m21 - m12) * s, (m02 - m20) * s, (m10 - m01) * s, 0.25 / s];
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    q = [0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s];
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    q = [(m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s];
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    q = [(m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s];
  }
  return normalizeQuat(q);
}

/** Rotation vector (axis * angle, angle in [0, pi]) of q; the hemisphere w >= 0 is chosen. */
export function toRotationVector(q: Quat): Vec3 {
  let [x, y, z, w] = q;
  if (w < 0) {
    x = -x;
    y = -y;
    z = -z;
    w = -w;
  }
  const s = Math.sqrt(x * x + y * y + z * z);
  if (s < 1e-12) return [2 * x, 2 * y, 2 * z];
  const angle = 2 * Math.atan2(s, w);
  const k = angle / s;
  return [x * k, y * k, z * k];
}

export function fromRotationVector(v: Vec3): Quat {
  const angle = Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (angle < 1e-12) return normalizeQuat([v[0] / 2, v[1] / 2, v[2] / 2, 1]);
  const s = Math.sin(angle / 2) / angle;
  return [v[0] * s, v[1] * s, v[2] * s, Math.cos(angle / 2)];
}

/** Rotation about world +Y by angle (radians). */
export const rotationY = (angle: number): Quat => [0, Math.sin(angle / 2), 0, Math.cos(angle / 2)];

export function slerp(a: Quat, b: Quat, t: number): Quat {
  let [bx, by, bz, bw] = b;
  let d = a[0] * bx + a[1] * by + a[2] * bz + a[3] * bw;
  if (d < 0) {
    bx = -bx;
    by = -by;
    bz = -bz;
    bw = -bw;
    d = -d;
  }
  if (d > 0.9995) {
    return normalizeQuat([
      a[0] + (bx - a[0]) * t,
      a[1] + (by - a[1]) * t,
      a[2] + (bz - a[2]) * t,
      a[3] + (bw - a[3]) * t,
    ]);
  }
  const th = Math.acos(d);
  const s = Math.sin(th);
  const wa = Math.sin((1 - t) * th) / s;
  const wb = Math.sin(t * th) / s;
  return [a[0] * wa + bx * wb, a[1] * wa + by * wb, a[2] * wa + bz * wb, a[3] * wa + bw * wb];
}

/** Angle (radians) of the rotation between two unit quaternions. */
export function angleBetween(a: Quat, b: Quat): number {
  const d = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2 * Math.acos(Math.min(1, d));
}

const QA = new Float64Array(4);
const QB = new Float64Array(4);

/** fromRotationVector of a[o..o+2] into q, without allocating (the same numbers). */
function rotationVectorInto(a: ArrayLike<number>, o: number, q: Float64Array): void {
  const x = a[o]!;
  const y = a[o + 1]!;
  const z = a[o + 2]!;
  const angle = Math.sqrt(x * x + y * y + z * z);
  if (angle < 1e-12) {
    const l = Math.hypot(x / 2, y / 2, z / 2, 1);
    q[0] = x / 2 / l;
    q[1] = y / 2 / l;
    q[2] = z / 2 / l;
    q[3] = 1 / l;
    return;
  }
  const s = Math.sin(angle / 2) / angle;
  q[0] = x * s;
  q[1] = y * s;
  q[2] = z * s;
  q[3] = Math.cos(angle / 2);
}

/**
 * angleBetween(fromRotationVector(a[oa..]), fromRotationVector(b[ob..])), the same number without
 * allocating: per-frame speeds of every joint over a whole segment library.
 */
export function rotationVectorAngle(a: ArrayLike<number>, oa: number, b: ArrayLike<number>, ob: number): number {
  rotationVectorInto(a, oa, QA);
  rotationVectorInto(b, ob, QB);
  const d = Math.abs(QA[0]! * QB[0]! + QA[1]! * QB[1]! + QA[2]! * QB[2]! + QA[3]! * QB[3]!);
  return 2 * Math.acos(Math.min(1, d));
}
