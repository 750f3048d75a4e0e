import {
  angleBetween,
  conjugate,
  FEATURE_SIZE,
  fromRotationVector,
  J,
  JOINT_COUNT,
  JOINT_PART,
  jointRotation,
  multiply,
  PART_NAMES,
  type Quat,
  readVec3,
  type RootTransform,
  toRotationVector,
  type Vec3,
  writeVec3,
} from '../core/index.js';

/**
 * Eq. 1, per part: r^j(t) = p^j(t) for joints of live parts, s^j(tau) for joints of flagged parts.
 * segmentParts[p] !== 0 means part p follows the segment. Without a segment every joint is live.
 */
export function composeEq1(
  input: ArrayLike<number>,
  segmentFrame: ArrayLike<number> | null,
  segmentParts: ArrayLike<number>,
  out: Float64Array,
): Float64Array {
  for (let j = 0; j < JOINT_COUNT; j++) {
    const src = segmentFrame && segmentParts[JOINT_PART[j]!] ? segmentFrame : input;
    const o = j * 3;
    out[o] = src[o]!;
    out[o + 1] = src[o + 1]!;
    out[o + 2] = src[o + 2]!;
  }
  return out;
}

/** The limb roots (a bone from the torso to the limb: pelvis or clavicle) and the bone each one carries. */
export const LIMB_ROOTS = [
  { part: PART_NAMES.indexOf('left_arm'), root: J.ShoulderLeft, child: J.ElbowLeft },
  { part: PART_NAMES.indexOf('right_arm'), root: J.ShoulderRight, child: J.ElbowRight },
  { part: PART_NAMES.indexOf('left_leg'), root: J.HipLeft, child: J.KneeLeft },
  { part: PART_NAMES.indexOf('right_leg'), root: J.HipRight, child: J.KneeRight },
] as const;

/**
 * A replaced limb keeps the operator's own limb root: the pelvis or clavicle bone is the body's build
 * (where this person's hip or shoulder sits), not motion, and a segment's differs by up to a quarter
 * radian (another performer). Taken from the segment, that difference swung the whole limb as it
 * blended, the legs across each other in between two stances that are both apart, and left the hips
 * of a played leg scored high by our own detector. So the limb root stays as the operator's was when
 * the replacement began (held: the sensor's jitter in it is not the segment's motion), and the bone it
 * carries (thigh, upper arm) turns by the difference, so it points where the segment's does (an arm in
 * the body's frame, a leg in the room's): the limb's pose is the segment's, on the operator's build.
 * Without an input pose (nobody tracked) the segment stays as it is.
 */
export class LimbRoots {
  /**
   * Per LIMB_ROOTS entry, the operator's limb root (rotation vector) held for the replacement; null: not
   * replaced, or replaced since a frame without anyone (the idle motion), which plays as it is until it
   * ends, so that no limb root jumps in the middle of a replacement.
   */
  private readonly held: (Vec3 | null)[] = LIMB_ROOTS.map(() => null);
  private readonly replaced = LIMB_ROOTS.map(() => false);
  /**
   * This frame's turn from the segment's pelvis tilt to the one shown, for both legs (null: none, or no
   * leg replaced). Legs stand on the floor, so a replaced leg points where the segment's does in the room,
   * not in the body's frame: a bow's legs stay under it while its pelvis tips forward, and played under
   * an upright operator in the body's frame they swung back and forth with every bow, the feet sliding
   * (validation cross-legs: 12.0 m of ankle path against the operator's 2.5 m). Arms go with the torso.
   */
  private legTilt: Quat | null = null;

  reset(): void {
    this.held.fill(null);
    this.replaced.fill(false);
    this.legTilt = null;
  }

  /** In place on `composed` (eq. 1's pose, segmentParts as it was composed with). */
  apply(
    composed: { [i: number]: number; length: number },
    input: ArrayLike<number> | null,
    segmentFrame: ArrayLike<number> | null,
    segmentParts: ArrayLike<number>,
  ): void {
    this.legTilt = null;
    let tiltTaken = false;
    for (let k = 0; k < LIMB_ROOTS.length; k++) {
      const { part, root } = LIMB_ROOTS[k]!;
      if (!segmentParts[part] || !segmentFrame) {
        this.held[k] = null;
        this.replaced[k] = false;
        continue;
      }
      if (!this.replaced[k]) {
        this.replaced[k] = true;
        if (input) this.held[k] = readVec3(input, root);
      }
      // Once for both legs: retargeting writes limb slots only, never the pelvis tilt it is read from.
      if (LEG_ROOT[k] && !tiltTaken) {
        this.legTilt = tiltDifference(composed, segmentFrame);
        tiltTaken = true;
      }
      this.retarget(k, segmentFrame, composed);
    }
  }

