import {
  conjugate,
  decodePose,
  DecorumError,
  emptyRecording,
  encodePose,
  FEATURE_SIZE,
  fromUnitVectors,
  J,
  JOINT_COUNT,
  JOINT_NAMES,
  medianBoneLengths,
  normalize,
  type Quat,
  readVec3,
  type Recording,
  REST_DIRECTION,
  rotate,
  sub,
  toRotationVector,
  type Vec3,
} from '../core/index.js';
import type { ByteReader, ByteWriter } from './bytes.js';
import {
  BONE_STEP,
  CHANNELS,
  CONFIDENCE_STEPS,
  FIXED_LENGTH_BONES,
  HEADING_STEP,
  HIP_STEP,
  POSITION_STEP,
  ROTATION_STEP,
  snapPosition,
  SWING_BONES,
  swingCoords,
  swingVector,
  tiltAngles,
  tiltVector,
  unwrapHeading,
} from './quantise.js';

/**
 * Link format v1, motion section: a clip of a Recording as quantised pose features.
 *
 *   uvar frameCount, uvar fps * 1000
 *   uvar runCount, runCount x uvar run length: alternating runs of present / absent frames, present first
 *   (only when a frame is present) 22 x uvar bone length (FIXED_LENGTH_BONES order), BONE_STEP units
 *   CHANNELS channels (quantise.ts), each: byte predictor (0: previous value, 1: linear extrapolation of
 *     the previous two), then one zig-zag varint residual per present frame
 *   25 confidence channels coded the same way
 *
 * Channel-major order puts similar small residuals next to each other, which deflate rewards.
 */
export const MAX_FRAMES = 36_000; // 20 minutes at 30 fps: ~11 MB of positions at most
const MAX_FPS = 1000;
const MAX_BONE = 50_000; // 5 m
const MAX_ROOT_MM = 100_000; // 100 m from the origin
const MAX_HEADING_STEPS = 1 << 24;
const MAX_ROTATION_STEPS = 1024; // 12 rad, far beyond any rotation vector encodePose makes
const MAX_HIP_STEPS = 10_000; // 2 m

/** Value limit per channel, for the decoder's checks. */
const CHANNEL_LIMIT: readonly number[] = [
  MAX_ROOT_MM,
  MAX_ROOT_MM,
  MAX_ROOT_MM,
  MAX_HEADING_STEPS,
  MAX_ROTATION_STEPS,
  MAX_ROTATION_STEPS,
  MAX_HIP_STEPS,
  MAX_HIP_STEPS,
  MAX_HIP_STEPS,
  MAX_HIP_STEPS,
  ...SWING_BONES.flatMap(() => [MAX_ROTATION_STEPS, MAX_ROTATION_STEPS]),
];
const CHANNEL_NAME: readonly string[] = [
  'root.x',
  'root.y',
  'root.z',
  'heading',
  'tilt.alpha',
  'tilt.beta',
  'hipLeft.x',
  'hipLeft.y',
  'hipLeft.z',
  'hipWidth',
  ...SWING_BONES.flatMap((j) => [`${JOINT_NAMES[j]!}.a`, `${JOINT_NAMES[j]!}.b`]),
];

