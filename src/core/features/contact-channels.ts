import { FEATURE_SIZE, J, JOINT_COUNT } from '../skeleton/joints.js';
import type { MeasuredJoints } from './face-proximity.js';
import { FACE_PROXIMITY_CHANNELS, canonicalPose, counts, faceProximityOf } from './face-proximity.js';

/**
 * Contact channels: the reliability model's second input (`proximity`), the face proximity of each hand
 * and, for models trained with them, three resting postures a customer should not see. The autoencoder
 * reconstructs these beside the 75 rotations; each channel scores one joint alone (the model card's
 * proximity.scoredWith). Rotations spread a posture over many joints that polite motion also moves; a
 * contact says it in one number that appropriate motion keeps near 0.
 *
 * All from the pose decoded on the canonical skeleton (every body the same size), heading removed, so
 * x runs along the hips towards the performer's left:
 *   0, 1  face: exp(-(d / 0.15 m)^2), d the nearest of Hand, HandTip, Thumb to the Head (face-proximity.ts).
 *   2, 3  hand at rest where it should not be, left and right: the larger of
 *         - hand at its hip: sigmoid((0.10 m - d) / 0.01 m), d the nearer of Hand, Wrist to the same-side Hip
 *           (in a front pocket about 0.09 m, hanging at the side 0.12 m or more; hands on the hips sit about
 *           as far as hanging hands, so this does not catch them: their elbows do, but real people rest
 *           their elbows that far out too), and
 *         - arms crossed: sigmoid(-c / 0.02 m), c the larger of how far each wrist is on its own side of
 *           the chest's midline (SpineShoulder), so c < 0 only when both wrists have crossed it.
 *   4, 5  legs crossed (the same value twice, one per foot): the shins cross, seen from the front.
 *         sigmoid((c - 0.25) / 0.04), c how far the ankles have passed each other sideways, in hip widths
 *         (-(left ankle x - right ankle x) / (left hip x - right hip x)): standing apart c is about -0.5
 *         to -2.5, feet together (5-10 cm) -0.3 to -0.6, one foot ahead of the other on a line about 0,
 *         crossed 0.3-0.7 (the generator's crossed legs, middle of the span: medians 0.18-0.59 over
 *         eight seeds). So feet that are merely close or staggered stay near 0; a shin over the other is
 *         near 1. Not lower than 0.25 because a webcam's landmark depth noise scatters c around a
 *         feet-together stance (validation, webcam view: 90th percentile -0.01, 99th 0.34). Hip widths,
 *         not metres: the same for every body (the decoded pose is canonical).
 * Only measured joints place a contact (when the caller gives the frame's mask, MeasuredJoints): a Hand,
 * HandTip or Thumb that the sensor only inferred or a reader placed along the limb (a BVH rig without
 * hands, Kinect v1 without tips, the webcam's extrapolated finger tip) is left out and the Wrist stands
 * in, so a guessed hand near the hip is no pocket and a guessed straight finger is no touch. The training
 * export and the runtime pass the same mask (src/training/recording-features.ts, src/pipeline).
 * The thresholds in these were read off the generator's behaviours and the real Kinect v2 recordings of
 * the training and validation splits (MODEL_CARD.md, "Design choices").
 */
export const CONTACT_CHANNELS = 6;
/** What each channel says (the card's proximity.kinds, read by the explanation panel); the channels of
 * one kind also share one real calibration margin. */
export const CONTACT_KINDS = ['face', 'face', 'rest', 'rest', 'legs', 'legs'] as const;
export type ContactKind = (typeof CONTACT_KINDS)[number];
/** The joint each channel scores (the card's proximity.scoredWith). The training export hands these and
 * the kinds to Python in its manifest, so the graph and the card are built from this one list. */
export const CONTACT_SCORED_WITH: readonly number[] = [
  J.HandTipLeft,
  J.HandTipRight,
  J.ThumbLeft,
  J.ThumbRight,
  J.FootLeft,
  J.FootRight,
];
/** The channels in one paragraph, for the model card (written there through the training manifest). */
export const CONTACT_CHANNELS_DESCRIPTION =
  'contactChannels (src/core/features/contact-channels.ts) of each window row, on the pose decoded ' +
  'on the canonical skeleton: 0, 1 face proximity per hand, exp(-(d / 0.15 m)^2), d the smallest Head ' +
  'to Hand / HandTip / Thumb distance; 2, 3 hand at rest where it should not be, per hand, the larger ' +
  'of sigmoid((0.10 m - d) / 0.01 m), d the nearer of Hand / Wrist to the same-side Hip (a hand in a ' +
  'pocket), and sigmoid(-c / 0.02 m), c the larger of how far each wrist is on its own side of the ' +
  'SpineShoulder midline (arms crossed); 4, 5 legs crossed (the shins cross), sigmoid((c - 0.25) / 0.04), ' +
  'c how far the ankles have passed each other sideways in hip widths (the same value for both feet); ' +
  'only measured hand points count (a Hand, HandTip or Thumb the sensor inferred or a reader placed is ' +
  'left out, the Wrist standing in; the face keeps the Hand); ' +
  'channels left then ' +
  `right; the reliability model's input "proximity"`;