  /**
   * The same for the new source's previous frame of the joints that switch this frame (JointSources'
   * sourcePrevious, read raw off the segment), so that the blend's offset is taken against the pose as
   * shown: a new connection inside the library would otherwise jump by the build difference. `held` is
   * told each limb root so treated (its blend goes at the operator's pace).
   */
  applyToPrevious(sourcePrevious: Float64Array, switched: ArrayLike<number>, held: (root: number) => void): void {
    for (let k = 0; k < LIMB_ROOTS.length; k++) {
      const { root, child } = LIMB_ROOTS[k]!;
      if (!this.held[k] || !switched[root] || !switched[child]) continue;
      held(root);
      this.retarget(k, sourcePrevious, sourcePrevious);
    }
  }

  /** Limb k of segment pose `from` on the held build, written into `to` (its root and child slots). */
  private retarget(k: number, from: ArrayLike<number>, to: { [i: number]: number; length: number }): void {
    const own = this.held[k];
    if (!own) return;
    const { root, child } = LIMB_ROOTS[k]!;
    const fix = LEG_ROOT[k] ? this.legTilt : null;
    const bone = multiply(jointRotation(from, 0, root), jointRotation(from, 0, child));
    const carried = multiply(conjugate(fromRotationVector(own)), fix ? multiply(fix, bone) : bone);
    writeVec3(to, root, own);
    writeVec3(to, child, toRotationVector(carried));
  }
}

/** Per LIMB_ROOTS entry: a leg (its bone is carried in the room's upright frame, not the body's). */
const LEG_ROOT = LIMB_ROOTS.map((l) => l.root === J.HipLeft || l.root === J.HipRight);
/** The legs' LIMB_ROOTS entries: their thigh's rotation is read against the pelvis shown (tiltDifference). */
export const LEG_LIMBS = LIMB_ROOTS.filter((_, k) => LEG_ROOT[k]);

/**
 * The turn from the segment row's pelvis tilt to the composed pose's (SpineBase's rotation, the body
 * frame without its heading); null where they are the same (the torso from the segment too).
 */
function tiltDifference(composed: ArrayLike<number>, segmentFrame: ArrayLike<number>): Quat | null {
  const o = J.SpineBase * 3;
  if (
    composed[o] === segmentFrame[o] &&
    composed[o + 1] === segmentFrame[o + 1] &&
    composed[o + 2] === segmentFrame[o + 2]
  )
    return null;
  return multiply(conjugate(jointRotation(composed, 0, J.SpineBase)), jointRotation(segmentFrame, 0, J.SpineBase));
}

/**
 * How far joint j turns between two frames of a segment (rows `a` and `b` of `frames`) as the pipeline
 * shows it: a limb root stays the operator's (LimbRoots), so not at all; the bone it carries turns by a
 * constant, so as the segment's root and bone together (a leg's with the segment's pelvis tilt too);
 * any other joint as its own rotation. A leg stands in the room, so its thigh is shown under the pelvis
 * shown: `pelvis` gives that pelvis's rotation (SpineBase) at the two frames where it is the operator's
 * (the torso live), and the thigh's turn then counts the operator's pelvis moving under it (a bow tips
 * it while the played leg stands still); without it, the operator's pelvis is taken as held still.
 */
export function segmentStepAsShown(
  frames: ArrayLike<number>,
  j: number,
  a: number,
  b: number,
  pelvis: { a: Quat; b: Quat } | null = null,
): number {
  const k = LIMB_ROOTS.findIndex((l) => l.root === j || l.child === j);
  const at = (t: number, q: number): Quat => jointRotation(frames, t * FEATURE_SIZE, q);
  if (k < 0) return angleBetween(at(a, j), at(b, j));
  const limb = LIMB_ROOTS[k]!;
  if (limb.root === j) return 0;
  const bone = (t: number, shown: Quat | null): Quat => {
    const b = multiply(at(t, limb.root), at(t, j));
    if (!LEG_ROOT[k]) return b;
    const inRoom = multiply(at(t, J.SpineBase), b);
    return shown ? multiply(conjugate(shown), inRoom) : inRoom;
  };
  return angleBetween(bone(a, pelvis?.a ?? null), bone(b, pelvis?.b ?? null));
}

