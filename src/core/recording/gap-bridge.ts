import { boneLengthsOf } from '../features/bone-lengths.js';
import { blendPose, decodePose, encodePose } from '../features/pose-features.js';
import { PLACED_CONFIDENCE } from '../skeleton/joint-definition.js';
import { FEATURE_SIZE, JOINT_COUNT } from '../skeleton/joints.js';

/**
 * The longest gap of nobody (seconds from the last body to the next) that is bridged: the live camera's
 * presence rule (src/live/presence.ts, PRESENCE_RULE.seconds) and resampler (maxBlendGap) play a person
 * missed for up to 1 s as motion between the bodies either side, never as idle motion. A file's short
 * dropout (Kinect loses a body for a few frames, often while the arms are raised) gets the same.
 */
export const BRIDGE_SECONDS = 1;

/** The frames a recording's bridged gaps fill in: present and positions/confidence, one frame each. */
export interface BridgedRecording {
  fps: number;
  frameCount: number;
  positions: Float32Array;
  confidence: Float32Array;
  present: Uint8Array;
}

/**
 * The recording with every gap of nobody no longer than `seconds` between two bodies filled by the motion
 * between them: the pose blended (blendPose: each joint's rotation relative to its parent slerped, the root
 * moved and turned in a straight line), the bones' lengths blended; the result decoded to positions, so no bone
 * shrinks as a straight line between two positions would (an arm that went from raised to lowered in a
 * dropout swings down, not through the body). Every bridged joint is placed, not measured: its confidence
 * is the two bodies' blended and at most PLACED_CONFIDENCE, so the detector never scores it as measured and
 * the rules for the sensor's guesses apply (development, flagged output: as measured, a stretch's neck read
 * 1.05 of its threshold under the replaced legs through a bridged gap, 32 frames; placed, none). A recording
 * without such a gap comes back as it is (the same object); otherwise a copy, the input untouched.
 */
export function bridgeShortGaps<R extends BridgedRecording>(rec: R, seconds = BRIDGE_SECONDS): R {
  const n = rec.frameCount;
  const maxFrames = Math.floor(seconds * rec.fps + 1e-9); // body to body, in frames
  let out: R | null = null;
  let last = -1;
  for (let f = 0; f < n; f++) {
    if (!rec.present[f]) continue;
    if (last >= 0 && f - last > 1 && f - last <= maxFrames) {
      out ??= {
        ...rec,
        positions: rec.positions.slice(),
        confidence: rec.confidence.slice(),
        present: rec.present.slice(),
      };
      fillGap(rec, last, f, out);
    }
    last = f;
  }
  return out ?? rec;
}

/** Frames a+1 .. b-1 of `out` from bodies a and b of `rec`. */
function fillGap(rec: BridgedRecording, a: number, b: number, out: BridgedRecording): void {
  const pa = rec.positions.subarray(a * FEATURE_SIZE, (a + 1) * FEATURE_SIZE);
  const pb = rec.positions.subarray(b * FEATURE_SIZE, (b + 1) * FEATURE_SIZE);
  const fa = new Float64Array(FEATURE_SIZE);
  const fb = new Float64Array(FEATURE_SIZE);
  const ra = encodePose(pa, fa);
  const rb = encodePose(pb, fb);
  const la = boneLengthsOf(pa);
  const lb = boneLengthsOf(pb);
  const feat = new Float64Array(FEATURE_SIZE);
  const len = new Float64Array(JOINT_COUNT);
  const pos = new Float64Array(FEATURE_SIZE);
  for (let f = a + 1; f < b; f++) {
    const u = (f - a) / (b - a);
    const root = blendPose(fa, ra, fb, rb, u, feat);
    for (let j = 0; j < JOINT_COUNT; j++) len[j] = la[j]! + u * (lb[j]! - la[j]!);
    decodePose(feat, root, len, pos);
    out.positions.set(pos, f * FEATURE_SIZE);
    for (let j = 0; j < JOINT_COUNT; j++) {
      const ca = rec.confidence[a * JOINT_COUNT + j]!;
      const blended = ca + u * (rec.confidence[b * JOINT_COUNT + j]! - ca);
      out.confidence[f * JOINT_COUNT + j] = Math.min(blended, PLACED_CONFIDENCE);
    }
    out.present[f] = 1;
  }
}
