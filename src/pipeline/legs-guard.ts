import { anklesPassed, canonicalPose, FEATURE_SIZE } from '../core/index.js';

/**
 * How close (the legs contact's c, in hip widths; contact-channels.ts) the shown ankles may already be when a
 * guess would bring them closer still. In validation cross-legs 200034 the operator began to cross while
 * Kinect guessed the ankle behind: the shown legs stood at c = -0.13, which our own detector on the output
 * reads as a crossing's start, for the 0.2 s until the detector could judge the measured legs (33 output
 * frames flagged). -0.3 (GUESSED_LEGS_LIMIT) also replaced the legs of a person standing feet together while
 * both ankles were guessed (validation point 200013: 26 frames, a 52 mm foot slide) where nothing was flagged;
 * -0.2 replaced only the crossing's.
 */
export const GUESSED_LEGS_SHOWN_AT = -0.2;

/**
 * Both legs are replaced while the sensor's guess would bring them together and what is shown is already
 * at a crossing's edge. The detector never judges a guessed joint (measured-evidence.ts), so while Kinect
 * guesses the ankle behind a crossing, nothing flags the legs and GuessHold can only keep them as shown.
 * When what is shown is already nearly crossed, keeping it is showing the start of a crossing; the stored
 * motion is the polite pose to show until the sensor measures the legs again. This is the output's rule,
 * not a score: the legs are reported as replaced for the guess (FLAG_GUESS), never as flagged by a method,
 * and evaluations of the detector do not count it.
 *
 * It starts only after the legs have been held a frame (GuessHold's legs reason): the operator's legs moving
 * in at the switch carried on in the blend (inertialization keeps the pose's velocity) and crossed the
 * shown legs further (c -0.09 -> +0.01) before they turned to the stored pose.
 */
export class GuessedLegsGuard {
  /** The legs are replaced for the guess this frame. */
  guarding = false;
  /** It began this frame (the replacement needs a segment). */
  entered = false;
  private heldBefore = false;
  private readonly scratch = new Float64Array(FEATURE_SIZE);

  reset(): void {
    this.guarding = false;
    this.entered = false;
    this.heldBefore = false;
  }

  /**
   * `together`: GuessHold holds the legs this frame (a guessed leg joint would bring the ankles together);
   * `shown`: the pose shown the frame before (null: none).
   */
  update(together: boolean, shown: ArrayLike<number> | null): boolean {
    const was = this.guarding;
    const start =
      this.heldBefore && shown !== null && anklesPassed(canonicalPose(shown, 0, this.scratch)) > GUESSED_LEGS_SHOWN_AT;
    this.heldBefore = together;
    this.guarding = together && (was || start);
    this.entered = this.guarding && !was;
    return this.guarding;
  }
}