/** Critically damped decay of (x, v) over dt with the given half-life (Holden's spring, exact form). */
export function decaySpring(x: number, v: number, halfLife: number, dt: number): [number, number] {
  const y = (2 * Math.LN2) / halfLife; // damping / 2 of a critically damped spring
  const j1 = v + x * y;
  const e = Math.exp(-y * dt);
  return [e * (x + j1 * dt), e * (v - j1 * y * dt)];
}

/** Slowest a blend may move a joint, rad per frame, even when both joined motions stand still. */
export const BLEND_MIN_SPEED = 0.005;
const SETTLED = 1e-5;

/**
 * Inertialization at both edges of a replacement. When joint j switches source (input -> segment,
 * segment -> input, or a new connection inside the library), the offset between what was shown and the
 * new source is taken (in quaternion space, as a rotation vector, plus its angular velocity) and decayed
 * to zero by a critically damped spring: output = exp(offset) * source. The new source plays from the
 * first frame, only the difference fades.
 *
 * So that a large offset cannot fade faster than anything in the motions it joins, each blending joint's
 * frame-to-frame change is held to the larger of the joined motions' peak speed (given at the switch)
 * and the new source's current speed: the half-life sets the pace, the motions set the speed limit.
 */
export class Inertializer {
  /** Per joint, the spring's offset (rotation vector) between what is shown and the source, and its velocity. */
  private readonly offset = new Float64Array(FEATURE_SIZE);
  private readonly velocity = new Float64Array(FEATURE_SIZE);
  /** Per joint, the fastest a blend may turn it (rad per frame). */
  private readonly speedLimit = new Float64Array(JOINT_COUNT);
  readonly active = new Uint8Array(JOINT_COUNT);
  /** Output and source of the last two frames. */
  private readonly out1 = new Float64Array(FEATURE_SIZE);
  private readonly out2 = new Float64Array(FEATURE_SIZE);
  private readonly src1 = new Float64Array(FEATURE_SIZE);
  /** The last frame as shown after a later stage corrected it (showCorrected), for the next switch. */
  private readonly shown1 = new Float64Array(FEATURE_SIZE);
  private corrected = false;
  /** Joints whose corrected pose blends to their source from the next frame (handOver), and their pace. */
  private readonly handover = new Uint8Array(JOINT_COUNT);
  private readonly handoverPace = new Float64Array(JOINT_COUNT);
  private frames = 0;

  reset(): void {
    this.offset.fill(0);
    this.velocity.fill(0);
    this.active.fill(0);
    this.corrected = false;
    this.handover.fill(0);
    this.frames = 0;
  }

  /**
   * The frame just stepped was shown as `pose`, after a later stage changed it (FootLock): a joint that
   * switches source next frame blends from that, so a correction is handed over, not dropped in a jump.
   * Joints that do not switch keep the inertializer's own output as their reference.
   */
  showCorrected(pose: ArrayLike<number>): void {
    for (let c = 0; c < FEATURE_SIZE; c++) this.shown1[c] = pose[c]!;
    this.corrected = true;
  }

  /**
   * Before this frame's step: joint j's correction (shown last frame, showCorrected) is released, and it
   * blends from the corrected pose to its source as at a switch (the source's previous frame is the last
   * target), at most `pace` rad per frame beyond the source's own motion.
   */
  handOver(j: number, pace: number): void {
    this.handover[j] = 1;
    this.handoverPace[j] = pace;
  }

  /** True while any joint is still blending. */
  blending(): boolean {
    return this.active.some((a) => a !== 0);
  }

  /** Per joint, the angle (rad) still between what is shown and its source; 0 once settled. */
  offsets(out: Float32Array): Float32Array {
    for (let j = 0; j < JOINT_COUNT; j++) {
      out[j] = this.active[j] ? Math.hypot(this.offset[j * 3]!, this.offset[j * 3 + 1]!, this.offset[j * 3 + 2]!) : 0;
    }
    return out;
  }

