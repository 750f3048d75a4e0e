import { J, JOINT_COUNT, PARENT } from '../core/index.js';

/**
 * The earlier method [1] (Mori et al. 2017), rebuilt from its description: a joint is unreliable when
 * the skeleton's structure or the principles of body motion say its tracked position cannot be right.
 * Every rule gives 0 while plausible and 1 at its limit; a joint's score is the largest of them, so the
 * baseline threshold is 1 and the score says which rule and by how much.
 *
 * Rules, per joint j (the bone PARENT[j] -> j carries j's rotation, so bone rules land on the child):
 * - tracking confidence: 1 - c, scaled so that NotTracked (0) is over and Inferred (0.5) is under;
 * - bone length against the performer's running median (a streaming histogram median per bone);
 * - joint-angle limits: the bend between a bone and its parent bone (elbow, wrist, knee, neck, spine ...),
 *   elbows bent against their hinge and knees bent forward (hyperextension, or a flipped joint);
 * - motion limits: angular speed of each bone and acceleration of each bone vector (a jumping joint).
 * None of these can tell a well-tracked nose scratch from a bow: that is the learned model's job.
 */

export const BASELINE_RULES = ['confidence', 'boneLength', 'angle', 'hinge', 'velocity', 'acceleration'] as const;
export type BaselineRule = (typeof BASELINE_RULES)[number];

const DEG = Math.PI / 180;
/** Confidence at which the rule reaches 1 (Kinect's Inferred = 0.5 stays under, NotTracked = 0 is over). */
const CONF_LIMIT = 0.35;
const BONE_MIN_SAMPLES = 15;
const HIST_BIN = 0.002; // metres
const HIST_BINS = 750; // 0 .. 1.5 m; longer glitches land in the last bin

type Group = 'core' | 'limb' | 'extremity' | 'finger';
const GROUP: Group[] = new Array<Group>(JOINT_COUNT).fill('core');
for (const s of ['Left', 'Right'] as const) {
  for (const n of ['Shoulder', 'Elbow', 'Wrist', 'Knee', 'Ankle'] as const) GROUP[J[`${n}${s}`]] = 'limb';
  for (const n of ['Hand', 'Foot'] as const) GROUP[J[`${n}${s}`]] = 'extremity';
  for (const n of ['HandTip', 'Thumb'] as const) GROUP[J[`${n}${s}`]] = 'finger';
}
/**
 * Bone angular speed (rad/s) at the limit: a fast wave is ~10 rad/s. Thumbs and tips of real Kinect v2
 * data flick by 2 rad in a frame while the arm is tracked fine, so extremities only flag near-flips.
 */
const OMEGA_MAX: Record<Group, number> = { core: 12, limb: 30, extremity: 70, finger: 80 };
/**
 * Bone-vector acceleration (m/s^2) at the limit (160 m/s^2 is 18 cm of second difference in a frame).
 * Measured on the real Labanotation gestures, well-tracked fast forearms reach ~120 at the 99th
 * percentile and ~230 at most; a joint that jumps by 30 cm gives 270 and stretches its bones too.
 */
const ACCEL_MAX: Record<Group, number> = { core: 80, limb: 160, extremity: 220, finger: 300 };
/**
 * Bone-length tolerance, relative plus absolute (metres). Real Kinect v2 hand, thumb and tip bones
 * (5-8 cm) vary by 4-7 cm at the 99th percentile on the Labanotation recordings, so they get the most.
 */
const BONE_TOL: Record<Group, [number, number]> = {
  core: [0.2, 0.03],
  limb: [0.25, 0.03],
  extremity: [0.5, 0.05],
  finger: [0.8, 0.06],
};
/**
 * Bones shorter than this are rated by how far their tip moves rather than by how far they turn: the
 * 7 cm neck or a hand bone turns 20 degrees with a centimetre of jitter.
 */
const OMEGA_LEVER = 0.2;
/** The root has no bone: its world acceleration is limited instead. */
const ROOT_ACCEL_MAX = 60;

/**
 * Bend between bone (PARENT[PARENT[j]] -> PARENT[j]) and bone (PARENT[j] -> j), degrees:
 * [hardMin, softMin, softMax, hardMax]. Rest values: shoulder ~99, hip ~121, foot ~73, others 0.
 */
