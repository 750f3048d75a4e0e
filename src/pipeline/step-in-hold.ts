import { FEATURE_SIZE, JOINT_COUNT, measuredSlots } from '../core/index.js';
import type { PreparedFrame } from './input-check.js';

/** The longest a joint guessed as someone steps in keeps the idle motion's rotation (1 s at 30 fps). */
export const STEP_IN_HOLD_FRAMES = 30;

/**
 * As someone steps in, a joint the sensor only guesses is no pose to blend the avatar to: a hand guessed
 * upside down as a person walked in swung half a turn through the body on its way from the idle motion
 * (validation gesture 200023: the one frame of an arm in the torso, and 27 frames our own detector
 * flagged). So a joint whose rotation rests on a guessed joint in the first frame after nobody was tracked
 * keeps the rotation the idle motion showed, while it stays guessed (at most STEP_IN_HOLD_FRAMES frames),
 * and then blends from there to the input like any live input jump (JointSources). Only at a step-in:
 * holding every guess mid-motion froze a hand or shin while the rest of the limb moved, a pose of its own
 * (the real Kinect views: flagged output 209 -> 1,140; validation foot slide 408 -> 3,900 mm). The
 * autoencoder never sees this: it scores the input as it came, its guesses masked (measured-evidence.ts).
 */
export class StepInHold {
  /**
   * Two buffers in turn for the input as shown (75): the one returned is kept as the frame before's input
   * (JointSources) while the next frame is written into the other.
   */
  private readonly buffers = [new Float32Array(FEATURE_SIZE), new Float32Array(FEATURE_SIZE)];
  private turn = 0;
  /** Per joint, 1 where a hold ended this frame: blend from what was shown to the input. */
  readonly released = new Uint8Array(JOINT_COUNT);
  /** Per joint, frames held so far (0: not held). */
  private readonly held = new Int32Array(JOINT_COUNT);
  private readonly rotations = new Float32Array(FEATURE_SIZE);
  /** Per joint, 1 where its rotation's bone was measured this frame (measuredSlots). */
  private readonly measured = new Uint8Array(JOINT_COUNT);
  /** The next tracked frame is the first after nobody (or the very first). */
  private stepIn = true;

  /** Start over, or nobody tracked this frame: the next tracked one is a step-in. */
  reset(): void {
    this.held.fill(0);
    this.released.fill(0);
    this.stepIn = true;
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
      const o = j * 3;
      if (first && guess && shown) {
        this.rotations[o] = shown[o]!;
        this.rotations[o + 1] = shown[o + 1]!;
        this.rotations[o + 2] = shown[o + 2]!;
        this.held[j] = 1;
      } else if (this.held[j]) {
        if (guess && this.held[j]! < STEP_IN_HOLD_FRAMES) this.held[j]!++;
        else {
          this.held[j] = 0;
          this.released[j] = 1;
        }
      }
      if (!this.held[j]) continue;
      f[o] = this.rotations[o]!;
      f[o + 1] = this.rotations[o + 1]!;
      f[o + 2] = this.rotations[o + 2]!;
    }
    return f;
  }
}
