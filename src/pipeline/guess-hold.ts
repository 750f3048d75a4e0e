import {
  anklesPassed,
  canonicalPose,
  FEATURE_SIZE,
  J,
  JOINT_COUNT,
  measuredSlots,
  rotationVectorAngle,
} from '../core/index.js';
import type { PreparedFrame } from './input-check.js';

/** The longest a joint guessed as someone steps in keeps the idle motion's rotation (1 s at 30 fps). */
export const STEP_IN_HOLD_FRAMES = 30;
/**
 * How far (rad) a joint guessed at a step-in must be from what the idle motion showed to be held: a guess
 * turned over (the upside-down hand was 2.9 rad away), not a placed one near it. A reader's placed joint (a
 * BVH rig's hand along the forearm, Kinect v1's and the webcam's hand tips) stays "guessed" for good, so it
 * was held the whole second and then turned to the input by itself, 4 to 12.6 times that joint's own 99th
 * percentile step (the real Kinect views with someone stepping in after 1 s of nobody; validation's as
 * well as training's). With this gate those seams are within the operator's p99 again and the upside-down
 * hand is still held.
 */
export const STEP_IN_FLIP = 1;

/**
 * The closest a guess may bring the ankles sideways (the legs contact's c, in hip widths; contact-channels.ts):
 * the edge of feet together. Past it, our own detector reads the start of a crossing: a guessed ankle
 * sliding in from -0.59 to -0.10 during a nod was 25 output frames it flagged (validation 200014). -0.2, -0.3
 * and -0.4 measured the same flagged output; -0.4 held more (worst foot slide 408 -> 417 mm).
 */
export const GUESSED_LEGS_LIMIT = -0.3;

/** The leg joints a legs-contact hold keeps: each rotation's bone (thigh, shin, foot) moves an ankle. */
const LEG_SLOTS = [J.KneeLeft, J.AnkleLeft, J.FootLeft, J.KneeRight, J.AnkleRight, J.FootRight];

/** Why a joint is held (0: not held). */
const STEP_IN = 1;
const LEGS = 2;

/**
 * A joint the sensor only guesses is no pose to show where the guess is what the customer should not see.
 * Such a joint keeps its rotation of the frame before while the reason lasts (at a step-in the idle
 * motion's, for the legs the input as shown: holdGuessedLegs says why), then blends from there to the input
 * like any live input jump (JointSources). Two reasons, each narrow:
 * - A step-in. A hand guessed upside down as a person walked in swung half a turn through the body on its
 *   way from the idle motion (validation gesture 200023: the one frame of an arm in the torso, and 27
 *   frames our own detector flagged). So a joint whose rotation rests on a guessed joint in the first frame
 *   after nobody was tracked keeps what the idle motion showed, while it stays guessed (at most
 *   STEP_IN_HOLD_FRAMES frames), when the guess is turned over from it (STEP_IN_FLIP).
 * - Legs the guess brings together. Kinect guesses a hidden ankle, and the guess wanders: during a nod it slid
 *   one ankle in until the feet nearly met, which our own detector on the output reads as a crossing
 *   (validation: 54 of the 127 output frames it flagged). While a leg joint is guessed and the input would
 *   show the ankles past GUESSED_LEGS_LIMIT, the leg joints keep what they were; they let go once the legs
 *   are measured or the guess is back on its own side. The measured leg joints are kept too: where the
 *   operator began a crossing with the ankle behind guessed, the measured front leg walked on beside the
 *   held guess and brought the shown ankles past each other (validation cross-legs 200034, c -0.13 ->
 *   +0.17). What is then shown nearly crossed is replaced (legs-guard.ts).
 * Holding every guess was measured and dropped: a frozen hand or shin while the rest of the limb moves is a
 * pose of its own (the real Kinect views: flagged output 209 -> 1,140; validation foot slide 408 -> 3,900 mm),
 * and holding the legs' guesses always slid the feet 3.9 m, each release blending the foot across to where
 * the sensor put it. The autoencoder never sees this: it scores the input as it came, its guesses masked
 * (measured-evidence.ts).
 */
