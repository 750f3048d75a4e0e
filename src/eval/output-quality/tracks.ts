import {
  decodePose,
  DecorumError,
  encodePose,
  FEATURE_SIZE,
  isMeasured,
  JOINT_COUNT,
  JOINT_PART,
  medianBoneLengths,
  PART_COUNT,
  type RootTransform,
} from '../../core/index.js';

/** What the judge needs of each pipeline output frame (a FrameOutput has all of it). */
export interface JudgedFrame {
  i: number;
  present: boolean;
  idle: boolean;
  partFlags: ArrayLike<number>;
  segment: { index: number; name: string; tau: number } | null;
  features: ArrayLike<number>;
  root: RootTransform;
  offsets: ArrayLike<number>;
}

/** The operator's motion: the input recording as pose features, beside its world positions. */
export interface InputTrack {
  frames: number;
  fps: number;
  present: Uint8Array;
  /** frames * 75 pose features (encodePose, as the pipeline computes them). */
  features: Float32Array;
  /** frames * 75 world metres, as recorded. */
  positions: Float32Array;
  /**
   * Per joint (25), 1 where the source measured it in no present frame: a reader's placed point (a Kinect
   * v1 or BVH hand tip, the webcam's finger tip) or one the sensor only ever guessed. The detector never
   * reads such a point as measured (face-proximity.ts), so the output's judge leaves it out too.
   */
  neverMeasured: Uint8Array;
}

/** Source of a joint in an output frame. */
export const FROM_INPUT = 0;
export const FROM_SEGMENT = 1;

/** The composed output, struct-of-arrays, with where each joint came from. */
export interface OutputTrack {
  frames: number;
  fps: number;
  present: Uint8Array;
  idle: Uint8Array;
  /** frames * 6: the part followed a segment (flagged, or idle). */
  replaced: Uint8Array;
  /** frames * 25: FROM_INPUT or FROM_SEGMENT. */
  source: Uint8Array;
  /** frames * 25: the joint was still blending towards its source (inertialization offset > 0). */
  blending: Uint8Array;
  /** Per frame: a segment was connected into this frame (a new segment, or a jump inside one). */
  connected: Uint8Array;
  /** Per frame: segment index, or -1; its frame tau. */
  segment: Int32Array;
  tau: Int32Array;
  /** Segment names by index, as they appeared. */
  segmentNames: Map<number, string>;
  features: Float32Array;
  /** frames * 75 world metres: the output pose by FK with the performer's median bone lengths. */
  positions: Float32Array;
}

/** `confidence` absent (or nobody in any frame): every joint counts as measured. */
export function inputTrack(rec: {
  fps: number;
  frameCount: number;
  positions: Float32Array;
  present: Uint8Array;
  confidence?: Float32Array;
}): InputTrack {
  const n = rec.frameCount;
  const features = new Float32Array(n * FEATURE_SIZE);
  const tmp = new Float64Array(FEATURE_SIZE);
  const measured = new Uint8Array(JOINT_COUNT).fill(rec.confidence ? 0 : 1);
  let anyone = false;
  for (let t = 0; t < n; t++) {
    if (!rec.present[t]) continue;
    anyone = true;
    encodePose(rec.positions.subarray(t * FEATURE_SIZE, (t + 1) * FEATURE_SIZE), tmp);
    features.set(tmp, t * FEATURE_SIZE);
    if (rec.confidence)
      for (let j = 0; j < JOINT_COUNT; j++) if (isMeasured(rec.confidence[t * JOINT_COUNT + j]!)) measured[j] = 1;
  }
  // Nobody in any frame: no source to read the output like, which is idle motion throughout.
  const neverMeasured = anyone ? measured.map((m) => 1 - m) : new Uint8Array(JOINT_COUNT);
  return { frames: n, fps: rec.fps, present: rec.present, features, positions: rec.positions, neverMeasured };
}

/**
 * Collects the pipeline's output frames of one recording (in order, as scoreRecording streams them) into
 * an OutputTrack. Bone lengths are the performer's median, as `convert --motion composed` uses.
 */
export class OutputRecorder {
  private readonly t: OutputTrack;
  private readonly bones: Float64Array;
  private readonly pos = new Float64Array(FEATURE_SIZE);
  private next = 0;

  constructor(rec: { fps: number; frameCount: number; positions: Float32Array; present: Uint8Array }) {
    const n = rec.frameCount;
    this.bones = medianBoneLengths(rec.positions, rec.present, n);
    this.t = {
      frames: n,
      fps: rec.fps,
      present: new Uint8Array(n),
      idle: new Uint8Array(n),
      replaced: new Uint8Array(n * PART_COUNT),
      source: new Uint8Array(n * JOINT_COUNT),
      blending: new Uint8Array(n * JOINT_COUNT),
      connected: new Uint8Array(n),
      segment: new Int32Array(n).fill(-1),
      tau: new Int32Array(n),
      segmentNames: new Map(),
      features: new Float32Array(n * FEATURE_SIZE),
      positions: new Float32Array(n * FEATURE_SIZE),
    };
  }

  add(f: JudgedFrame): void {
    const t = this.t;
    const i = this.next;
    if (f.i !== i) throw new DecorumError(`output frame ${f.i} came where frame ${i} was expected`, { frame: f.i });
    if (i >= t.frames) throw new DecorumError(`more output frames than the recording's ${t.frames}`, { frame: f.i });
    this.next++;
    t.present[i] = f.present ? 1 : 0;
    t.idle[i] = f.idle ? 1 : 0;
    const seg = f.segment;
    for (let q = 0; q < PART_COUNT; q++) t.replaced[i * PART_COUNT + q] = seg && (f.idle || f.partFlags[q]) ? 1 : 0;
    for (let j = 0; j < JOINT_COUNT; j++) {
      t.source[i * JOINT_COUNT + j] = t.replaced[i * PART_COUNT + JOINT_PART[j]!] ? FROM_SEGMENT : FROM_INPUT;
      t.blending[i * JOINT_COUNT + j] = f.offsets[j]! > 0 ? 1 : 0;
    }
    if (seg) {
      t.segment[i] = seg.index;
      t.tau[i] = seg.tau;
      t.segmentNames.set(seg.index, seg.name);
      t.connected[i] = i === 0 || t.segment[i - 1] !== seg.index || t.tau[i - 1]! + 1 !== seg.tau ? 1 : 0;
    }
    t.features.set(f.features, i * FEATURE_SIZE);
    decodePose(f.features, f.root, this.bones, this.pos);
    t.positions.set(this.pos, i * FEATURE_SIZE);
  }

  /** The track; every frame of the recording must have been added. */
  finish(): OutputTrack {
    if (this.next !== this.t.frames)
      throw new DecorumError(`only ${this.next} of ${this.t.frames} output frames were recorded`, { field: 'frames' });
    return this.t;
  }
}
