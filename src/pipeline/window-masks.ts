import {
  CONTACT_CHANNELS,
  CONTACT_SCORED_WITH,
  canonicalPose,
  contactChannelsOf,
  FEATURE_SIZE,
  J,
  JOINT_COUNT,
  type MeasuredJoints,
} from '../core/index.js';
import { contactHintsOf, type Models } from '../models/index.js';
import { PoseHistory } from './history.js';
import { measuredFlags, type PreparedFrame } from './input-check.js';

/** The hand points the face and rest channels read, per side (contact-channels.ts): left, right. */
const HAND_POINTS: readonly (readonly number[])[] = [
  [J.HandLeft, J.HandTipLeft, J.ThumbLeft],
  [J.HandRight, J.HandTipRight, J.ThumbRight],
];
/** The contact channels of each side that those hand points move: face (0, 1) and rest (2, 3). */
const SIDE_CHANNELS: readonly (readonly number[])[] = [
  [0, 2],
  [1, 3],
];
/** A channel counts as moved by the guess past this (they run 0 to 1). */
const MOVED = 1e-4;

/**
 * The measured flags of each window row, which the model's contact channels read (a hand point the
 * sensor inferred or a reader placed is left out: contact-channels.ts), and beside them the flags of the
 * pose as it is shown: the sensor's own guesses counted too. The avatar shows a guessed hand tip where the
 * sensor put it, and the output's judge reads every shown joint (still-polite.ts): a yawn's inferred hand
 * tip at the mouth read 0.98 of its threshold for the detector and 1.07-1.67 for the judge (development
 * yawn 610028, 50 flagged output frames). ShownGuard rates that pose.
 *
 * A guess is a joint not measured now that was measured since the reset, as MeasuredEvidence.guessed: a
 * joint a reader placed (a BVH rig's hand, the webcam's finger tip) is never measured, so never counted.
 * Per frame, `sides` says which hands (bit 0 left, bit 1 right) have a guess that moves their channels;
 * only windows with one are scored again (scoreWindows).
 */
export class WindowMasks {
  private readonly measured: PoseHistory;
  private readonly shown: PoseHistory;
  private readonly sides: PoseHistory;
  private readonly seen = new Uint8Array(JOINT_COUNT);
  private readonly flags = new Uint8Array(JOINT_COUNT);
  private readonly shownFlags = new Uint8Array(JOINT_COUNT);
  private readonly side = new Uint8Array(1);
  private readonly rowSides: Uint8Array;
  private readonly channels = new Float32Array(2 * CONTACT_CHANNELS);
  private readonly scratch = new Float64Array(FEATURE_SIZE);
  private readonly mask: MeasuredJoints = { flags: this.flags, offset: 0 };
  private readonly shownMask: MeasuredJoints = { flags: this.shownFlags, offset: 0 };

  /** False for a model whose contact channels read no hand (or that has none): nothing to score again. */
  private readonly readsHands: boolean;

  constructor(
    readonly capacity: number,
    models: Pick<Models, 'card'>,
  ) {
    this.readsHands = contactHintsOf(models.card).some((k) => k === 'face' || k === 'rest');
    this.measured = new PoseHistory(capacity, JOINT_COUNT);
    this.shown = new PoseHistory(capacity, JOINT_COUNT);
    this.sides = new PoseHistory(capacity, 1);
    this.rowSides = new Uint8Array(capacity);
  }

  /** Nobody tracked: the windows start again, and so does what has been seen. */
  clear(): void {
    this.measured.clear();
    this.shown.clear();
    this.sides.clear();
    this.seen.fill(0);
  }

  /** Becomes a copy of `other` (same capacity): a checkpoint to go back to. */
  copyFrom(other: WindowMasks): void {
    this.measured.copyFrom(other.measured);
    this.shown.copyFrom(other.shown);
    this.sides.copyFrom(other.sides);
    this.seen.set(other.seen);
  }

  /** Reads the next tracked frame's flags; window and windowWith take them, push keeps them. */
  take(p: PreparedFrame): void {
    measuredFlags(p, this.flags);
    let sides = 0;
    for (let j = 0; j < JOINT_COUNT; j++) this.shownFlags[j] = this.flags[j] || this.seen[j] ? 1 : 0;
    if (this.readsHands)
      for (let s = 0; s < 2; s++) if (HAND_POINTS[s]!.some((j) => !this.flags[j] && this.seen[j])) sides |= 1 << s;
    if (sides) {
      // Only a guess that moves its hand's channels (near the face or the hip) needs the pose scored again.
      const c = this.channels;
      const pose = canonicalPose(p.features, 0, this.scratch);
      contactChannelsOf(pose, c, 0, CONTACT_CHANNELS, this.mask);
      contactChannelsOf(pose, c, CONTACT_CHANNELS, CONTACT_CHANNELS, this.shownMask);
      for (let s = 0; s < 2; s++) {
        const moved = SIDE_CHANNELS[s]!.some((k) => Math.abs(c[k]! - c[CONTACT_CHANNELS + k]!) > MOVED);
        if (!moved) sides &= ~(1 << s);
      }
    }
    this.side[0] = sides;
  }

  /** Keeps the frame last taken. */
  push(): void {
    this.measured.push(this.flags);
    this.shown.push(this.shownFlags);
    this.sides.push(this.side);
    for (let j = 0; j < JOINT_COUNT; j++) if (this.flags[j]) this.seen[j] = 1;
  }

  /** The newest `frames` rows' measured and shown flags (frames * 25 each); returns the window's sides. */
  window(frames: number, measured: Uint8Array, shown: Uint8Array): number {
    this.measured.window(frames, measured);
    this.shown.window(frames, shown);
    return orOf(this.sides.window(frames, this.rowSides.subarray(0, frames)));
  }

  /** window() as it would be after push(), without pushing (the live pipeline pushes once it is scored). */
  windowWith(frames: number, measured: Uint8Array, shown: Uint8Array): number {
    this.measured.windowWith(frames, this.flags, measured);
    this.shown.windowWith(frames, this.shownFlags, shown);
    return orOf(this.sides.windowWith(frames, this.side, this.rowSides.subarray(0, frames)));
  }
}

function orOf(a: Uint8Array): number {
  let v = 0;
  for (const x of a) v |= x;
  return v;
}

/** The joints whose scores rest on each side's hand points (bit 0 left, bit 1 right). */
export const SIDE_SCORED: readonly (readonly number[])[] = SIDE_CHANNELS.map((cs) =>
  cs.map((c) => CONTACT_SCORED_WITH[c]!),
);