const BEND: (readonly [number, number, number, number] | null)[] = new Array(JOINT_COUNT).fill(null);
for (const s of ['Left', 'Right'] as const) {
  BEND[J[`Wrist${s}`]] = [-1, -1, 160, 178]; // elbow flexion
  BEND[J[`Hand${s}`]] = [-1, -1, 100, 140]; // wrist flexion (the sensor's hand joint wanders by tens of degrees)
  BEND[J[`HandTip${s}`]] = [-1, -1, 110, 160]; // fingers curl; the sensor's tip flicks
  BEND[J[`Thumb${s}`]] = [-1, -1, 130, 170];
  BEND[J[`Ankle${s}`]] = [-1, -1, 150, 175]; // knee flexion
  BEND[J[`Foot${s}`]] = [10, 25, 150, 175]; // ankle dorsi/plantar flexion
  BEND[J[`Shoulder${s}`]] = [45, 65, 130, 150]; // clavicle against the spine: shrugs, drops
}
BEND[J.Head] = [-1, -1, 55, 85];
BEND[J.Neck] = [-1, -1, 55, 85];
BEND[J.SpineShoulder] = [-1, -1, 45, 75];

/**
 * Elbow bent against its hinge: soft and hard limits of the angle between the bend and the anterior side,
 * degrees. Real gestures stay under ~80 (a messy real capture reaches 136, a hand-to-nose ~115); a flipped
 * elbow is near 170.
 */
const HINGE_SOFT = 125;
const HINGE_HARD = 160;
/** Knee bent forward (hyperextension), degrees. */
const KNEE_SOFT = 15;
const KNEE_HARD = 35;
/**
 * The hinge rules are smoothed over frames (exponential, this weight on the new frame): a flipped joint
 * stays flipped, while jitter on a slightly bent arm swings the bend direction from frame to frame.
 */
const HINGE_SMOOTHING = 0.4;

/** Hinge chains [root, hinge, end]: arms (0, 1) and legs (2, 3). */
const CHAINS = [
  [J.ShoulderLeft, J.ElbowLeft, J.WristLeft],
  [J.ShoulderRight, J.ElbowRight, J.WristRight],
  [J.HipLeft, J.KneeLeft, J.AnkleLeft],
  [J.HipRight, J.KneeRight, J.AnkleRight],
] as const;
/** A crossing counts when the hinge is this far (metres) off the line on both frames (~17 degrees bent). */
const FLIP_MIN_OFFSET = 0.04;
/** Nearly straight (metres off the line): both sides are the same pose, so a flip is over. */
const FLIP_STRAIGHT = 0.02;
const FLIP_MAX_FRAMES = 300;
const FLIP_SCORE = 1.25;

export interface BaselineDetail {
  /** Per rule, per joint (rule index * 25 + joint). */
  rule: Float64Array;
}

export class BaselineScorer {
  private readonly hist = new Int32Array(JOINT_COUNT * HIST_BINS);
  private readonly histogramCount = new Int32Array(JOINT_COUNT);
  private readonly medBin = new Int32Array(JOINT_COUNT);
  private readonly below = new Int32Array(JOINT_COUNT);
  /** The last two frames' positions, for the motion rules. */
  private readonly prev1 = new Float64Array(JOINT_COUNT * 3);
  private readonly prev2 = new Float64Array(JOINT_COUNT * 3);
  private history = 0;
  /** Per hinge chain: smoothed static rule, last offset of the hinge from its line, flip latch. */
  private readonly hinge = new Float64Array(CHAINS.length);
  private readonly chainOffset = new Float64Array(CHAINS.length * 3);
  private readonly flipped = new Uint8Array(CHAINS.length);
  private readonly flipAge = new Int32Array(CHAINS.length);
  /** Per rule and joint, the last frame's values (for explaining a flag). */
  readonly detail: BaselineDetail = { rule: new Float64Array(BASELINE_RULES.length * JOINT_COUNT) };

  constructor(private readonly fps = 30) {}

  /** Tracking was lost: motion rules restart (the bone-length medians are the performer's and stay). */
  resetMotion(): void {
    this.history = 0;
    this.hinge.fill(0);
    this.flipped.fill(0);
  }

  /** A new performer: forget everything. */
  reset(): void {
    this.resetMotion();
    this.hist.fill(0);
    this.histogramCount.fill(0);
    this.medBin.fill(0);
    this.below.fill(0);
  }

  /** Median length of the bone ending at j, metres (NaN before enough samples). */
  medianBoneLength(j: number): number {
    return this.histogramCount[j]! >= BONE_MIN_SAMPLES ? (this.medBin[j]! + 0.5) * HIST_BIN : NaN;
  }

