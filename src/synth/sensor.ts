import {
  conjugate,
  J,
  JOINT_COUNT,
  multiply,
  normalize,
  type Quat,
  type Random,
  rotate,
  rotationY,
  type Vec3,
} from '../core/index.js';
import { clamp } from './curves.js';

/**
 * The sensor: where the camera stands and what its body tracking does to the true motion.
 *
 * Room frame (the generator's world): metres, floor y = 0, Y up. The camera sits at (0, height, 0)
 * looking towards -Z (a performer facing it faces +Z), pitched down by `tilt` and rolled by `roll`.
 * Camera-local axes as the Azure reader's world sees them: x right (the performer's left when facing
 * the camera), y up, z out of the lens towards the scene's back. Azure camera space is then
 * (x, -y, -z) in mm, which is what src/io's writer does with a Recording in this "sensor" view.
 *
 * Noise, modelled on Kinect v2 / Azure Kinect body tracking:
 * - jitter per joint, growing with the square of distance (depth noise) and larger along the depth
 *   axis, part white and part slowly wandering (AR(1)), larger at the extremities, at the level measured
 *   on real Kinect v2 recordings (see JITTER);
 * - inferred joints: a joint hidden behind another limb or the trunk (arms crossed, hands in pockets,
 *   crossed legs) or outside the field of view, and spontaneous short losses, report confidence 0.5 and
 *   a predicted position that drifts off by a few centimetres, then snaps back when tracking resumes;
 * - hand tip and thumb flicker (single-frame jumps, collapsing onto the hand, thumb flipping sides),
 *   more when the hand is near the face or the other hand;
 * - dropouts: short runs of frames with no body at all, and sometimes a late first detection.
 */
export interface Camera {
  /** Room position of the lens. */
  position: Vec3;
  /** Pitch down, radians. */
  tilt: number;
  roll: number;
  /** Room-from-camera-local rotation. */
  rotation: Quat;
  /** Half field of view, radians (Azure Kinect NFOV unbinned: 75 x 65 degrees). */
  halfFovX: number;
  halfFovY: number;
}

export function makeCamera(height: number, tilt: number, roll: number): Camera {
  const qx: Quat = [Math.sin(-tilt / 2), 0, 0, Math.cos(-tilt / 2)];
  const qz: Quat = [0, 0, Math.sin(roll / 2), Math.cos(roll / 2)];
  return {
    position: [0, height, 0],
    tilt,
    roll,
    rotation: multiply(multiply(rotationY(0), qx), qz),
    halfFovX: (75 / 2) * (Math.PI / 180),
    halfFovY: (65 / 2) * (Math.PI / 180),
  };
}

/** Room point -> camera-local (x right, y up, z backwards out of the lens). */
export function roomToCamera(cam: Camera, p: Vec3): Vec3 {
  return rotate(conjugate(cam.rotation), [p[0] - cam.position[0], p[1] - cam.position[1], p[2] - cam.position[2]]);
}

export function cameraToRoom(cam: Camera, c: Vec3): Vec3 {
  const v = rotate(cam.rotation, c);
  return [v[0] + cam.position[0], v[1] + cam.position[1], v[2] + cam.position[2]];
}

export interface NoiseOptions {
  /** Scales the jitter (0 = none, 1 = typical). */
  jitter: number;
  /** Occluded / out-of-view / spontaneously lost joints become inferred and drift. */
  inferred: boolean;
  /** Hand tip and thumb flicker. */
  flicker: boolean;
  /** Frames with no body. */
  dropouts: boolean;
}

export const DEFAULT_NOISE: NoiseOptions = { jitter: 1, inferred: true, flicker: true, dropouts: true };
export const NO_NOISE: NoiseOptions = { jitter: 0, inferred: false, flicker: false, dropouts: false };

/**
 * Jitter scale per joint, fitted to the real Kinect v2 recordings (public/samples/labanotation): the
 * median frame-to-frame second difference there is about 0.2-0.4 mm on the trunk, hips and shoulders,
 * 0.5-1 mm at knees and ankles, 1-2 mm at wrists and feet, about 2-4 mm at the hands, 5-8 mm at the hand
 * tips and 8-20 mm at the thumbs (the tracker's own smoothing keeps the trunk very steady). jitter = 1
 * reproduces those figures at about 2.5 m; training also uses several times more, for noisier sensors.
 */