export function encodeMotionV1(w: ByteWriter, rec: Recording, start: number, end: number): void {
  const n = end - start;
  w.uvar(n);
  w.uvar(Math.round(rec.fps * 1000));
  const present: number[] = [];
  for (let f = start; f < end; f++) if (rec.present[f] === 1) present.push(f);
  writeRuns(w, rec.present, start, end);
  const m = present.length;
  if (m === 0) return;

  const clipPositions = rec.positions.subarray(start * FEATURE_SIZE, end * FEATURE_SIZE);
  const L = medianBoneLengths(clipPositions, rec.present.subarray(start, end), n);
  for (const j of FIXED_LENGTH_BONES) w.uvar(Math.min(MAX_BONE, Math.round(L[j]! / BONE_STEP)));

  const ch = new Int32Array(CHANNELS * m);
  const feat = new Float64Array(FEATURE_SIZE);
  const frames: Quat[] = new Array<Quat>(JOINT_COUNT);
  let prevHeading = 0;
  present.forEach((f, i) => {
    const pos = rec.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE);
    for (let k = 0; k < FEATURE_SIZE; k++) {
      if (!Number.isFinite(pos[k]!))
        throw new DecorumError('position is not a number; cannot share it', { frame: f, field: 'positions' });
    }
    const root = encodePose(pos, feat, frames);
    const put = (c: number, v: number, what: string): void => {
      if (Math.abs(v) > CHANNEL_LIMIT[c]!)
        throw new DecorumError(`${what} is out of the range a link can carry`, { frame: f, field: CHANNEL_NAME[c]! });
      ch[c * m + i] = v;
    };
    for (let a = 0; a < 3; a++) put(a, Math.round(root.position[a]! / POSITION_STEP), 'root position');
    const h = unwrapHeading(Math.round(root.heading / HEADING_STEP), prevHeading);
    prevHeading = h;
    put(3, h, 'heading');
    const [alpha, beta] = tiltAngles([feat[0]!, feat[1]!, feat[2]!]);
    put(4, Math.round(alpha / ROTATION_STEP), 'tilt');
    put(5, Math.round(beta / ROTATION_STEP), 'tilt');
    // Hips in the body frame: the left hip's offset, and the width along the frame's x axis.
    const toBody = conjugate(frames[J.SpineBase]!);
    const base = readVec3(pos, J.SpineBase);
    const left = rotate(toBody, sub(readVec3(pos, J.HipLeft), base));
    const width = rotate(toBody, sub(readVec3(pos, J.HipLeft), readVec3(pos, J.HipRight)))[0];
    for (let a = 0; a < 3; a++) put(6 + a, Math.round(left[a]! / HIP_STEP), 'hip position');
    put(9, Math.round(width / HIP_STEP), 'hip width');
    SWING_BONES.forEach((j, b) => {
      const [u, v] = swingCoords(j, [feat[j * 3]!, feat[j * 3 + 1]!, feat[j * 3 + 2]!]);
      put(10 + 2 * b, Math.round(u / ROTATION_STEP), 'rotation');
      put(11 + 2 * b, Math.round(v / ROTATION_STEP), 'rotation');
    });
  });
  for (let c = 0; c < CHANNELS; c++) writeChannel(w, ch.subarray(c * m, (c + 1) * m));

  const conf = new Int32Array(m);
  for (let j = 0; j < JOINT_COUNT; j++) {
    present.forEach((f, i) => {
      const c = rec.confidence[f * JOINT_COUNT + j]!;
      if (!Number.isFinite(c))
        throw new DecorumError('confidence is not a number; cannot share it', { frame: f, field: 'confidence' });
      conf[i] = Math.min(CONFIDENCE_STEPS, Math.max(0, Math.round(c * CONFIDENCE_STEPS)));
    });
    writeChannel(w, conf);
  }
}

export interface DecodeMotionOptions {
  /** Largest frame count accepted (MAX_FRAMES by default). */
  maxFrames?: number;
  source?: string;
}

export function decodeMotionV1(r: ByteReader, opts: DecodeMotionOptions = {}): Recording {
  const n = r.uvarIn('frameCount', 1, opts.maxFrames ?? MAX_FRAMES);
  const fps = r.uvarIn('fps', 1, MAX_FPS * 1000) / 1000;
  const present = readRuns(r, n);
  const idx: number[] = [];
  for (let f = 0; f < n; f++) if (present[f]) idx.push(f);
  const m = idx.length;
  const rec = emptyRecording(
    n,
    {
      format: 'share-link',
      ...(opts.source ? { source: opts.source } : {}),
      bodiesSeen: m ? ['shared'] : [],
      bodyChosen: m ? 'shared' : null,
      sourceFps: fps,
      resampled: false,
      warnings: [],
    },
    fps,
  );
  rec.present.set(present);
  if (m === 0) return rec;

  const L = new Float64Array(JOINT_COUNT);
  for (const j of FIXED_LENGTH_BONES) L[j] = r.uvarIn(`${JOINT_NAMES[j]!}.length`, 0, MAX_BONE) * BONE_STEP;
  // Read every channel before allocating per-frame work, so a short (truncated) link fails fast.
  const ch = new Int32Array(CHANNELS * m);
  for (let c = 0; c < CHANNELS; c++)
    readChannel(r, ch.subarray(c * m, (c + 1) * m), CHANNEL_LIMIT[c]!, CHANNEL_NAME[c]!);
  const conf = new Int32Array(JOINT_COUNT * m);
  for (let j = 0; j < JOINT_COUNT; j++)
    readChannel(r, conf.subarray(j * m, (j + 1) * m), CONFIDENCE_STEPS, `confidence${j}`, 0);

  const feat = new Float64Array(FEATURE_SIZE);
  const out = new Float64Array(FEATURE_SIZE);
  for (let i = 0; i < m; i++) {
    const f = idx[i]!;
    const at = (c: number): number => ch[c * m + i]!;
    const t = tiltVector(at(4) * ROTATION_STEP, at(5) * ROTATION_STEP);
    feat[0] = t[0];
    feat[1] = t[1];
    feat[2] = t[2];
    const left: Vec3 = [at(6) * HIP_STEP, at(7) * HIP_STEP, at(8) * HIP_STEP];
    const right: Vec3 = [left[0] - at(9) * HIP_STEP, left[1], left[2]];
    L[J.HipLeft] = setHip(feat, J.HipLeft, left);
    L[J.HipRight] = setHip(feat, J.HipRight, right);
    SWING_BONES.forEach((j, b) => {
      const v = swingVector(j, at(10 + 2 * b) * ROTATION_STEP, at(11 + 2 * b) * ROTATION_STEP);
      feat[j * 3] = v[0];
      feat[j * 3 + 1] = v[1];
      feat[j * 3 + 2] = v[2];
    });
    decodePose(
      feat,
      {
        position: [at(0) * POSITION_STEP, at(1) * POSITION_STEP, at(2) * POSITION_STEP],
        heading: at(3) * HEADING_STEP,
      },
      L,
      out,
    );
    for (let k = 0; k < FEATURE_SIZE; k++) {
      const v = snapPosition(out[k]!);
      if (!Number.isFinite(v))
        throw new DecorumError('decoded position is not a number', { frame: f, field: 'positions' });
      rec.positions[f * FEATURE_SIZE + k] = v;
    }
    for (let j = 0; j < JOINT_COUNT; j++) rec.confidence[f * JOINT_COUNT + j] = conf[j * m + i]! / CONFIDENCE_STEPS;
  }
  return rec;
}