  /**
   * target: the eq. 1 pose at t. switched[j]: joint j's source changed this frame; for those,
   * sourcePrev holds the new source at t-1 (its frame before, or the target itself when it has none) and
   * envelope[j] the joined motions' peak speed (rad/frame). timed[j] > 0 (live blending, see
   * LiveBlend in live-blend.ts): that switch's blend may also go as fast as its offset / timed[j] per
   * frame, so it ends in about timed[j] frames. Writes the shown pose to out.
   */
  step(
    target: ArrayLike<number>,
    switched: ArrayLike<number>,
    sourcePrev: ArrayLike<number>,
    envelope: ArrayLike<number>,
    dt: number,
    halfLife: number,
    out: Float64Array,
    timed: ArrayLike<number> | null = null,
  ): Float64Array {
    const has1 = this.frames >= 1;
    const has2 = this.frames >= 2;
    for (let j = 0; j < JOINT_COUNT; j++) {
      const o = j * 3;
      const qs = rv2q(target, o);
      let qPrevSrc: Quat | null = has1 ? rv2q(this.src1, o) : null;
      // A released correction starts a blend as a switch does, from the source's last frame.
      const again = !switched[j] && this.handover[j] === 1;
      const switches = switched[j] === 1 || again;
      // What was shown last frame: as corrected, for a joint that switches now (also its step's limit).
      const shownBefore = switches && this.corrected ? this.shown1 : this.out1;
      if (switches && has1) {
        const qo1 = rv2q(shownBefore, o);
        const qb1 = again ? rv2q(this.src1, o) : rv2q(sourcePrev, o);
        const off = toRotationVector(multiply(qo1, conjugate(qb1)));
        const wOut = has2 ? toRotationVector(multiply(qo1, conjugate(rv2q(this.out2, o)))) : ([0, 0, 0] as const);
        const wSrc = toRotationVector(multiply(qs, conjugate(qb1)));
        for (let a = 0; a < 3; a++) {
          this.offset[o + a] = off[a]!;
          this.velocity[o + a] = (wOut[a]! - wSrc[a]!) / dt;
        }
        this.active[j] = 1;
        this.speedLimit[j] = Math.max(BLEND_MIN_SPEED, again ? this.handoverPace[j]! : envelope[j]!);
        const frames = timed && !again ? timed[j]! : 0;
        if (frames > 0) this.speedLimit[j] = Math.max(this.speedLimit[j]!, Math.hypot(off[0], off[1], off[2]) / frames);
        qPrevSrc = qb1;
      }
      if (!this.active[j]) {
        out[o] = target[o]!;
        out[o + 1] = target[o + 1]!;
        out[o + 2] = target[o + 2]!;
        continue;
      }
      const x0 = [this.offset[o]!, this.offset[o + 1]!, this.offset[o + 2]!];
      for (let a = 0; a < 3; a++) {
        const [xn, vn] = decaySpring(this.offset[o + a]!, this.velocity[o + a]!, halfLife, dt);
        this.offset[o + a] = xn;
        this.velocity[o + a] = vn;
      }
      let q = multiply(fromRotationVector([this.offset[o]!, this.offset[o + 1]!, this.offset[o + 2]!]), qs);
      if (has1) {
        const qo1 = rv2q(shownBefore, o);
        const step = angleBetween(q, qo1);
        const limit = Math.max(this.speedLimit[j]!, qPrevSrc ? angleBetween(qs, qPrevSrc) : 0);
        if (step > limit) {
          // Along the geodesic from the shown pose, exactly `limit` far.
          const d = toRotationVector(multiply(q, conjugate(qo1)));
          const k = limit / step;
          q = multiply(fromRotationVector([d[0] * k, d[1] * k, d[2] * k]), qo1);
          const off = toRotationVector(multiply(q, conjugate(qs)));
          for (let a = 0; a < 3; a++) {
            this.velocity[o + a] = (off[a]! - x0[a]!) / dt;
            this.offset[o + a] = off[a]!;
          }
        }
      }
      const r = toRotationVector(q);
      out[o] = r[0];
      out[o + 1] = r[1];
      out[o + 2] = r[2];
      const xm = Math.hypot(this.offset[o]!, this.offset[o + 1]!, this.offset[o + 2]!);
      const vm = Math.hypot(this.velocity[o]!, this.velocity[o + 1]!, this.velocity[o + 2]!) * dt;
      if (xm < SETTLED && vm < SETTLED) {
        this.active[j] = 0;
        this.offset[o] = this.offset[o + 1] = this.offset[o + 2] = 0;
        this.velocity[o] = this.velocity[o + 1] = this.velocity[o + 2] = 0;
      }
    }
    this.out2.set(this.corrected ? this.shown1 : this.out1);
    this.out1.set(out);
    this.corrected = false;
    this.handover.fill(0);
    for (let c = 0; c < FEATURE_SIZE; c++) this.src1[c] = target[c]!;
    this.frames = Math.min(2, this.frames + 1);
    return out;
  }
}

