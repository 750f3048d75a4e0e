/*
 * Hand-built motion for the pipeline's unit tests: a standing performer (FK from features with adult bone
 * lengths), an arm placed by two-bone IK (a nose scratch, a guiding gesture), and the tracking faults the
 * baseline must catch (a flipped elbow, a jumping joint). Deterministic, no generator needed.
 */
import { decodePose, encodePose } from '../../../src/core/features/pose-features.js';
import { angleBetween, fromAxisAngle, fromRotationVector, toRotationVector } from '../../../src/core/math/quat.js';
import type { Vec3 } from '../../../src/core/math/vec3.js';
import { add, cross, dot, length, normalize, readVec3, scale, sub, writeVec3 } from '../../../src/core/math/vec3.js';
import type { Recording } from '../../../src/core/recording/recording.js';
import { emptyRecording } from '../../../src/core/recording/recording.js';
import { FEATURE_SIZE, J, JOINT_COUNT, JOINT_PART, PART_JOINTS } from '../../../src/core/skeleton/joints.js';
import { DEFAULT_BONE_LENGTH } from '../../../src/core/skeleton/rest.js';
import type { MotionSegment, ReliabilityModel, SelectorModel } from '../../../src/models/model-types.js';
import { BLEND_MIN_SPEED, segmentStepAsShown } from '../../../src/pipeline/compose.js';
import { BACK_PACE } from '../../../src/pipeline/joint-sources.js';
import type { FrameOutput } from '../../../src/pipeline/index.js';

export const FPS = 30;
export const ROOT = { position: [0, 1, 2] as Vec3, heading: 0 };

/** A standing pose of the legs alone, knees a little bent (forward), as a segment's leg would be shown. */
export function standingLegs(): Float64Array {
  const f = new Float64Array(FEATURE_SIZE);
  for (const [knee, ankle] of [
    [J.KneeLeft, J.AnkleLeft],
    [J.KneeRight, J.AnkleRight],
  ] as const) {
    writeVec3(f, knee, toRotationVector(fromAxisAngle([1, 0, 0], -0.15)));
    writeVec3(f, ankle, toRotationVector(fromAxisAngle([1, 0, 0], 0.3)));
  }
  return f;
}

/** Features of a relaxed standing pose at time t (s): arms down, slight breathing and sway. */
export function standingFeatures(t: number): Float64Array {
  const f = new Float64Array(FEATURE_SIZE);
  const breathe = 0.02 * Math.sin(2 * Math.PI * 0.25 * t);
  const sway = 0.015 * Math.sin(2 * Math.PI * 0.13 * t);
  f[J.SpineBase * 3 + 2] = sway;
  f[J.SpineMid * 3] = breathe;
  f[J.Head * 3 + 1] = 0.05 * Math.sin(2 * Math.PI * 0.1 * t);
  // Upper arms down from the T-pose (rotation about z), forearms slightly forward.
  f[J.ElbowLeft * 3 + 2] = -(Math.PI / 2 - 0.12) + breathe;
  f[J.ElbowRight * 3 + 2] = Math.PI / 2 - 0.12 - breathe;
  f[J.WristLeft * 3 + 1] = -0.25;
  f[J.WristRight * 3 + 1] = 0.25;
  return f;
}

export function positionsOf(features: ArrayLike<number>, root = ROOT): Float64Array {
  return decodePose(features, root, DEFAULT_BONE_LENGTH) as Float64Array;
}

/** Elbow position reaching from shoulder S to target T with the elbow towards `pole` (two-bone IK). */
export function twoBoneIK(S: Vec3, T: Vec3, L1: number, L2: number, pole: Vec3): Vec3 {
  const d = sub(T, S);
  const dist = Math.min(length(d), L1 + L2 - 1e-6);
  const dir = normalize(d);
  const a = (L1 * L1 - L2 * L2 + dist * dist) / (2 * dist);
  const h = Math.sqrt(Math.max(0, L1 * L1 - a * a));
  const side = normalize(sub(pole, scale(dir, dot(pole, dir))));
  return add(add(S, scale(dir, a)), scale(side, h));
}

