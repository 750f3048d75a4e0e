import {
  decodePose,
  FEATURE_SIZE,
  J,
  JOINT_COUNT,
  length,
  type Quat,
  readVec3,
  type RootTransform,
  sub,
  type Vec3,
} from '../core/index.js';
import { GUESSED_LEGS_LIMIT } from './guess-hold.js';
import { anklesApart, FOOT_LEGS, PacedCorrection, solveLeg } from './leg-ik.js';

/**
 * Blending legs are never shown nearer crossing than the pose they blend to, or than the edge of feet
 * together (GUESSED_LEGS_LIMIT), whichever is nearer. A blend turns each joint the short way on its own,
 * and between two stances that are both apart the legs' joints together can swing an ankle across the
 * other: stepping in from the idle motion (its pelvis bones another performer's, 0.34 rad of twist,
 * which blend at the operator's still pace while the thighs settle at theirs), development nose scratch
 * 610005 showed the ankles at c = +0.08 between stances at -0.51 and -0.86, and our own detector,
 * reading the output, saw crossed legs for 45 frames. Where the blended pose would pass that bound, the
 * blending legs' ankles are moved apart along the hips, in the room, by what it passes it by (shared
 * between the legs that blend), by the same two-bone IK as a held foot (leg-ik.ts); a leg whose foot
 * is held (FootLock) is not moved. The correction grows and shrinks with the blend's own crossing, and
 * no joint turns faster than the operator's own fast pace beyond the pose's own step, on the way in and
 * back to the pose given (unpaced, a new blend that took the correction up moved an ankle 3.04 x its
 * p99; at the operator's recent peak, which is nothing during a dropout, the correction lagged and
 * yawn 610029 kept 27 flagged frames). It is part of the shown pose (Inertializer.showCorrected).
 */
export class LegsApart {
  private readonly pos = new Float64Array(FEATURE_SIZE);
  private readonly frames: Quat[] = new Array<Quat>(JOINT_COUNT);
  private readonly check = new Float64Array(FEATURE_SIZE);
  private readonly paced = new PacedCorrection(FOOT_LEGS.map((leg) => leg.slots));
  /** Per joint, the angle (rad) between the pose given and the one shown; 0: none. */
  readonly offsets = this.paced.offsets;

  reset(): void {
    this.paced.reset();
  }

  /**
   * In place on `shown` (the blended pose, 75) at `root`, against `target` (the pose it blends to),
   * decoded with bone lengths L. `blending[k]`: leg k (FOOT_LEGS) blends; `held[k]`: its foot is held
   * (FootLock), never moved. `pace(j)`: the fastest (rad per frame) the correction of joint j may change,
   * beyond the given pose's own step, so that it comes and goes at the operator's pace; `switched[j]`:
   * joint j switched source this frame (JointSources). True where the shown legs differ from the pose given.
   */
  apply(
    shown: Float64Array,
    target: ArrayLike<number>,
    root: RootTransform,
    L: ArrayLike<number>,
    blending: ArrayLike<boolean>,
    held: ArrayLike<number>,
    pace: (j: number) => number,
    switched: ArrayLike<number>,
  ): boolean {
    this.paced.begin(shown);
    const moves = [false, false];
    const n = FOOT_LEGS.reduce((m, _, k) => m + (blending[k] && !held[k] ? 1 : 0), 0);
    if (n > 0) {
      decodePose(shown, root, L, this.pos, this.frames);
      const now = anklesApart(this.pos);
      const bound =
        now > GUESSED_LEGS_LIMIT
          ? Math.max(GUESSED_LEGS_LIMIT, anklesApart(decodePose(target, root, L, this.check)))
          : now;
      const hips = sub(readVec3(this.pos, J.HipLeft), readVec3(this.pos, J.HipRight));
      hips[1] = 0;
      if (now > bound && length(hips) > 1e-6) {
        // c falls by a for each ankle moved a hip-width vector times a outwards (towards its own hip).
        const share = (now - bound) / n;
        for (let k = 0; k < FOOT_LEGS.length; k++) {
          if (!blending[k] || held[k]) continue;
          const leg = FOOT_LEGS[k]!;
          const out = leg.ankle === J.AnkleLeft ? share : -share;
          const at = readVec3(this.pos, leg.ankle);
          const to: Vec3 = [at[0] + hips[0] * out, at[1], at[2] + hips[2] * out];
          solveLeg(k, shown, this.pos, this.frames, L, to);
          moves[k] = true;
        }
      }
    }
    // No faster than the pace beyond the given pose's own step, from what was shown: a correction that
    // comes or goes with a fast blend goes with it, and back to the pose given over a few frames.
    return this.paced.end(shown, moves, switched, pace, held);
  }
}