const JITTER: readonly number[] = (() => {
  const k = new Array<number>(JOINT_COUNT).fill(1);
  k[J.SpineBase] = k[J.SpineMid] = k[J.SpineShoulder] = k[J.Neck] = 0.35;
  k[J.Head] = 0.4;
  for (const s of ['Left', 'Right'] as const) {
    k[J[`Shoulder${s}`]] = 0.45;
    k[J[`Elbow${s}`]] = 0.8;
    k[J[`Wrist${s}`]] = 1.2;
    k[J[`Hand${s}`]] = 1.9;
    k[J[`HandTip${s}`]] = 5;
    k[J[`Thumb${s}`]] = 9;
    k[J[`Hip${s}`]] = 0.35;
    k[J[`Knee${s}`]] = 0.55;
    k[J[`Ankle${s}`]] = 0.75;
    k[J[`Foot${s}`]] = 1.2;
  }
  return k;
})();

/** Limbs whose distal joints are lost together, and the joints a capsule test may hide. */
const LIMBS: readonly (readonly number[])[] = [
  [J.ElbowLeft, J.WristLeft, J.HandLeft, J.HandTipLeft, J.ThumbLeft],
  [J.ElbowRight, J.WristRight, J.HandRight, J.HandTipRight, J.ThumbRight],
  [J.KneeLeft, J.AnkleLeft, J.FootLeft],
  [J.KneeRight, J.AnkleRight, J.FootRight],
];
const LIMB_OF: readonly number[] = (() => {
  const m = new Array<number>(JOINT_COUNT).fill(-1);
  LIMBS.forEach((l, i) => l.forEach((j) => (m[j] = i)));
  return m;
})();

/** Occluders: [from, to, radius (m), limb or -1 for the trunk]. */
const CAPSULES: readonly (readonly [number, number, number, number])[] = [
  [J.SpineBase, J.SpineShoulder, 0.13, -1],
  [J.ShoulderLeft, J.ElbowLeft, 0.05, 0],
  [J.ElbowLeft, J.WristLeft, 0.04, 0],
  [J.WristLeft, J.HandTipLeft, 0.045, 0],
  [J.ShoulderRight, J.ElbowRight, 0.05, 1],
  [J.ElbowRight, J.WristRight, 0.04, 1],
  [J.WristRight, J.HandTipRight, 0.045, 1],
  [J.HipLeft, J.KneeLeft, 0.07, 2],
  [J.KneeLeft, J.AnkleLeft, 0.055, 2],
  [J.HipRight, J.KneeRight, 0.07, 3],
  [J.KneeRight, J.AnkleRight, 0.055, 3],
];

export interface SensorOutput {
  /** What the sensor added to each joint, camera-local metres, n*75 (0 where it added nothing). */
  error: Float32Array;
  confidence: Float32Array;
  present: Uint8Array;
}

/**
 * Runs the sensor model over clean room positions (n*75). Everything random comes from `rng`, so the
 * motion (drawn from other streams) stays the same when only the noise options change.
 */