/** Puts the right arm's wrist at target, elbow towards pole; hand, tip and thumb continue the forearm. */
export function placeRightArm(pos: Float64Array, target: Vec3, pole: Vec3): void {
  const S = readVec3(pos, J.ShoulderRight);
  const L = DEFAULT_BONE_LENGTH;
  const E = twoBoneIK(S, target, L[J.ElbowRight]!, L[J.WristRight]!, pole);
  const fwd = normalize(sub(target, E));
  const W = add(E, scale(fwd, L[J.WristRight]!));
  writeVec3(pos, J.ElbowRight, E);
  writeVec3(pos, J.WristRight, W);
  const H = add(W, scale(fwd, L[J.HandRight]!));
  writeVec3(pos, J.HandRight, H);
  writeVec3(pos, J.HandTipRight, add(H, scale(fwd, L[J.HandTipRight]!)));
  const thumbDir = normalize(add(fwd, normalize(cross(fwd, [0, 1, 0]))));
  writeVec3(pos, J.ThumbRight, add(W, scale(thumbDir, L[J.ThumbRight]!)));
}

const smoothstep = (x: number): number => {
  const t = Math.min(1, Math.max(0, x));
  return t * t * (3 - 2 * t);
};

/** An empty recording of `frames` frames at FPS, as a test builds one (one body, not resampled). */
export function testRecording(frames: number): Recording {
  return emptyRecording(frames, {
    format: 'test',
    bodiesSeen: ['1'],
    bodyChosen: '1',
    sourceFps: FPS,
    resampled: false,
    warnings: [],
  });
}

/** A selector over a library of one segment: always that one. */
export class OneSegmentSelector implements SelectorModel {
  readonly window = 1;
  readonly segmentCount = 1;
  async probabilities(): Promise<Float32Array> {
    return Float32Array.of(1);
  }
}

export interface ScratchTimes {
  /** Frame the hand starts to rise. */
  start: number;
  /** Frames from rest to the face (and back). */
  reach: number;
  /** Frames the hand scratches at the face. */
  hold: number;
}

/**
 * A well-tracked nose scratch with the right hand: stand, raise the hand to the nose, scratch (small
 * fast strokes), lower it, stand. Returns the recording and the frames the hand is at the face.
 */
export function noseScratchRecording(
  frames: number,
  times: ScratchTimes = { start: 60, reach: 15, hold: 75 },
): { rec: Recording; atFace: [number, number] } {
  const rec = testRecording(frames);
  const arrive = times.start + times.reach;
  const leave = arrive + times.hold;
  for (let i = 0; i < frames; i++) {
    const t = i / FPS;
    const pos = positionsOf(standingFeatures(t));
    const restWrist = readVec3(pos, J.WristRight);
    const head = readVec3(pos, J.Head);
    const nose: Vec3 = add(head, [-0.01, -0.07, 0.12]);
    const wristAtNose: Vec3 = add(nose, [-0.02, -0.1, 0.04]);
    const k =
      i < arrive
        ? smoothstep((i - times.start) / times.reach)
        : i < leave
          ? 1
          : 1 - smoothstep((i - leave) / times.reach);
    if (k > 0) {
      const stroke = i >= arrive && i < leave ? 0.012 * Math.sin(2 * Math.PI * 4 * t) : 0;
      const target: Vec3 = add(add(scale(restWrist, 1 - k), scale(wristAtNose, k)), [stroke, stroke * 0.5, 0]);
      placeRightArm(pos, target, [-0.3, -1, 0.2]);
    }
    rec.positions.set(pos, i * FEATURE_SIZE);
    rec.present[i] = 1;
    rec.confidence.fill(1, i * JOINT_COUNT, (i + 1) * JOINT_COUNT);
  }
  return { rec, atFace: [arrive, leave] };
}

/** A guiding gesture: the right forearm held forward (elbow bent ~90 degrees) for the whole recording. */
export function guidingRecording(frames: number): Recording {
  const rec = testRecording(frames);
  for (let i = 0; i < frames; i++) {
    const t = i / FPS;
    const pos = positionsOf(standingFeatures(t));
    const S = readVec3(pos, J.ShoulderRight);
    const target: Vec3 = add(S, [-0.05 + 0.03 * Math.sin(t * 2), -0.27, 0.22 + 0.02 * Math.cos(t * 3)]);
    placeRightArm(pos, target, [0, -1, -0.3]);
    rec.positions.set(pos, i * FEATURE_SIZE);
    rec.present[i] = 1;
    rec.confidence.fill(1, i * JOINT_COUNT, (i + 1) * JOINT_COUNT);
  }
  return rec;
}