  /**
   * Scores one tracked frame (positions: 75 world metres; confidence: 25 in [0,1] or null) into out (25)
   * and advances the running statistics.
   */
  score(positions: ArrayLike<number>, confidence: ArrayLike<number> | null, out: Float64Array): void {
    const R = this.detail.rule;
    R.fill(0);
    const N = JOINT_COUNT;
    const P = positions;
    const len = new Float64Array(N);
    for (let j = 0; j < N; j++) {
      const c = confidence ? confidence[j]! : 1;
      R[0 * N + j] = Math.max(0, (1 - c) / (1 - CONF_LIMIT));
      const p = PARENT[j]!;
      if (p < 0) continue;
      len[j] = Math.hypot(P[j * 3]! - P[p * 3]!, P[j * 3 + 1]! - P[p * 3 + 1]!, P[j * 3 + 2]! - P[p * 3 + 2]!);
    }

    // Bone length against the median so far (before this frame joins it).
    for (let j = 0; j < N; j++) {
      if (PARENT[j]! < 0) continue;
      const m = this.medianBoneLength(j);
      const [rel, abs] = BONE_TOL[GROUP[j]!];
      if (!Number.isNaN(m)) R[1 * N + j] = Math.abs(len[j]! - m) / (rel * m + abs);
      this.addLength(j, len[j]!);
    }

    // Bend limits between consecutive bones.
    for (let j = 0; j < N; j++) {
      const lim = BEND[j];
      if (!lim) continue;
      const p = PARENT[j]!;
      const g = PARENT[p]!;
      if (g < 0 || len[j]! < 1e-6 || len[p]! < 1e-6) continue;
      const a = angleOf(P, g, p, p, j);
      const [hMin, sMin, sMax, hMax] = lim;
      let s = 0;
      if (a > sMax) s = (a - sMax) / (hMax - sMax);
      else if (sMin > 0 && a < sMin) s = (sMin - a) / (sMin - hMin);
      R[2 * N + j] = s;
    }

    this.hingeRules(P, R);

    // Motion: bone angular speed and bone-vector acceleration (root: world acceleration).
    if (this.history >= 1) {
      const a1 = this.prev1;
      for (let j = 0; j < N; j++) {
        const p = PARENT[j]!;
        if (p < 0) continue;
        const dx = P[j * 3]! - P[p * 3]!,
          dy = P[j * 3 + 1]! - P[p * 3 + 1]!,
          dz = P[j * 3 + 2]! - P[p * 3 + 2]!;
        const ex = a1[j * 3]! - a1[p * 3]!,
          ey = a1[j * 3 + 1]! - a1[p * 3 + 1]!,
          ez = a1[j * 3 + 2]! - a1[p * 3 + 2]!;
        const l0 = Math.hypot(dx, dy, dz),
          l1 = Math.hypot(ex, ey, ez);
        if (l0 > 1e-6 && l1 > 1e-6) {
          const cos = Math.min(1, Math.max(-1, (dx * ex + dy * ey + dz * ez) / (l0 * l1)));
          const lever = Math.min(1, Math.min(l0, l1) / OMEGA_LEVER);
          R[4 * N + j] = (Math.acos(cos) * lever * this.fps) / OMEGA_MAX[GROUP[j]!];
        }
        if (this.history >= 2) {
          const a2 = this.prev2;
          const fx = a2[j * 3]! - a2[p * 3]!,
            fy = a2[j * 3 + 1]! - a2[p * 3 + 1]!,
            fz = a2[j * 3 + 2]! - a2[p * 3 + 2]!;
          const acc = Math.hypot(dx - 2 * ex + fx, dy - 2 * ey + fy, dz - 2 * ez + fz) * this.fps * this.fps;
          R[5 * N + j] = acc / ACCEL_MAX[GROUP[j]!];
        }
      }
      if (this.history >= 2) {
        const r = J.SpineBase * 3;
        const acc =
          Math.hypot(
            P[r]! - 2 * a1[r]! + this.prev2[r]!,
            P[r + 1]! - 2 * a1[r + 1]! + this.prev2[r + 1]!,
            P[r + 2]! - 2 * a1[r + 2]! + this.prev2[r + 2]!,
          ) *
          this.fps *
          this.fps;
        R[5 * N + J.SpineBase] = acc / ROOT_ACCEL_MAX;
      }
    }
    this.prev2.set(this.prev1);
    for (let i = 0; i < N * 3; i++) this.prev1[i] = P[i]!;
    this.history = Math.min(2, this.history + 1);

    for (let j = 0; j < N; j++) {
      let m = 0;
      for (let r = 0; r < BASELINE_RULES.length; r++) m = Math.max(m, R[r * N + j]!);
      out[j] = m;
    }
  }