export class GuessHold {
  /**
   * Two buffers in turn for the input as shown (75): the one returned is kept as the frame before's input
   * (JointSources) while the next frame is written into the other.
   */
  private readonly buffers = [new Float32Array(FEATURE_SIZE), new Float32Array(FEATURE_SIZE)];
  private turn = 0;
  /** Per joint, 1 where a hold ended this frame: blend from what was shown to the input. */
  readonly released = new Uint8Array(JOINT_COUNT);
  /** Per joint, why it is held (STEP_IN, LEGS; 0: not held). */
  private readonly reason = new Uint8Array(JOINT_COUNT);
  /** Per joint, frames a step-in hold has lasted. */
  private readonly held = new Int32Array(JOINT_COUNT);
  private readonly rotations = new Float32Array(FEATURE_SIZE);
  /** Per joint, 1 where its rotation's bone was measured this frame (measuredSlots). */
  private readonly measured = new Uint8Array(JOINT_COUNT);
  private readonly scratch = new Float64Array(FEATURE_SIZE);
  /** The next tracked frame is the first after nobody (or the very first). */
  private stepIn = true;
  /** This frame a guessed leg joint would bring the ankles past GUESSED_LEGS_LIMIT, and the legs are held. */
  legsTogether = false;

  /** Start over, or nobody tracked this frame: the next tracked one is a step-in. */
  reset(): void {
    this.reason.fill(0);
    this.held.fill(0);
    this.released.fill(0);
    this.stepIn = true;
    this.legsTogether = false;
  }

  /**
   * The input as shown for a tracked frame (valid until the frame after next); `shown`: the pose shown the
   * frame before (the idle motion at a step-in; null: nothing shown yet, nothing to hold).
   */
  apply(p: PreparedFrame, shown: ArrayLike<number> | null): Float32Array {
    this.turn ^= 1;
    const f = this.buffers[this.turn]!;
    f.set(p.features);
    this.released.fill(0);
    if (p.confidence) measuredSlots(p.confidence, this.measured);
    else this.measured.fill(1);
    const first = this.stepIn;
    this.stepIn = false;
    for (let j = 0; j < JOINT_COUNT; j++) {
      const guess = this.measured[j] === 0;
      if (first && guess && shown && rotationVectorAngle(shown, j * 3, f, j * 3) > STEP_IN_FLIP)
        this.start(j, STEP_IN, shown);
      else if (this.reason[j] === STEP_IN) {
        if (guess && this.held[j]! < STEP_IN_HOLD_FRAMES) this.held[j]!++;
        else this.release(j);
      }
    }
    this.put(f, STEP_IN);
    // Past the first frame since the reset, the other buffer holds the frame before's input as shown.
    this.holdGuessedLegs(f, shown, first ? shown : this.buffers[this.turn ^ 1]!);
    this.put(f, LEGS);
    return f;
  }

  /** Writes the held rotations of the joints held for `reason` into f. */
  private put(f: Float32Array, reason: number): void {
    for (let j = 0; j < JOINT_COUNT; j++) {
      if (this.reason[j] !== reason) continue;
      const o = j * 3;
      f[o] = this.rotations[o]!;
      f[o + 1] = this.rotations[o + 1]!;
      f[o + 2] = this.rotations[o + 2]!;
    }
  }

  /**
   * The legs reason, read from `f`: the input as shown so far (its step-in holds in), never the held legs,
   * so a hold ends when the input's guess does. A hold keeps `before`, the input as shown the frame before,
   * not the pose shown: while a blend still runs (a hold released a few frames back) the pose shown
   * carries the inertializer's offset, which goes on being added to what is held, so keeping the shown
   * pose counted it twice and the shown legs jumped by it as the hold began (a development recording beyond
   * validation, yawn 600009: c -0.27 -> -0.02 in one frame, our own detector then read the legs crossed for
   * 66 frames, and a 5.7x seam). Kept so, the blend goes on to the held input as it would have.
   */
  private holdGuessedLegs(f: Float32Array, shown: ArrayLike<number> | null, before: ArrayLike<number> | null): void {
    let guessed = false;
    for (const j of LEG_SLOTS) if (!this.measured[j]) guessed = true;
    const together = guessed && anklesPassed(canonicalPose(f, 0, this.scratch)) > GUESSED_LEGS_LIMIT;
    this.legsTogether = together && shown !== null;
    for (const j of LEG_SLOTS) {
      if (this.reason[j] === LEGS) {
        if (!together) this.release(j);
      } else if (!this.reason[j] && together && shown && before) this.start(j, LEGS, before);
    }
  }

  private start(j: number, reason: number, shown: ArrayLike<number>): void {
    const o = j * 3;
    this.rotations[o] = shown[o]!;
    this.rotations[o + 1] = shown[o + 1]!;
    this.rotations[o + 2] = shown[o + 2]!;
    this.reason[j] = reason;
    this.held[j] = 1;
  }

  private release(j: number): void {
    this.reason[j] = 0;
    this.held[j] = 0;
    this.released[j] = 1;
  }
}
