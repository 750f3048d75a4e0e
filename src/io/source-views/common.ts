import {
  add,
  bodyFrame,
  cross,
  dot,
  emptyRecording,
  J,
  JOINT_COUNT,
  normalize,
  type Quat,
  readVec3,
  type Recording,
  rotate,
  scale,
  sub,
  type Vec3,
} from '../../core/index.js';
import { readRecording } from '../read-recording.js';

/** What every view shares: reading a written text back, frame alignment, a few pose helpers. */

/** Text chunks as the byte stream readRecording takes, so a long file is never one string. */
export async function* utf8Stream(chunks: Iterable<string>): AsyncGenerator<Uint8Array> {
  const enc = new TextEncoder();
  let pending = '';
  for (const c of chunks) {
    pending += c;
    if (pending.length >= 1 << 20) {
      yield enc.encode(pending);
      pending = '';
    }
  }
  if (pending) yield enc.encode(pending);
}

/** The name a view's virtual file gets (messages, info.source of the read-back recording). */
export const viewName = (rec: Recording, view: string): string => `${rec.info.source ?? 'recording'} (as ${view})`;

/**
 * A written text back through the one reader path (readRecording: format detection, the format's
 * reader, resampling, the joint definition), with the input's frame count and source kept.
 */
export async function readBack(input: Recording, view: string, chunks: Iterable<string>): Promise<Recording> {
  const name = viewName(input, view);
  const out = await readRecording({ name, data: utf8Stream(chunks) });
  const aligned = alignFrames(input, out);
  aligned.info = { ...out.info, source: input.info.source, warnings: [...out.info.warnings] };
  return aligned;
}

/**
 * Puts the read-back frames on the input's frames: the first frame with a body in each is the same
 * instant (a KinectReader CSV starts at the first tracked frame), so output frame k is input frame
 * k + shift. Same frame count and fps as the input; frames outside the read-back are "no body".
 */
export function alignFrames(input: Recording, out: Recording): Recording {
  const first = (r: Recording): number => r.present.indexOf(1);
  const shift = first(input) - first(out);
  if (shift === 0 && out.frameCount === input.frameCount) return out;
  const rec = emptyRecording(input.frameCount, out.info, input.fps);
  rec.timestamps.set(input.timestamps);
  const P = JOINT_COUNT * 3;
  for (let f = 0; f < input.frameCount; f++) {
    const k = f - shift;
    if (k < 0 || k >= out.frameCount) continue;
    rec.present[f] = out.present[k]!;
    rec.positions.set(out.positions.subarray(k * P, (k + 1) * P), f * P);
    rec.confidence.set(out.confidence.subarray(k * JOINT_COUNT, (k + 1) * JOINT_COUNT), f * JOINT_COUNT);
  }
  return rec;
}

/** Frames without a body in the input become "no body" again (for writers that hold the last pose). */
export function restoreAbsence(input: Recording, rec: Recording): void {
  const P = JOINT_COUNT * 3;
  for (let f = 0; f < rec.frameCount; f++) {
    if (input.present[f]) continue;
    rec.present[f] = 0;
    rec.positions.fill(0, f * P, (f + 1) * P);
    rec.confidence.fill(0, f * JOINT_COUNT, (f + 1) * JOINT_COUNT);
  }
}

/** Index of the tracked frame nearest to each frame (itself when tracked); -1 everywhere without any. */
export function nearestTracked(rec: Recording): Int32Array {
  const out = new Int32Array(rec.frameCount).fill(-1);
  let last = -1;
  for (let f = 0; f < rec.frameCount; f++) {
    if (rec.present[f]) last = f;
    out[f] = last;
  }
  let next = -1;
  for (let f = rec.frameCount - 1; f >= 0; f--) {
    if (rec.present[f]) next = f;
    const prev = out[f]!;
    if (prev < 0 || (next >= 0 && next - f < f - prev)) out[f] = next;
  }
  return out;
}

export const lerp = (a: Vec3, b: Vec3, t: number): Vec3 => add(a, scale(sub(b, a), t));

/** One pose's joints, with the frames the views place their points in. */
export class Pose {
  constructor(readonly p: ArrayLike<number>) {}
  at(j: number): Vec3 {
    return readVec3(this.p, j);
  }
  /** Body frame (pose-features.ts): x the performer's left (hip line), y up the spine, z forward. */
  body(): Quat {
    return bodyFrame(this.p);
  }
  forward(): Vec3 {
    return rotate(this.body(), [0, 0, 1]);
  }
  /**
   * The head's frame: up = Neck -> Head, left = the shoulder line made perpendicular to it, forward =
   * left x up (a right-handed frame like the body's: x left, y up, z forward).
   */
  headAxes(): { left: Vec3; up: Vec3; forward: Vec3 } {
    let up = normalize(sub(this.at(J.Head), this.at(J.Neck)));
    if (!up[0] && !up[1] && !up[2]) up = [0, 1, 0];
    const across = sub(this.at(J.ShoulderLeft), this.at(J.ShoulderRight));
    let left = normalize(sub(across, scale(up, dot(across, up))));
    if (!left[0] && !left[1] && !left[2]) left = rotate(this.body(), [1, 0, 0]);
    return { left, up, forward: normalize(cross(left, up)) };
  }
  /**
   * A point on the smooth trunk curve through SpineBase (t = 0), SpineMid (t = tMid) and SpineShoulder
   * (t = 1): quadratic (Lagrange) through the three, so a bent spine bends the curve and a straight one
   * gives the straight line.
   */
  trunk(t: number, tMid: number): Vec3 {
    const b = this.at(J.SpineBase);
    const m = this.at(J.SpineMid);
    const s = this.at(J.SpineShoulder);
    const l0 = ((t - tMid) * (t - 1)) / tMid;
    const l1 = (t * (t - 1)) / (tMid * (tMid - 1));
    const l2 = (t * (t - tMid)) / (1 - tMid);
    return add(add(scale(b, l0), scale(m, l1)), scale(s, l2));
  }
}

/** SpineMid's place on the trunk at rest (its fraction of SpineBase -> SpineShoulder), the curve's middle node. */
export function spineMidAt(pose: Pose): number {
  const b = pose.at(J.SpineBase);
  const m = pose.at(J.SpineMid);
  const s = pose.at(J.SpineShoulder);
  const lo = Math.hypot(...sub(m, b));
  const hi = Math.hypot(...sub(s, m));
  const t = lo + hi > 1e-9 ? lo / (lo + hi) : 0.5;
  return Math.min(0.9, Math.max(0.1, t));
}
