import {
  canonicalPose,
  type ContactKind,
  FEATURE_SIZE,
  isMeasured,
  J,
  JOINT_COUNT,
  PARENT,
  PART_COUNT,
  PART_JOINTS,
  PART_NAMES,
} from '../core/index.js';

/**
 * Which autoencoder scores rest on measured joints. A joint the sensor only inferred (Kinect's Inferred,
 * Azure's LOW: a guess that can jump 20 cm) or that a reader placed from its neighbours (a BVH rig with
 * no hands) is not evidence of anything; a score read from one is not used, and a part none of whose
 * scores is usable is untracked, not inappropriate.
 *
 * What each score is read from:
 * - a joint scored by its rotation: its bone, the joint and its parent (the root: SpineBase and the hips);
 * - a hand tip scored by face proximity ('face'): that side's wrist. A hand at the face is a wrist at the
 *   face; the hand, tip and thumb only extend it by a hand's length, and the hand covering the face is
 *   exactly when Kinect infers the Head, so the head is not required;
 * - a thumb scored for a hand at rest where it should not be ('rest'): that side's hand and wrist (a hand
 *   placed along the forearm of a rig without hands hangs by the hip like a hand in a pocket);
 * - a foot scored for crossed legs ('legs'): both hips and both ankles. The crossing is read from the
 *   ankles' sideways places (contact-channels.ts), and a guessed knee hardly moves those: the thigh and
 *   shin are decoded with the canonical lengths, so a knee misplaced sideways turns both bones by about
 *   the same angle the opposite ways and the ankle stays (a unit test moves the knee 15 cm). Requiring the
 *   knees as well left Kinect's crossings unscored: the leg behind is hidden at the knee first (validation
 *   cross-legs, 93 of 1,105 labelled frames caught; 457 with the hips instead, no new false flag). The
 *   ankle behind is hidden next, as the crossing goes on: with one ankle guessed, the measured one past
 *   the hips' midline (CROSS_PAST) is evidence enough, the front leg has crossed over (validation: the
 *   output frames our own detector flagged 727 -> 127, no new false flag; the real views unchanged).
 * A score counts when these were measured in each of the frames it averages (the model card's
 * scoreFrames for rotations, proximityFrames for contacts), so a jump while inferred cannot leak in
 * from the window either; the first frame after a gap counts for the whole window, which the
 * autoencoder fills by repeating it. Nothing here changes the model's inputs: the mask applies to its scores.
 */
export class MeasuredEvidence {
  /** Per joint: 1 when its score may be used for the frame last pushed. */
  readonly usable = new Uint8Array(JOINT_COUNT);
  /** Per part: 1 when none of its joints' scores may be used for the frame last pushed. */
  readonly untracked = new Uint8Array(PART_COUNT);
  /**
   * Per joint: 1 when its score may not be used only for the sensor's own guess: every joint it is read from
   * has been measured since the reset. A joint a reader placed (a BVH rig's hand, the webcam's hand tips)
   * is never measured, so a score resting on it is never the sensor's guess (ShownGuard).
   */
  readonly guessed = new Uint8Array(JOINT_COUNT);
  /** Per joint: 1 once it has been measured since the reset. */
  private readonly seen = new Uint8Array(JOINT_COUNT);
  private readonly sources: readonly (readonly number[])[];
  private readonly frames: Int32Array;
  /** Per joint: frames in a row its sources have been measured. */
  private readonly run = new Int32Array(JOINT_COUNT);
  /** Per joint, 1 for a joint scored by the legs contact. */
  private readonly legs: Uint8Array;
  private readonly scratch = new Float64Array(FEATURE_SIZE);
  /** No frame since the reset: the first one fills the window (the autoencoder repeats it in front). */
  private fresh = true;

  /**
   * contactKinds: per joint, the contact channel that scores it (null: its rotation), from the card.
   * scoreFrames / proximityFrames: frames the model's score averages for the two kinds of joint.
   */
  constructor(contactKinds: readonly (ContactKind | null)[], scoreFrames: number, proximityFrames: number) {
    this.sources = contactKinds.map((kind, j) => evidenceOf(j, kind));
    this.legs = Uint8Array.from(contactKinds, (kind) => (kind === 'legs' ? 1 : 0));
    this.frames = Int32Array.from(contactKinds, (kind) => Math.max(1, kind ? proximityFrames : scoreFrames));
  }