/** Channel counts a model may take: the face channels alone (models before the postures), or all. */
export const CONTACT_CHANNEL_COUNTS: readonly number[] = [FACE_PROXIMITY_CHANNELS, CONTACT_CHANNELS];

const sigmoid = (u: number): number => 1 / (1 + Math.exp(-u));
/** Legs channel: how far past each other (hip widths) the ankles are at 0.5, and the sigmoid's width. */
export const LEGS_CROSSED_AT = 0.25;
export const LEGS_CROSSED_WIDTH = 0.04;

function dist(p: ArrayLike<number>, a: number, b: number): number {
  return Math.hypot(p[a * 3]! - p[b * 3]!, p[a * 3 + 1]! - p[b * 3 + 1]!, p[a * 3 + 2]! - p[b * 3 + 2]!);
}

/**
 * The legs channel's c for a pose decoded by canonicalPose: how far the ankles have passed each other
 * sideways, in hip widths (standing apart about -0.5 to -2.5, feet together -0.3 to -0.6, crossed 0.3-0.7).
 */
export function anklesPassed(p: ArrayLike<number>): number {
  const hipWidth = p[J.HipLeft * 3]! - p[J.HipRight * 3]!;
  return -(p[J.AnkleLeft * 3]! - p[J.AnkleRight * 3]!) / Math.max(hipWidth, 1e-6);
}

/** Writes the first `channels` (2 or 6) channels of the pose at features[offset..] to out[outOffset..]. */
export function contactChannels(
  features: ArrayLike<number>,
  offset: number,
  out: { [i: number]: number },
  outOffset: number,
  channels: number = CONTACT_CHANNELS,
  scratch: Float64Array = new Float64Array(FEATURE_SIZE),
  measured?: MeasuredJoints,
): void {
  contactChannelsOf(canonicalPose(features, offset, scratch), out, outOffset, channels, measured);
}

/** contactChannels of a pose already decoded by canonicalPose (one decode for several masks). */
export function contactChannelsOf(
  p: ArrayLike<number>,
  out: { [i: number]: number },
  outOffset: number,
  channels: number = CONTACT_CHANNELS,
  measured?: MeasuredJoints,
): void {
  faceProximityOf(p, out, outOffset, measured);
  if (channels <= FACE_PROXIMITY_CHANNELS) return;
  const mid = p[J.SpineShoulder * 3]!;
  const crossed = sigmoid(-Math.max(p[J.WristLeft * 3]! - mid, mid - p[J.WristRight * 3]!) / 0.02);
  const hip = (hand: number, wrist: number, hipJoint: number): number =>
    sigmoid(
      (0.1 - Math.min(counts(measured, hand) ? dist(p, hand, hipJoint) : Infinity, dist(p, wrist, hipJoint))) / 0.01,
    );
  out[outOffset + 2] = Math.max(hip(J.HandLeft, J.WristLeft, J.HipLeft), crossed);
  out[outOffset + 3] = Math.max(hip(J.HandRight, J.WristRight, J.HipRight), crossed);
  const legs = sigmoid((anklesPassed(p) - LEGS_CROSSED_AT) / LEGS_CROSSED_WIDTH);
  out[outOffset + 4] = legs;
  out[outOffset + 5] = legs;
}

/**
 * The channels of every pose in `rows` (frames * 75) -> frames * channels; `measured` (frames * 25, 1 for a
 * measured joint) leaves out the hand points that were not measured, as contactChannels says.
 */
export function contactChannelRows(
  rows: ArrayLike<number>,
  frames: number,
  channels: number = CONTACT_CHANNELS,
  measured?: ArrayLike<number>,
): Float32Array {
  const out = new Float32Array(frames * channels);
  const scratch = new Float64Array(FEATURE_SIZE);
  const m: MeasuredJoints | undefined = measured ? { flags: measured, offset: 0 } : undefined;
  for (let f = 0; f < frames; f++) {
    if (m) m.offset = f * JOINT_COUNT;
    contactChannels(rows, f * FEATURE_SIZE, out, f * channels, channels, scratch, m);
  }
  return out;
}