  /** The rule that decided joint j's last score. */
  ruleOf(j: number): BaselineRule {
    let best = 0;
    for (let r = 1; r < BASELINE_RULES.length; r++)
      if (this.detail.rule[r * JOINT_COUNT + j]! > this.detail.rule[best * JOINT_COUNT + j]!) best = r;
    return BASELINE_RULES[best]!;
  }

  /**
   * Elbows and knees are hinges, judged two ways.
   * Statically (smoothed over frames): an elbow's forearm must bend towards the upper arm's anterior
   * side, give or take the humerus' own rotation (about +-90 degrees); the anterior side is the body's
   * forward carried by the shortest swing from arm-hanging-down to the upper arm, in the chest's frame
   * (undefined overhead, so the rule fades out as the upper arm rises). A knee must not bend forward of
   * the thigh about the hips' left-right axis.
   * By continuity: the middle joint cannot cross to the other side of the line between its neighbours
   * from one frame to the next (a bent arm would have to turn half a circle in 33 ms). When it does, the
   * chain is flipped (or flipped back) and stays flagged until it flips back, straightens, or
   * FLIP_MAX_FRAMES pass.
   */
  private hingeRules(P: ArrayLike<number>, R: Float64Array): void {
    const N = JOINT_COUNT;
    const cx = unit(diff(P, J.ShoulderLeft, J.ShoulderRight));
    const up = unit(diff(P, J.SpineShoulder, J.SpineMid));
    const cz = unit(cross(cx, up));
    const frame: Frame = { x: cx, y: cross(cz, cx), z: cz, hips: unit(diff(P, J.HipLeft, J.HipRight)) };
    const ok = !isZero(cx) && !isZero(cz) && !isZero(frame.hips);
    CHAINS.forEach(([a, m, e], c) => {
      const A = at(P, a),
        M = at(P, m),
        E = at(P, e);
      const score = ok ? hingeScore(c, A, M, E, frame) : 0;
      // Offset of the middle joint from the line between its neighbours.
      const w = unit(sub3(E, A));
      const foot = add3(A, scale3(w, dot(sub3(M, A), w)));
      const o = sub3(M, foot);
      const len = Math.hypot(o[0], o[1], o[2]);
      const k = c * 3;
      const prev: V = [this.chainOffset[k]!, this.chainOffset[k + 1]!, this.chainOffset[k + 2]!];
      const plen = Math.hypot(prev[0], prev[1], prev[2]);
      if (this.history >= 1 && len > FLIP_MIN_OFFSET && plen > FLIP_MIN_OFFSET && dot(o, prev) < -0.5 * len * plen) {
        // Crossed over in one frame: which side is wrong? The static rule says when it can; else toggle.
        const mirrored = ok ? hingeScore(c, A, sub3(scale3(foot, 2), M), E, frame) : 0;
        this.flipped[c] = score > mirrored + 0.3 ? 1 : mirrored > score + 0.3 ? 0 : 1 - this.flipped[c]!;
        this.flipAge[c] = 0;
      }
      if (len < FLIP_STRAIGHT || ++this.flipAge[c]! > FLIP_MAX_FRAMES) this.flipped[c] = 0;
      this.chainOffset[k] = o[0];
      this.chainOffset[k + 1] = o[1];
      this.chainOffset[k + 2] = o[2];
      // Static part smoothed; the flip latch on top.
      const h = (this.hinge[c] =
        this.history === 0 ? score : HINGE_SMOOTHING * score + (1 - HINGE_SMOOTHING) * this.hinge[c]!);
      const v = Math.max(h, this.flipped[c] ? FLIP_SCORE : 0);
      R[3 * N + m] = Math.max(R[3 * N + m]!, v);
      R[3 * N + e] = Math.max(R[3 * N + e]!, v);
    });
  }

  private addLength(j: number, l: number): void {
    const bin = Math.min(HIST_BINS - 1, Math.max(0, Math.floor(l / HIST_BIN)));
    const base = j * HIST_BINS;
    const n = this.histogramCount[j]!;
    if (n === 0) {
      this.hist[base + bin] = 1;
      this.histogramCount[j] = 1;
      this.medBin[j] = bin;
      this.below[j] = 0;
      return;
    }
    this.hist[base + bin]!++;
    this.histogramCount[j] = n + 1;
    let m = this.medBin[j]!;
    let below = this.below[j]! + (bin < m ? 1 : 0);
    // Lower median: the bin holding rank k = floor((n - 1) / 2) of the n + 1 samples.
    const k = n >> 1;
    while (below > k) {
      m--;
      below -= this.hist[base + m]!;
    }
    while (below + this.hist[base + m]! <= k) {
      below += this.hist[base + m]!;
      m++;
    }
    this.medBin[j] = m;
    this.below[j] = below;
  }
}

