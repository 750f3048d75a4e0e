import {
  add,
  FEATURE_SIZE,
  JOINT_COUNT,
  angleBetween,
  conjugate,
  cross,
  dot,
  fromUnitVectors,
  J,
  jointRotation,
  length,
  multiply,
  normalize,
  PART_NAMES,
  type Quat,
  readVec3,
  REST_DIRECTION,
  rotate,
  scale,
  slerp,
  sub,
  toRotationVector,
  type Vec3,
  writeVec3,
} from '../core/index.js';

/** The legs' joints, and the slots a leg's IK rewrites (thigh at the knee, shin at the ankle, foot). */
export const FOOT_LEGS = (['Left', 'Right'] as const).map((side) => {
  const knee = J[`Knee${side}`];
  const ankle = J[`Ankle${side}`];
  const foot = J[`Foot${side}`];
  return {
    part: PART_NAMES.indexOf(side === 'Left' ? 'left_leg' : 'right_leg'),
    hip: J[`Hip${side}`],
    knee,
    ankle,
    foot,
    slots: [knee, ankle, foot] as const,
  };
});

/**
 * The farthest a solved leg stretches, of thigh + shin. Near 1: a standing leg is nearly straight, and a
 * lower reach bent every such knee at once when its lock began (validation: 0.08 rad in one frame).
 */
const REACH = 0.9999;
/** The nearest a solved ankle comes to its hip, of thigh + shin (the knee folded to about 50 degrees). */
const FOLD = 0.45;
/** The least a solved knee points forward of its hip-ankle line, in its bend direction (m). */
const POLE_FORWARD = 0.03;

/**
 * Two-bone IK of leg k (FOOT_LEGS) towards `target`, written into `shown` as the knee, ankle and foot
 * slots, from that pose decoded into P (positions) and F (world frames) with lengths L: thigh and shin
 * turned the shortest way, the foot kept in the room.
 */
export function solveLeg(
  k: number,
  shown: Float64Array,
  P: ArrayLike<number>,
  F: readonly Quat[],
  L: ArrayLike<number>,
  target: Vec3,
): void {
  const { hip, knee, ankle, foot } = FOOT_LEGS[k]!;
  const a = readVec3(P, hip);
  const l1 = L[knee]!;
  const l2 = L[ankle]!;
  const toTarget = sub(target, a);
  const far = length(toTarget);
  if (!(far > 1e-6)) return;
  const u = scale(toTarget, 1 / far);
  const d = Math.min(REACH * (l1 + l2), Math.max(FOLD * (l1 + l2), Math.abs(l1 - l2) * 1.01, far));
  // Law of cosines: the knee's distance along the hip-ankle line and off it.
  const along = (l1 * l1 - l2 * l2 + d * d) / (2 * d);
  const off = Math.sqrt(Math.max(0, l1 * l1 - along * along));
  // The bend direction: where the knee points now, off the hip-ankle line, but at least POLE_FORWARD
  // forward of it, so a straight or backward knee bends forwards (a given leg swinging back behind the
  // held foot bent the knee backwards). Continuous in the pose: a switch between two rules flipped a
  // knee 0.15 rad in one frame.
  let forward = rotate(F[J.SpineBase]!, [0, 0, 1]);
  forward = sub(forward, scale(u, dot(forward, u)));
  if (length(forward) < 1e-6) forward = cross(u, rotate(F[J.SpineBase]!, [1, 0, 0]));
  forward = normalize(forward);
  const thigh = sub(readVec3(P, knee), a);
  const side = sub(thigh, scale(u, dot(thigh, u)));
  const ahead = dot(side, forward);
  const pole = normalize(add(sub(side, scale(forward, ahead)), scale(forward, Math.max(POLE_FORWARD, ahead))));
  const kneeAt: Vec3 = [
    a[0] + u[0] * along + pole[0] * off,
    a[1] + u[1] * along + pole[1] * off,
    a[2] + u[2] * along + pole[2] * off,
  ];
  const ankleAt: Vec3 = [a[0] + u[0] * d, a[1] + u[1] * d, a[2] + u[2] * d];
  // Each bone turns the shortest way from where it points to where it must, its twist kept (LimbRoots'
  // retargeted thigh carries one: rewritten as a bare swing it jumped 0.3 rad as a lock began).
  const turnThigh = fromUnitVectors(rotate(F[knee]!, REST_DIRECTION[knee]!), normalize(sub(kneeAt, a)));
  const Fk = multiply(turnThigh, F[knee]!);
  const shinBefore = rotate(multiply(turnThigh, F[ankle]!), REST_DIRECTION[ankle]!);
  const Fa = multiply(fromUnitVectors(shinBefore, normalize(sub(ankleAt, kneeAt))), multiply(turnThigh, F[ankle]!));
  writeLocal(shown, knee, F[hip]!, Fk);
  writeLocal(shown, ankle, Fk, Fa);
  writeLocal(shown, foot, Fa, F[foot]!); // the foot as it was in the room
}

/**
 * How far the ankles have passed each other sideways, in hip widths, in the room (anklesPassed's c along
 * the line of the hips, level): below 0 apart, above 0 crossed.
 */
