import {
  add,
  ARM_BONES,
  BODY,
  closestPoints,
  conjugate,
  cross,
  decodePose,
  FEATURE_SIZE,
  fromAxisAngle,
  J,
  JOINT_COUNT,
  length,
  multiply,
  normalize,
  type Quat,
  readVec3,
  type RootTransform,
  rotate,
  sub,
  toRotationVector,
  type Vec3,
  writeVec3,
} from '../core/index.js';
import { PacedCorrection } from './leg-ik.js';

/** The arms: the shoulder they turn about, the upper arm's slot, and the joints that upper arm carries. */
export const CLEAR_ARMS = (['Left', 'Right'] as const).map((side) => ({
  side: side === 'Left' ? ('left' as const) : ('right' as const),
  shoulder: J[`Shoulder${side}`],
  elbow: J[`Elbow${side}`],
  carried: [J[`Elbow${side}`], J[`Wrist${side}`], J[`Hand${side}`], J[`HandTip${side}`], J[`Thumb${side}`]],
}));

/**
 * How far (m) outside the body's capsules a moved arm is put (the judge counts any depth over 0). Ahead of
 * the capsule, so that the paced correction has begun when the arm reaches it: at 5 mm it lagged a fast
 * blend (stretch 610058: 4 frames left, up to 8 mm deep); at 2 cm, none.
 */
const CLEAR = 0.02;
/** Turns of the upper arm per frame to step out of the capsules (each to the deepest one left). */
const ITERATIONS = 4;
/** The largest single turn (rad): a deeper arm is taken out over frames, at the pace. */
const MAX_TURN = 0.5;

/**
 * A blending arm is never shown through the head or the torso. A blend turns each joint the short way on
 * its own, and over a large turn that way can carry the forearm across the body: back from nobody
 * tracked in development stretch 610058 the upper arms (shown raised, the operator's lowered, 3 rad
 * apart) swung down in front, a forearm through the head for 7 frames and then the torso for 9, and our
 * own detector flagged the swing. Where the blended arm's forearm or hand would enter the body's
 * capsules (src/core/skeleton/body-capsules.ts, the judge's own), the upper arm turns about the shoulder,
 * away from the body line, until they are clear; the elbow, wrist and hand keep their own rotations. As
 * LegsApart does for the legs, the correction comes and goes no faster than the operator's own fast pace
 * beyond the pose's own step, and is part of the shown pose (Inertializer.showCorrected).
 */
export class ArmsClear {
  private readonly pos = new Float64Array(FEATURE_SIZE);
  private readonly frames: Quat[] = new Array<Quat>(JOINT_COUNT);
  private readonly paced = new PacedCorrection(CLEAR_ARMS.map((arm) => [arm.elbow]));
  /** Per joint, the angle (rad) between the pose given and the one shown; 0: none. */
  readonly offsets = this.paced.offsets;

  reset(): void {
    this.paced.reset();
  }

  /**
   * In place on `shown` (the blended pose, 75) at `root`, decoded with bone lengths L. `blending[k]`: arm
   * k (CLEAR_ARMS) blends. `pace(j)`, `switched`: as LegsApart.apply. True where the shown arms differ
   * from the pose given.
   */
  apply(
    shown: Float64Array,
    root: RootTransform,
    L: ArrayLike<number>,
    blending: ArrayLike<boolean>,
    pace: (j: number) => number,
    switched: ArrayLike<number>,
  ): boolean {
    this.paced.begin(shown);
    const moves = [false, false];
    if (blending[0] || blending[1]) {
      decodePose(shown, root, L, this.pos, this.frames);
      for (let k = 0; k < CLEAR_ARMS.length; k++) if (blending[k]) moves[k] = this.clear(k, shown);
    }
    return this.paced.end(shown, moves, switched, pace);
  }

  /** Turns arm k's upper arm out of the capsules (this.pos and this.frames kept in step); true if it moved. */
  private clear(k: number, shown: Float64Array): boolean {
    const { side, shoulder, elbow, carried } = CLEAR_ARMS[k]!;
    const P = this.pos;
    const F = this.frames;
    const s = readVec3(P, shoulder);
    let moved = false;
    for (let it = 0; it < ITERATIONS; it++) {
      let depth = 0;
      let onArm: Vec3 | null = null;
      let onBody: Vec3 | null = null;
      for (const [a, b, ra] of ARM_BONES[side]) {
        for (const [c, d, rb] of BODY) {
          const [pa, pb] = closestPoints(readVec3(P, a), readVec3(P, b), readVec3(P, c), readVec3(P, d));
          const deep = ra + rb + CLEAR - length(sub(pa, pb));
          if (deep > depth) [depth, onArm, onBody] = [deep, pa, pb];
        }
      }
      if (!onArm || !onBody) break;
      // Away from the body line; on it, out to the arm's own side.
      let away = sub(onArm, onBody);
      if (length(away) < 1e-6) away = rotate(F[J.SpineShoulder]!, [side === 'left' ? 1 : -1, 0, 0]);
      const r = sub(onArm, s);
      const axis = cross(r, normalize(away));
      const reach = length(r);
      if (length(axis) < 1e-6 || reach < 1e-3) break;
      const turn = fromAxisAngle(normalize(axis), Math.min(MAX_TURN, depth / reach));
      for (const j of carried) {
        writeVec3(P, j, add(s, rotate(turn, sub(readVec3(P, j), s))));
        F[j] = multiply(turn, F[j]!);
      }
      moved = true;
    }
    if (moved) writeVec3(shown, elbow, toRotationVector(multiply(conjugate(F[shoulder]!), F[elbow]!)));
    return moved;
  }
}