type V = readonly [number, number, number];
interface Frame {
  /** Chest frame: x = right shoulder -> left shoulder, y = up the upper spine, z = forward. */
  x: V;
  y: V;
  z: V;
  /** Right hip -> left hip. */
  hips: V;
}

/** Static hinge rule of chain c with its three joints at A, M, E. */
function hingeScore(c: number, A: V, M: V, E: V, fr: Frame): number {
  return c < 2 ? elbowScore(A, M, E, fr) : kneeScore(A, M, E, fr);
}

function elbowScore(S: V, E: V, W: V, fr: Frame): number {
  const uw = unit(sub3(E, S));
  const fw = unit(sub3(W, E));
  if (isZero(uw) || isZero(fw)) return 0;
  const u = [dot(uw, fr.x), dot(uw, fr.y), dot(uw, fr.z)] as const;
  const f = [dot(fw, fr.x), dot(fw, fr.y), dot(fw, fr.z)] as const;
  const bend = Math.acos(clamp(dot(u, f))) / DEG;
  const wBend = smooth(10, 25, bend); // a nearly straight arm has no bend direction to judge
  const wLow = 1 - smooth(0, 0.3, u[1]);
  if (wBend === 0 || wLow === 0) return 0;
  // Anterior: swing from (0,-1,0) to u applied to (0,0,1) (Rodrigues about the unit axis k of (-y) x u).
  const s = Math.hypot(u[2], u[0]);
  const c = -u[1];
  let a: V;
  if (s < 1e-9) a = c > 0 ? [0, 0, 1] : [0, 0, -1];
  else {
    const kx = -u[2] / s;
    const kz = u[0] / s;
    a = [kx * kz * (1 - c), -kx * s, c + kz * kz * (1 - c)];
  }
  const fu = dot(f, u);
  const b = unit([f[0] - fu * u[0], f[1] - fu * u[1], f[2] - fu * u[2]]);
  if (isZero(b)) return 0;
  const d = Math.acos(clamp(dot(unit(a), b))) / DEG;
  return (Math.max(0, d - HINGE_SOFT) / (HINGE_HARD - HINGE_SOFT)) * wBend * wLow;
}

function kneeScore(H: V, K: V, A: V, fr: Frame): number {
  const t = reject(unit(sub3(K, H)), fr.hips);
  const sh = reject(unit(sub3(A, K)), fr.hips);
  const w = Math.hypot(...t) * Math.hypot(...sh);
  if (w < 0.25) return 0; // the leg is mostly sideways: the hinge says little
  const signed = Math.atan2(dot(cross(t, sh), fr.hips), dot(t, sh)) / DEG; // > 0: normal flexion
  return (Math.max(0, -signed - KNEE_SOFT) / (KNEE_HARD - KNEE_SOFT)) * Math.min(1, (w - 0.25) / 0.25);
}

const at = (P: ArrayLike<number>, j: number): V => [P[j * 3]!, P[j * 3 + 1]!, P[j * 3 + 2]!];
const sub3 = (a: V, b: V): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add3 = (a: V, b: V): V => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale3 = (a: V, k: number): V => [a[0] * k, a[1] * k, a[2] * k];
const diff = (P: ArrayLike<number>, a: number, b: number): V => [
  P[a * 3]! - P[b * 3]!,
  P[a * 3 + 1]! - P[b * 3 + 1]!,
  P[a * 3 + 2]! - P[b * 3 + 2]!,
];
const dot = (a: V, b: V): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: V, b: V): V => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const isZero = (a: V): boolean => a[0] === 0 && a[1] === 0 && a[2] === 0;
const clamp = (c: number): number => Math.min(1, Math.max(-1, c));
function unit(a: V): V {
  const l = Math.hypot(a[0], a[1], a[2]);
  return l > 1e-9 ? [a[0] / l, a[1] / l, a[2] / l] : [0, 0, 0];
}
/** a minus its component along the unit vector n. */
function reject(a: V, n: V): V {
  const d = dot(a, n);
  return [a[0] - d * n[0], a[1] - d * n[1], a[2] - d * n[2]];
}
function smooth(lo: number, hi: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - lo) / (hi - lo)));
  return t * t * (3 - 2 * t);
}
/** Angle in degrees between bone a0 -> a1 and bone b0 -> b1. */
function angleOf(P: ArrayLike<number>, a0: number, a1: number, b0: number, b1: number): number {
  const u = unit(diff(P, a1, a0));
  const v = unit(diff(P, b1, b0));
  return Math.acos(clamp(dot(u, v))) / DEG;
}