const rv2q = (a: ArrayLike<number>, o: number): Quat => fromRotationVector([a[o]!, a[o + 1]!, a[o + 2]!]);

/** Root speed limits while blending back from idle: a brisk walk and a quick turn. */
const ROOT_MAX_SPEED = 1.2; // m/s
const ROOT_MAX_TURN = Math.PI / 2; // rad/s

/**
 * The root follows the input. While nobody is tracked it holds where the person was; when someone is
 * tracked again the held-to-new offset decays like the joints' (so the avatar walks over, not jumps),
 * at most at walking pace. Before anyone was ever tracked the first root is taken as it is.
 */
export class RootBlender {
  private last: RootTransform | null = null;
  /** Shown before anyone was ever tracked. */
  initial: RootTransform = { position: [0, 0, 0], heading: 0 };
  /** The root's offset from the input (position xyz, heading) and its velocity. */
  private rootOffset = [0, 0, 0, 0];
  private rootVelocity = [0, 0, 0, 0];
  private wasHolding = false;

  /** The root still walks over from where it was held (a blend after nobody was tracked). */
  settling(): boolean {
    return this.rootOffset.some((v) => v !== 0) || this.rootVelocity.some((v) => v !== 0);
  }

  reset(): void {
    this.last = null;
    this.wasHolding = false;
    this.rootOffset = [0, 0, 0, 0];
    this.rootVelocity = [0, 0, 0, 0];
  }

  /** target: the input root, or null without a body (the held root is returned). */
  step(target: RootTransform | null, dt: number, halfLife: number): RootTransform {
    if (!target) {
      // Hold what is shown; a blend in progress freezes with it and restarts from here.
      this.wasHolding = this.last !== null;
      return cloneRoot(this.last ?? this.initial);
    }
    if (this.last && this.wasHolding) {
      const l = this.last;
      this.rootOffset = [
        l.position[0] - target.position[0],
        l.position[1] - target.position[1],
        l.position[2] - target.position[2],
        wrapAngle(l.heading - target.heading),
      ];
      this.rootVelocity = [0, 0, 0, 0];
    }
    this.wasHolding = false;
    const before = this.rootOffset.slice();
    for (let a = 0; a < 4; a++)
      [this.rootOffset[a], this.rootVelocity[a]] = decaySpring(
        this.rootOffset[a]!,
        this.rootVelocity[a]!,
        halfLife,
        dt,
      );
    // Speed limits on the offset's own motion.
    const dp = Math.hypot(
      this.rootOffset[0]! - before[0]!,
      this.rootOffset[1]! - before[1]!,
      this.rootOffset[2]! - before[2]!,
    );
    const maxP = ROOT_MAX_SPEED * dt;
    if (dp > maxP) {
      for (let a = 0; a < 3; a++) {
        this.rootOffset[a] = before[a]! + ((this.rootOffset[a]! - before[a]!) * maxP) / dp;
        this.rootVelocity[a] = (this.rootOffset[a]! - before[a]!) / dt;
      }
    }
    const dh = this.rootOffset[3]! - before[3]!;
    const maxH = ROOT_MAX_TURN * dt;
    if (Math.abs(dh) > maxH) {
      this.rootOffset[3] = before[3]! + Math.sign(dh) * maxH;
      this.rootVelocity[3] = (this.rootOffset[3]! - before[3]!) / dt;
    }
    if (Math.hypot(...this.rootOffset) < SETTLED && Math.hypot(...this.rootVelocity) * dt < SETTLED) {
      this.rootOffset = [0, 0, 0, 0];
      this.rootVelocity = [0, 0, 0, 0];
    }
    const r: RootTransform = {
      position: [
        target.position[0] + this.rootOffset[0]!,
        target.position[1] + this.rootOffset[1]!,
        target.position[2] + this.rootOffset[2]!,
      ],
      heading: wrapAngle(target.heading + this.rootOffset[3]!),
    };
    this.last = cloneRoot(r);
    return r;
  }
}

const cloneRoot = (r: RootTransform): RootTransform => ({
  position: [r.position[0], r.position[1], r.position[2]],
  heading: r.heading,
});

export function wrapAngle(a: number): number {
  let x = a % (2 * Math.PI);
  if (x > Math.PI) x -= 2 * Math.PI;
  else if (x < -Math.PI) x += 2 * Math.PI;
  return x;
}