/** The classic Kinect elbow flip: the elbow mirrored across the shoulder-wrist line, frames [from, to). */
export function injectElbowFlip(rec: Recording, from: number, to: number, side: 'Left' | 'Right' = 'Right'): void {
  for (let i = from; i < to; i++) {
    const pos = rec.positions.subarray(i * FEATURE_SIZE, (i + 1) * FEATURE_SIZE);
    const S = readVec3(pos, J[`Shoulder${side}`]);
    const E = readVec3(pos, J[`Elbow${side}`]);
    const W = readVec3(pos, J[`Wrist${side}`]);
    const w = normalize(sub(W, S));
    const P = add(S, scale(w, dot(sub(E, S), w)));
    writeVec3(pos, J[`Elbow${side}`], sub(scale(P, 2), E));
  }
}

/** One joint jumps by offset (metres) for frames [from, to), its children staying put. */
export function injectJump(rec: Recording, joint: number, from: number, to: number, offset: Vec3): void {
  for (let i = from; i < to; i++) {
    const pos = rec.positions.subarray(i * FEATURE_SIZE, (i + 1) * FEATURE_SIZE);
    writeVec3(pos, joint, add(readVec3(pos, joint), offset));
  }
}

/** Features (Float32, as the pipeline sees them) of every frame of a recording. */
export function featuresOf(rec: Recording): Float32Array {
  const out = new Float32Array(rec.frameCount * FEATURE_SIZE);
  const tmp = new Float64Array(FEATURE_SIZE);
  for (let i = 0; i < rec.frameCount; i++) {
    encodePose(rec.positions.subarray(i * FEATURE_SIZE, (i + 1) * FEATURE_SIZE), tmp);
    out.set(tmp, i * FEATURE_SIZE);
  }
  return out;
}

/** Rotation change of joint j between two 75-value poses (at offsets ao, bo). */
export const jointStep = (a: ArrayLike<number>, b: ArrayLike<number>, j: number, ao = 0, bo = 0): number =>
  angleBetween(
    fromRotationVector([a[ao + j * 3]!, a[ao + j * 3 + 1]!, a[ao + j * 3 + 2]!]),
    fromRotationVector([b[bo + j * 3]!, b[bo + j * 3 + 1]!, b[bo + j * 3 + 2]!]),
  );

/**
 * "No pop": at every switch of a joint's source (input <-> segment, or a new connection in the library),
 * the largest frame-to-frame rotation of that joint in the output, from the switch until the joint's next
 * switch (at most W frames), must not exceed the largest frame-to-frame rotation of the two motions being
 * joined within W frames of the switch (or the blend's minimum speed, for motions that stand still).
 * Returns the number of switches checked and a description of every one that fails.
 */