export function simulateSensor(
  clean: Float32Array,
  n: number,
  cam: Camera,
  rng: Random,
  opts: NoiseOptions,
): SensorOutput {
  const out = new Float32Array(n * JOINT_COUNT * 3);
  const truth = new Float64Array(JOINT_COUNT * 3);
  const confidence = new Float32Array(n * JOINT_COUNT).fill(1);
  const present = new Uint8Array(n).fill(1);
  const cp = new Float64Array(JOINT_COUNT * 3);
  const ar = new Float64Array(JOINT_COUNT * 3);
  const rho = 0.7;
  const innov = Math.sqrt(1 - rho * rho);
  // Inferred state per joint: frames left and its current / wanted offset.
  const lostLeft = new Int32Array(JOINT_COUNT);
  const offset = new Float64Array(JOINT_COUNT * 3);
  const wanted = new Float64Array(JOINT_COUNT * 3);
  const flickLeft = new Int32Array(JOINT_COUNT);
  const flick = new Float64Array(JOINT_COUNT * 3);

  // Dropouts are drawn up front so their count does not depend on the motion.
  if (opts.dropouts) {
    if (rng.chance(0.25)) present.fill(0, 0, Math.min(n, rng.int(3, 13)));
    let f = rng.int(30, 90);
    for (;;) {
      f += Math.round(-Math.log(Math.max(rng.next(), 1e-9)) * 40 * 30);
      if (f >= n) break;
      present.fill(0, f, Math.min(n, f + rng.int(3, 26)));
    }
  }

  for (let i = 0; i < n; i++) {
    const base = i * JOINT_COUNT * 3;
    for (let j = 0; j < JOINT_COUNT; j++) {
      const c = roomToCamera(cam, [clean[base + j * 3]!, clean[base + j * 3 + 1]!, clean[base + j * 3 + 2]!]);
      cp[j * 3] = c[0];
      cp[j * 3 + 1] = c[1];
      cp[j * 3 + 2] = c[2];
    }
    truth.set(cp);
    const depth = Math.max(0.3, -cp[J.SpineBase * 3 + 2]!);

    // Jitter (always advanced, so a dropout does not reset the wander).
    const sd = opts.jitter * (0.00021 + 0.000092 * depth * depth);
    for (let j = 0; j < JOINT_COUNT; j++) {
      for (let a = 0; a < 3; a++) {
        const k = j * 3 + a;
        const s = sd * JITTER[j]! * (a === 2 ? 1.5 : 1);
        ar[k] = rho * ar[k]! + innov * rng.normal(0, s * 0.85);
        cp[k] = cp[k]! + ar[k]! + rng.normal(0, s * 0.5);
      }
    }

    if (opts.inferred) {
      const hidden = hiddenJoints(cp, cam);
      // Spontaneous short losses of a limb's far end, more likely further away.
      for (let l = 0; l < LIMBS.length; l++) {
        if (rng.chance((0.04 * depth) / 2.5 / 30)) {
          const len = rng.int(3, 16);
          for (const j of LIMBS[l]!.slice(1)) lostLeft[j] = Math.max(lostLeft[j]!, len);
        }
      }
      for (let j = 0; j < JOINT_COUNT; j++) {
        if (hidden[j]) lostLeft[j] = Math.max(lostLeft[j]!, 1);
        if (lostLeft[j]! > 0) {
          if (wanted[j * 3] === 0 && wanted[j * 3 + 1] === 0 && wanted[j * 3 + 2] === 0) {
            // A new loss: the tracker's guess lands a few cm off (shared along the limb) and drifts.
            const l = LIMB_OF[j]!;
            const lead = l >= 0 ? LIMBS[l]!.find((q) => wanted[q * 3] !== 0 || wanted[q * 3 + 1] !== 0) : undefined;
            if (lead !== undefined) {
              for (let a = 0; a < 3; a++) wanted[j * 3 + a] = wanted[lead * 3 + a]!;
            } else {
              // The head (behind a hand) is guessed better than a hand or foot is.
              const mag = (j === J.Head ? rng.uniform(0.015, 0.04) : rng.uniform(0.02, 0.08)) * (1 + (depth - 1.5) / 4);
              const d = randomUnit(rng);
              for (let a = 0; a < 3; a++) wanted[j * 3 + a] = d[a]! * mag;
            }
          }
          for (let a = 0; a < 3; a++) {
            const k = j * 3 + a;
            offset[k] = offset[k]! + (wanted[k]! - offset[k]!) * 0.45 + rng.normal(0, 0.002);
            cp[k] = cp[k]! + offset[k]!;
          }
          confidence[i * JOINT_COUNT + j] = 0.5;
          lostLeft[j] = lostLeft[j]! - 1;
        } else {
          // Tracking is back: the joint snaps to where it is.
          offset[j * 3] = offset[j * 3 + 1] = offset[j * 3 + 2] = 0;
          wanted[j * 3] = wanted[j * 3 + 1] = wanted[j * 3 + 2] = 0;
        }
      }
    }

    if (opts.flicker) {
      for (const [tip, thumb, hand, wrist] of [
        [J.HandTipLeft, J.ThumbLeft, J.HandLeft, J.WristLeft],
        [J.HandTipRight, J.ThumbRight, J.HandRight, J.WristRight],
      ] as const) {
        const near = nearFaceOrHand(cp, hand);
        for (const j of [tip, thumb]) {
          if (flickLeft[j]! <= 0 && rng.chance((0.03 * depth) / 2 + (near ? 0.2 : 0))) {
            flickLeft[j] = rng.int(1, 4);
            const mode = rng.next();
            if (mode < 0.3 && j === tip) {
              // The tip collapses onto the hand.
              for (let a = 0; a < 3; a++) flick[j * 3 + a] = cp[hand * 3 + a]! - cp[j * 3 + a]! + rng.normal(0, 0.008);
            } else if (mode < 0.45 && j === thumb) {
              // The thumb flips to the other side of the wrist -> hand line.
              const w: Vec3 = [cp[wrist * 3]!, cp[wrist * 3 + 1]!, cp[wrist * 3 + 2]!];
              const d = normalize([cp[hand * 3]! - w[0], cp[hand * 3 + 1]! - w[1], cp[hand * 3 + 2]! - w[2]]);
              const v: Vec3 = [cp[j * 3]! - w[0], cp[j * 3 + 1]! - w[1], cp[j * 3 + 2]! - w[2]];
              const along = 2 * (v[0] * d[0] + v[1] * d[1] + v[2] * d[2]);
              for (let a = 0; a < 3; a++) flick[j * 3 + a] = along * d[a]! - 2 * v[a]!;
            } else {
              for (let a = 0; a < 3; a++) flick[j * 3 + a] = rng.normal(0, 0.028);
            }
          }
          if (flickLeft[j]! > 0) {
            for (let a = 0; a < 3; a++) cp[j * 3 + a] = cp[j * 3 + a]! + flick[j * 3 + a]!;
            confidence[i * JOINT_COUNT + j] = Math.min(confidence[i * JOINT_COUNT + j]!, 0.5);
            flickLeft[j] = flickLeft[j]! - 1;
          }
        }
      }
    }

    if (!present[i]) {
      confidence.fill(0, i * JOINT_COUNT, (i + 1) * JOINT_COUNT);
      continue;
    }
    for (let k = 0; k < JOINT_COUNT * 3; k++) out[base + k] = cp[k]! - truth[k]!;
  }
  return { error: out, confidence, present };
}