export function anklesApart(pos: ArrayLike<number>): number {
  const hips = sub(readVec3(pos, J.HipLeft), readVec3(pos, J.HipRight));
  hips[1] = 0;
  const width = length(hips);
  if (!(width > 1e-6)) return 0;
  return -dot(sub(readVec3(pos, J.AnkleLeft), readVec3(pos, J.AnkleRight)), hips) / (width * width);
}

/**
 * Joint j of a corrected leg in `shown`, turned no faster from what was shown last frame (`lastShown`)
 * than the larger of `pace(j)` and the step of the pose it corrects (`given` now, `lastGiven` before);
 * written back in place, and returned. A joint that switched source this frame was given from what was
 * shown, its correction in it (Inertializer.showCorrected): its own step is from there, not from last
 * frame's given pose (which left the correction out, so the step read as the whole correction: a knee
 * 0.057 rad in one frame at a new connection under a held foot, validation cross-legs).
 */
export function paceSlot(
  shown: Float64Array,
  j: number,
  given: Quat,
  lastShown: ArrayLike<number>,
  lastGiven: ArrayLike<number>,
  switched: ArrayLike<number> | null,
  pace: (j: number) => number,
): Quat {
  let q = jointRotation(shown, 0, j);
  const before = jointRotation(lastShown, 0, j);
  const from = switched?.[j] ? lastShown : lastGiven;
  const limit = Math.max(pace(j), angleBetween(given, jointRotation(from, 0, j)));
  const step = angleBetween(q, before);
  if (step > limit) {
    q = slerp(before, q, limit / step);
    writeVec3(shown, j, toRotationVector(q));
  }
  return q;
}

/**
 * A correction of some slots of the shown pose (LegsApart's legs, ArmsClear's upper arms), one group of
 * slots a limb: it comes and goes no faster than `pace` beyond the pose's own step (paceSlot), and once a
 * limb is no longer corrected it goes back to the pose given the same way, then the pose is shown as it is.
 */
export class PacedCorrection {
  private readonly lastShown = new Float64Array(FEATURE_SIZE);
  private readonly lastGiven = new Float64Array(FEATURE_SIZE);
  private readonly given = new Float64Array(FEATURE_SIZE);
  private hasLast = false;
  /** Per group, its correction has not yet come back to the pose given. */
  private readonly settling: boolean[];
  /** Per joint, the angle (rad) between the pose given and the one shown; 0: none. */
  readonly offsets = new Float32Array(JOINT_COUNT);

  constructor(private readonly groups: readonly (readonly number[])[]) {
    this.settling = groups.map(() => false);
  }

  reset(): void {
    this.offsets.fill(0);
    this.hasLast = false;
    this.settling.fill(false);
  }

  /** Before the frame's correction: keeps the pose given (the groups' slots of `shown`). */
  begin(shown: ArrayLike<number>): void {
    this.offsets.fill(0);
    for (const g of this.groups) for (const j of g) copySlot(shown, this.given, j);
  }

  /**
   * After it, in place on `shown`: each group `moved` (or still going back) paced; `dropped[k]`: group k
   * goes back to the pose given at once (a leg whose foot FootLock holds). True where `shown` differs
   * from the pose given.
   */
  end(
    shown: Float64Array,
    moved: readonly boolean[],
    switched: ArrayLike<number>,
    pace: (j: number) => number,
    dropped: ArrayLike<number> | null = null,
  ): boolean {
    let differs = false;
    for (let k = 0; k < this.groups.length; k++) {
      const slots = this.groups[k]!;
      if (dropped?.[k]) this.settling[k] = false;
      if (!moved[k] && !this.settling[k]) continue;
      let off = 0;
      for (const j of slots) {
        const given = jointRotation(this.given, 0, j);
        const q = this.hasLast
          ? paceSlot(shown, j, given, this.lastShown, this.lastGiven, switched, pace)
          : jointRotation(shown, 0, j);
        this.offsets[j] = angleBetween(q, given);
        off = Math.max(off, this.offsets[j]!);
      }
      this.settling[k] = off > SETTLED;
      if (!this.settling[k]) for (const j of slots) copySlot(this.given, shown, j);
      else differs = true;
    }
    for (const g of this.groups)
      for (const j of g) {
        copySlot(shown, this.lastShown, j);
        copySlot(this.given, this.lastGiven, j);
      }
    this.hasLast = true;
    return differs;
  }
}

/** A correction this small (rad) is over: the pose given is shown as it is. */
const SETTLED = 1e-5;

/** Joint j's slot for world frame Fj under parent frame Fp. */
function writeLocal(shown: Float64Array, j: number, Fp: Quat, Fj: Quat): void {
  writeVec3(shown, j, toRotationVector(multiply(conjugate(Fp), Fj)));
}

/** Joint j's slot (3 values) from one pose into another. */
export function copySlot(from: ArrayLike<number>, to: Float64Array, j: number): void {
  for (let a = 0; a < 3; a++) to[j * 3 + a] = from[j * 3 + a]!;
}