/** A hip's feature from its offset in the body frame (as encodePose would compute it); returns its length. */
function setHip(feat: Float64Array, j: number, offset: Vec3): number {
  const len = Math.hypot(offset[0], offset[1], offset[2]);
  const v: Vec3 = len > 0 ? toRotationVector(fromUnitVectors(REST_DIRECTION[j]!, normalize(offset))) : [0, 0, 0];
  feat[j * 3] = v[0];
  feat[j * 3 + 1] = v[1];
  feat[j * 3 + 2] = v[2];
  return len;
}

function writeRuns(w: ByteWriter, present: Uint8Array, start: number, end: number): void {
  const runs: number[] = [];
  let want = 1;
  let len = 0;
  for (let f = start; f < end; f++) {
    const p = present[f] === 1 ? 1 : 0;
    if (p === want) len++;
    else {
      runs.push(len);
      want = p;
      len = 1;
    }
  }
  runs.push(len);
  w.uvar(runs.length);
  for (const r of runs) w.uvar(r);
}

function readRuns(r: ByteReader, n: number): Uint8Array {
  const count = r.uvarIn('presentRuns', 1, n + 1);
  const present = new Uint8Array(n);
  let f = 0;
  for (let i = 0; i < count; i++) {
    const len = r.uvarIn('presentRuns', i === 0 ? 0 : 1, n - f);
    if (i % 2 === 0) present.fill(1, f, f + len);
    f += len;
  }
  if (f !== n)
    throw new DecorumError(`the link is damaged (present runs cover ${f} of ${n} frames)`, { field: 'presentRuns' });
  return present;
}

/** Residual bytes a predictor would need: the encoder picks the cheaper one per channel. */
function residuals(v: Int32Array, order: 0 | 1, out: Int32Array): number {
  let bytes = 0;
  for (let i = 0; i < v.length; i++) {
    const p1 = i > 0 ? v[i - 1]! : 0;
    const pred = order === 1 && i > 1 ? 2 * p1 - v[i - 2]! : p1;
    const d = v[i]! - pred;
    out[i] = d;
    const z = d >= 0 ? d * 2 : -d * 2 - 1;
    bytes += z < 128 ? 1 : z < 16384 ? 2 : 3;
  }
  return bytes;
}

function writeChannel(w: ByteWriter, v: Int32Array): void {
  const r0 = new Int32Array(v.length);
  const r1 = new Int32Array(v.length);
  const order = residuals(v, 1, r1) < residuals(v, 0, r0) ? 1 : 0;
  w.byte(order);
  for (const d of order ? r1 : r0) w.svar(d);
}

function readChannel(r: ByteReader, out: Int32Array, limit: number, field: string, lo = -limit): void {
  const order = r.byte(field);
  if (order > 1) throw new DecorumError(`the link is damaged (unknown predictor ${order})`, { field });
  for (let i = 0; i < out.length; i++) {
    const p1 = i > 0 ? out[i - 1]! : 0;
    const pred = order === 1 && i > 1 ? 2 * p1 - out[i - 2]! : p1;
    const v = pred + r.svar(field);
    if (v < lo || v > limit) throw new DecorumError(`the link is damaged (value ${v} is out of range)`, { field });
    out[i] = v;
  }
}
