import { boneLengthsOf } from '../features/bone-lengths.js';
import { blendPose, decodePose, encodePose, type RootTransform } from '../features/pose-features.js';
import { PLACED_CONFIDENCE } from '../skeleton/joint-definition.js';
import { FEATURE_SIZE, JOINT_COUNT } from '../skeleton/joints.js';

/**
 * The longest gap of nobody (seconds from the last body to the next) that is bridged: the live camera's
 * presence rule (src/live/presence.ts, PRESENCE_RULE.seconds) and resampler (maxBlendGap) play a person
 * missed for up to 1 s as motion between the bodies either side, never as idle motion. A file's short
 * dropout (Kinect loses a body for a few frames, often while the arms are raised) gets the same.
 */
export const BRIDGE_SECONDS = 1;

/**
 * The longest gap between two measured frames across which the frames between still count as measured:
 * their positions blended linearly (a reader's resampling, the live resampler's ticks). 0.1 s: a 15 fps
 * camera's every other tick, with jitter, and a frame or two dropped at 24-30 fps (every drop in the
 * Kinect v2 recordings we have is one frame, 67 ms). A slower source's own step (a 5 fps file, a slow
 * PC's pose rate) counts up to 1.5 times itself. Across a longer gap nothing was measured: it is bridged,
 * up to BRIDGE_SECONDS, and placed.
 */
export const MEASURED_GAP_SECONDS = 0.1;

/**
 * The longest gap between two measured frames whose frames between count as measured, for a source whose
 * own step between frames (or estimates) is `ownStep` seconds: 1.5 of it, and at least MEASURED_GAP_SECONDS.
 * The readers' resampling and the live resampler both ask this.
 */
export function longestMeasuredGap(ownStep: number): number {
  return Math.max(MEASURED_GAP_SECONDS, 1.5 * ownStep);
}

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
  const bridge = new PoseBridge(
    rec.positions.subarray(a * FEATURE_SIZE, (a + 1) * FEATURE_SIZE),
    rec.confidence.subarray(a * JOINT_COUNT, (a + 1) * JOINT_COUNT),
    rec.positions.subarray(b * FEATURE_SIZE, (b + 1) * FEATURE_SIZE),
    rec.confidence.subarray(b * JOINT_COUNT, (b + 1) * JOINT_COUNT),
  );
  for (let f = a + 1; f < b; f++) {
    bridge.at(
      (f - a) / (b - a),
      out.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE),
      out.confidence.subarray(f * JOINT_COUNT, (f + 1) * JOINT_COUNT),
    );
    out.present[f] = 1;
  }
}

/**
 * The motion between two bodies seen either side of a gap in tracking, at any point of it: the one bridge
 * of a file's short dropout (bridgeShortGaps) and of the live camera's held estimates (LiveResampler). The
 * two bodies are encoded once; each `at` blends the pose (blendPose), the bones' lengths, and decodes. Every
 * joint it gives is placed: confidence the two bodies' blended, at most PLACED_CONFIDENCE.
 */
export class PoseBridge {
  private readonly fa = new Float64Array(FEATURE_SIZE);
  private readonly fb = new Float64Array(FEATURE_SIZE);
  private readonly ra: RootTransform;
  private readonly rb: RootTransform;
  private readonly la: Float64Array;
  private readonly lb: Float64Array;
  private readonly ca: Float32Array;
  private readonly cb: Float32Array;
  private readonly feat = new Float64Array(FEATURE_SIZE);
  private readonly len = new Float64Array(JOINT_COUNT);
  private readonly pos = new Float64Array(FEATURE_SIZE);

  constructor(pa: ArrayLike<number>, ca: ArrayLike<number>, pb: ArrayLike<number>, cb: ArrayLike<number>) {
    this.ra = encodePose(pa, this.fa);
    this.rb = encodePose(pb, this.fb);
    this.la = boneLengthsOf(pa);
    this.lb = boneLengthsOf(pb);
    this.ca = Float32Array.from(ca);
    this.cb = Float32Array.from(cb);
  }

  /** The bridged body at `u` (0 = the first body's time, 1 = the second's) into `positions` and `confidence`. */
  at(u: number, positions: Float32Array, confidence: Float32Array): void {
    const root = blendPose(this.fa, this.ra, this.fb, this.rb, u, this.feat);
    for (let j = 0; j < JOINT_COUNT; j++) this.len[j] = this.la[j]! + u * (this.lb[j]! - this.la[j]!);
    decodePose(this.feat, root, this.len, this.pos);
    positions.set(this.pos);
    for (let j = 0; j < JOINT_COUNT; j++) {
      const blended = this.ca[j]! + u * (this.cb[j]! - this.ca[j]!);
      confidence[j] = Math.min(blended, PLACED_CONFIDENCE);
    }
  }
}
