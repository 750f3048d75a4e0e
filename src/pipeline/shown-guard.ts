import { JOINT_COUNT, PART_COUNT, PART_JOINTS, PART_NAMES } from '../core/index.js';
import { type FlagSettings, flagsItsPart, PartFlagger } from './flags.js';

const LEFT_ARM = PART_NAMES.indexOf('left_arm');
const RIGHT_ARM = PART_NAMES.indexOf('right_arm');

/**
 * A part replaced while the sensor only guesses it and the guess, as shown, is what the customer should not
 * see. The detector never judges a guess (measured-evidence.ts): a Kinect hand hidden under the other arm
 * in an arms-crossed pose is guessed for seconds, nothing flags the arm, and the avatar showed the guessed
 * hand tucked in, which our own detector on the output flagged (the released test split: arms-crossed 167
 * of its 336 flagged output frames; the development set, 433 of 964).
 *
 * So a second PartFlagger rates the pose as it would be shown: the same autoencoder scores before the
 * evidence mask, with the sensor's guessed hand points counted in the contact channels (window-masks.ts:
 * the avatar shows a guessed hand tip at the mouth too), the same thresholds, hysteresis and dwell, which
 * is what the output's judge runs. Where it holds a part the detector does not, and one of the part's
 * scores was masked for the sensor's own guess or rests on a hand point the sensor guessed
 * (MeasuredEvidence.guessed, useMeasured: never for a joint a reader placed), the part is replaced from
 * the library until it lets go. Arms only: legs have GuessHold and GuessedLegsGuard, and on every part the guard flagged
 * validation cross-legs. This is the output's rule, not a detection: the part carries FLAG_GUESS, and the
 * detector's evaluations never read it.
 */
export class ShownGuard {
  private readonly flagger = new PartFlagger();
  /** Per part: 1 while it is replaced for the guess shown. */
  readonly guarding = new Uint8Array(PART_COUNT);
  /** Per part: 1 when its guard began this frame. */
  readonly entered = new Uint8Array(PART_COUNT);
  private readonly next = new Uint8Array(PART_COUNT);

  reset(): void {
    this.flagger.reset();
    this.guarding.fill(0);
    this.entered.fill(0);
  }

  /**
   * `shown`: per joint, the raw score over its threshold (the pose as shown); `detected`: the detector's
   * part state (0: not replaced); `guessed`: per joint, 1 where the score was masked for the sensor's guess.
   */
  update(
    shown: ArrayLike<number>,
    detected: ArrayLike<number>,
    guessed: ArrayLike<number> | undefined,
    s: FlagSettings,
  ): void {
    this.flagger.update(shown, null, s);
    const held = this.flagger.state;
    for (let q = 0; q < PART_COUNT; q++) {
      if (q !== LEFT_ARM && q !== RIGHT_ARM) {
        this.next[q] = 0;
        continue;
      }
      let guess = false;
      if (guessed) for (const j of PART_JOINTS[PART_NAMES[q]!]) if (guessed[j] && flagsItsPart(j)) guess = true;
      this.next[q] = held[q] !== 0 && detected[q] === 0 && (guess || this.guarding[q] !== 0) ? 1 : 0;
    }
    for (let q = 0; q < PART_COUNT; q++) {
      this.entered[q] = this.next[q] && !this.guarding[q] ? 1 : 0;
      this.guarding[q] = this.next[q]!;
    }
  }
}

/** Scores over thresholds, per joint (scratch for ShownGuard's input). */
export function ratiosOf(scores: ArrayLike<number>, thresholds: ArrayLike<number>, out: Float64Array): Float64Array {
  for (let j = 0; j < JOINT_COUNT; j++) out[j] = scores[j]! / thresholds[j]!;
  return out;
}