  /** Nobody tracked: the evidence starts again, as the autoencoder's window does. */
  reset(): void {
    this.run.fill(0);
    this.usable.fill(0);
    this.untracked.fill(1);
    this.guessed.fill(0);
    this.seen.fill(0);
    this.fresh = true;
  }

  /** The next tracked frame's confidence (25; null = every joint measured) and its pose features (75). */
  push(confidence: ArrayLike<number> | null, features: ArrayLike<number> | null = null): void {
    const crossed = confidence && features ? measuredAnkleCrossed(confidence, features, this.scratch) : false;
    for (let j = 0; j < JOINT_COUNT; j++) if (!confidence || isMeasured(confidence[j]!)) this.seen[j] = 1;
    for (let j = 0; j < JOINT_COUNT; j++) {
      let ok = true;
      if (confidence) for (const s of this.sources[j]!) if (!isMeasured(confidence[s]!)) ok = false;
      if (!ok && crossed && this.legs[j]) ok = true;
      this.run[j] = !ok ? 0 : this.fresh ? this.frames[j]! : this.run[j]! + 1;
      this.usable[j] = this.run[j]! >= this.frames[j]! ? 1 : 0;
      this.guessed[j] = !this.usable[j] && this.sources[j]!.every((s) => this.seen[s]) ? 1 : 0;
    }
    this.fresh = false;
    for (let q = 0; q < PART_COUNT; q++) {
      this.untracked[q] = PART_JOINTS[PART_NAMES[q]!].every((j) => !this.usable[j]) ? 1 : 0;
    }
  }

  /** Zeroes the scores (25, in place) that may not be used. */
  mask(scores: Float32Array): Float32Array {
    for (let j = 0; j < JOINT_COUNT; j++) if (!this.usable[j]) scores[j] = 0;
    return scores;
  }
}

/** The joints a score of joint j is read from (see the class comment). */
export function evidenceOf(j: number, kind: ContactKind | null): number[] {
  const side = (left: number, right: number): number => (isLeft(j) ? left : right);
  if (kind === 'face') return [side(J.WristLeft, J.WristRight)];
  if (kind === 'rest') return [side(J.WristLeft, J.WristRight), side(J.HandLeft, J.HandRight)];
  if (kind === 'legs') return [J.HipLeft, J.HipRight, J.AnkleLeft, J.AnkleRight];
  const p = PARENT[j]!;
  return p < 0 ? [j, J.HipLeft, J.HipRight] : [j, p];
}

const LEFT = new Set<number>([
  J.ShoulderLeft,
  J.ElbowLeft,
  J.WristLeft,
  J.HandLeft,
  J.HandTipLeft,
  J.ThumbLeft,
  J.HipLeft,
  J.KneeLeft,
  J.AnkleLeft,
  J.FootLeft,
]);
const isLeft = (j: number): boolean => LEFT.has(j);

/**
 * How far past the hips' midline (hip widths, on the canonical skeleton) a measured ankle is a leg that
 * has crossed over. Validation frames with one ankle guessed and both hips measured: labelled crossings
 * sit a median 0.43 past it (95% past 0.03); of the 5,454 others, 388 are past 0.3 (341 in one nose
 * scratch, whose guessed ankle then reads no crossing: no false flag came of it); the real training views
 * never past it (1.36 or more on their own side). 0.2 measured the same but for 3 frames caught.
 */
const CROSS_PAST = 0.3;

/**
 * Both hips measured, one ankle guessed, and the measured one past the hips' midline by CROSS_PAST hip
 * widths: the leg in front has crossed over, so the crossing the legs contact reads is measured evidence.
 */
function measuredAnkleCrossed(
  confidence: ArrayLike<number>,
  features: ArrayLike<number>,
  scratch: Float64Array,
): boolean {
  if (!isMeasured(confidence[J.HipLeft]!) || !isMeasured(confidence[J.HipRight]!)) return false;
  const mL = isMeasured(confidence[J.AnkleLeft]!);
  const mR = isMeasured(confidence[J.AnkleRight]!);
  if (mL === mR) return false;
  const p = canonicalPose(features, 0, scratch);
  const mid = (p[J.HipLeft * 3]! + p[J.HipRight * 3]!) / 2;
  const hw = p[J.HipLeft * 3]! - p[J.HipRight * 3]!;
  if (!(hw > 1e-6)) return false;
  const own = mL ? (p[J.AnkleLeft * 3]! - mid) / hw : (mid - p[J.AnkleRight * 3]!) / hw;
  return own < -CROSS_PAST;
}
