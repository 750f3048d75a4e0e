/** Plain 3-vectors as tuples: small, allocation-light enough for per-frame work, and easy to read. */
export type Vec3 = [number, number, number];

export const vec3 = (x = 0, y = 0, z = 0): Vec3 => [x, y, z];
export const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
export const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
export const length = (a: Vec3): number => Math.sqrt(dot(a, a));
export const distance = (a: Vec3, b: Vec3): number => length(sub(a, b));

/** Unit vector; a zero vector stays zero (callers decide what a degenerate bone means). */
export function normalize(a: Vec3): Vec3 {
  const l = length(a);
  return l > 1e-12 ? [a[0] / l, a[1] / l, a[2] / l] : [0, 0, 0];
}

export function readVec3(arr: ArrayLike<number>, joint: number): Vec3 {
  const o = joint * 3;
  return [arr[o]!, arr[o + 1]!, arr[o + 2]!];
}

export function writeVec3(arr: { [i: number]: number }, joint: number, v: Vec3): void {
  const o = joint * 3;
  arr[o] = v[0];
  arr[o + 1] = v[1];
  arr[o + 2] = v[2];
}
