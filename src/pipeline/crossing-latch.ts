import { anklesPassed, canonicalPose, FEATURE_SIZE, PART_NAMES } from '../core/index.js';
import { FLAG_METHODS } from './flags.js';
import { GUESSED_LEGS_SHOWN_AT } from './legs-guard.js';

const LEFT_LEG = PART_NAMES.indexOf('left_leg');
const RIGHT_LEG = PART_NAMES.indexOf('right_leg');

/**
 * Crossed legs stay replaced while they stay crossed. The autoencoder flags a crossing as it happens, but
 * once its window fills with the still, crossed pose it reconstructs it and the score falls (development
 * cross-legs 610052: flagged 3.0-3.9 s, then the legs went back to the operator's, still crossed, and the
 * avatar showed them crossed for 2.3 s). No appropriate motion has the ankles past each other (the model
 * card's posture channels), so legs a method replaced for a crossing keep that method's flag until the
 * operator's ankles are back where shown legs no longer read as a crossing's start (GUESSED_LEGS_SHOWN_AT,
 * c -0.2). Nobody tracked ends it. Released only at the edge of feet together (c -0.3), it held the legs
 * of an operator standing feet together between two crossings for 2.5 s (validation cross-legs 200034).
 */
export class CrossingLatch {
  /** The method bits the legs are held by (0: not latched). */
  private held = 0;
  private readonly scratch = new Float64Array(FEATURE_SIZE);

  reset(): void {
    this.held = 0;
  }

  /** Whether the legs are held this frame beyond their own flags. */
  get holding(): boolean {
    return this.held !== 0;
  }

  /** `state`: part flags after the legs were put together (changed in place); `features`: the input pose. */
  apply(state: Uint8Array, features: ArrayLike<number>): void {
    const bits = (state[LEFT_LEG]! | state[RIGHT_LEG]!) & FLAG_METHODS;
    // Nothing flagged and nothing held: nothing to start or end, so the pose is not decoded.
    if (!bits && !this.held) return;
    const c = anklesPassed(canonicalPose(features, 0, this.scratch));
    if (c <= GUESSED_LEGS_SHOWN_AT) this.held = 0;
    else if (bits && c > 0) this.held = bits;
    if (!this.held) return;
    state[LEFT_LEG]! |= this.held;
    state[RIGHT_LEG]! |= this.held;
  }
}