export function popCheck(
  frames: FrameOutput[],
  input: Float32Array,
  segments: readonly MotionSegment[],
  W = 30,
): { transitions: number; violations: string[] } {
  const n = frames.length;
  const bySegment = new Map(segments.map((s) => [s.index, s]));
  const inputPeak = (j: number, from: number, to: number): number => {
    let peak = 0;
    for (let t = Math.max(1, from); t <= Math.min(n - 1, to); t++) {
      if (!frames[t]!.present || !frames[t - 1]!.present) continue;
      peak = Math.max(peak, jointStep(input, input, j, t * FEATURE_SIZE, (t - 1) * FEATURE_SIZE));
    }
    return peak;
  };
  /** Joint j's p-quantile step of the input before frame `before` (0 with fewer than 90 steps seen). */
  const inputQuantile = (j: number, before: number, p: number): number => {
    const steps: number[] = [];
    for (let t = 1; t < before; t++) {
      if (frames[t]!.present && frames[t - 1]!.present)
        steps.push(jointStep(input, input, j, t * FEATURE_SIZE, (t - 1) * FEATURE_SIZE));
    }
    if (steps.length < 90) return 0;
    steps.sort((x, y) => x - y);
    return steps[Math.min(steps.length - 1, Math.floor(p * steps.length))]!;
  };
  const segPeak = (k: number, j: number, from: number, to: number): number => {
    const s = bySegment.get(k)!;
    let peak = 0;
    for (let t = Math.max(1, from); t <= Math.min(s.length - 1, to); t++)
      peak = Math.max(peak, segmentStepAsShown(s.frames, j, t, t - 1));
    return peak;
  };
  const onSegment = (f: FrameOutput, j: number): boolean =>
    f.segment !== null && (f.idle || f.partFlags[JOINT_PART[j]!] !== 0);
  const switches: { t: number; j: number }[] = [];
  for (let t = 1; t < n; t++) {
    const a = frames[t - 1]!;
    const b = frames[t]!;
    for (let j = 0; j < JOINT_COUNT; j++) {
      const was = onSegment(a, j);
      const is = onSegment(b, j);
      const reconnect = was && is && (a.segment!.index !== b.segment!.index || b.segment!.tau !== a.segment!.tau + 1);
      if (was !== is || reconnect) switches.push({ t, j });
    }
  }
  const violations: string[] = [];
  for (const { t, j } of switches) {
    const a = frames[t - 1]!;
    const b = frames[t]!;
    const next = switches.find((s) => s.j === j && s.t > t)?.t ?? n;
    const oldPeak = onSegment(a, j)
      ? segPeak(a.segment!.index, j, a.segment!.tau - W, a.segment!.tau + W)
      : inputPeak(j, t - W, t + W);
    const newPeak = onSegment(b, j)
      ? segPeak(b.segment!.index, j, b.segment!.tau - W, b.segment!.tau + W)
      : inputPeak(j, t - W, t + W);
    let worst = 0;
    for (let k = t; k < Math.min(next, t + W); k++)
      worst = Math.max(worst, jointStep(frames[k]!.features, frames[k - 1]!.features, j));
    // Back from nobody tracked, a blend may also go at BACK_PACE of the operator's own 97th-percentile
    // step so far (joint-sources.ts BACK_AT_OWN_PACE; the pipeline's binned quantile is never above this).
    const back = !a.present && b.present ? BACK_PACE * inputQuantile(j, t, 0.97) : 0;
    const bound = Math.max(oldPeak, newPeak, BLEND_MIN_SPEED, back) + 1e-6;
    if (worst > bound) violations.push(`joint ${j} at frame ${t}: ${worst.toFixed(4)} rad/frame > ${bound.toFixed(4)}`);
  }
  return { transitions: switches.length, violations };
}

/**
 * A reliability double: a right forearm bent more than 1.9 rad (mean over the window's last 5 frames)
 * flags the right arm alone; every other joint scores 0.1. The window lag stands in for the LSTM's.
 * Counts its calls.
 */
export class BentArmReliability implements ReliabilityModel {
  readonly window = 30;
  calls = 0;
  async score(windows: Float32Array, batch: number): Promise<Float32Array> {
    this.calls++;
    const out = new Float32Array(batch * JOINT_COUNT).fill(0.1);
    for (let b = 0; b < batch; b++) {
      let bend = 0;
      for (let k = this.window - 5; k < this.window; k++) {
        const o = (b * this.window + k) * FEATURE_SIZE + J.WristRight * 3;
        bend += Math.hypot(windows[o]!, windows[o + 1]!, windows[o + 2]!) / 5;
      }
      for (const j of PART_JOINTS.right_arm) out[b * JOINT_COUNT + j] = bend / 1.9;
    }
    return out;
  }
}

/**
 * Every number of every output (index, presence, idle, both scores, pose, flags, root, segment, blend
 * offsets), as bytes: two runs that must agree bit for bit compare these.
 */
export function outputBytes(frames: readonly FrameOutput[]): Buffer {
  return Buffer.concat(
    frames.map((f) =>
      Buffer.concat([
        Buffer.from(Float64Array.from([f.i, f.present ? 1 : 0, f.idle ? 1 : 0, f.blending ? 1 : 0]).buffer),
        Buffer.from(f.scores.buffer, f.scores.byteOffset, f.scores.byteLength),
        Buffer.from(f.baselineScores.buffer, f.baselineScores.byteOffset, f.baselineScores.byteLength),
        Buffer.from(f.features.buffer, f.features.byteOffset, f.features.byteLength),
        Buffer.from(f.partFlags.buffer, f.partFlags.byteOffset, f.partFlags.byteLength),
        Buffer.from(f.jointFlags.buffer, f.jointFlags.byteOffset, f.jointFlags.byteLength),
        Buffer.from(f.offsets.buffer, f.offsets.byteOffset, f.offsets.byteLength),
        Buffer.from(
          Float64Array.from([...f.root.position, f.root.heading, f.segment?.index ?? -1, f.segment?.tau ?? -1]).buffer,
        ),
      ]),
    ),
  );
}