function randomUnit(rng: Random): [number, number, number] {
  const v: [number, number, number] = [rng.normal(), rng.normal(), rng.normal()];
  const l = Math.hypot(v[0], v[1], v[2]) || 1;
  return [v[0] / l, v[1] / l, v[2] / l];
}

/** Within 12 cm of the head or the other hand, where the tracker confuses the hand's ends. */
function nearFaceOrHand(cp: Float64Array, hand: number): boolean {
  const other = hand === J.HandLeft ? J.HandRight : J.HandLeft;
  const d = (a: number, b: number) =>
    Math.hypot(cp[a * 3]! - cp[b * 3]!, cp[a * 3 + 1]! - cp[b * 3 + 1]!, cp[a * 3 + 2]! - cp[b * 3 + 2]!);
  return d(hand, J.Head) < 0.16 || d(hand, other) < 0.12;
}

/**
 * Joints the camera cannot see this frame: behind a limb or the trunk (a capsule test in the image, with
 * the occluder nearer the lens), or outside the field of view.
 */
function hiddenJoints(cp: Float64Array, cam: Camera): Uint8Array {
  const hidden = new Uint8Array(JOINT_COUNT);
  for (let j = 0; j < JOINT_COUNT; j++) {
    const x = cp[j * 3]!;
    const y = cp[j * 3 + 1]!;
    const z = -cp[j * 3 + 2]!;
    if (z <= 0.05 || Math.abs(Math.atan2(x, z)) > cam.halfFovX || Math.abs(Math.atan2(y, z)) > cam.halfFovY) {
      hidden[j] = 1;
      continue;
    }
    const limb = LIMB_OF[j]!;
    if (limb < 0 && j !== J.Head) continue;
    const px = x / z;
    const py = y / z;
    for (const [a, b, r, owner] of CAPSULES) {
      if (owner === limb) continue;
      if (j === J.Head && owner === -1) continue;
      const ax = cp[a * 3]!,
        ay = cp[a * 3 + 1]!,
        az = -cp[a * 3 + 2]!;
      const bx = cp[b * 3]!,
        by = cp[b * 3 + 1]!,
        bz = -cp[b * 3 + 2]!;
      // Closest point of the projected segment to the projected joint.
      const pax = ax / az,
        pay = ay / az,
        pbx = bx / bz,
        pby = by / bz;
      const dx = pbx - pax,
        dy = pby - pay;
      const len2 = dx * dx + dy * dy;
      const u = len2 > 1e-12 ? clamp(((px - pax) * dx + (py - pay) * dy) / len2, 0, 1) : 0;
      const qx = pax + u * dx - px;
      const qy = pay + u * dy - py;
      const zs = az + u * (bz - az);
      if (Math.hypot(qx, qy) * zs < r && zs + 0.03 < z) {
        hidden[j] = 1;
        break;
      }
    }
  }
  return hidden;
}
