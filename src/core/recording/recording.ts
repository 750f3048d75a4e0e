import { JOINT_COUNT } from '../skeleton/joints.js';

/**
 * The canonical recording every reader produces and everything downstream consumes: one performer,
 * 25 joints in world metres (right-handed, Y up, facing +Z), at 30 fps. Struct-of-arrays so an
 * 18,000-frame recording is a few flat typed arrays rather than millions of small objects.
 */
export const CANONICAL_FPS = 30;

export interface RecordingInfo {
  /** Reader that produced it: 'azure-json' | 'kinectreader-csv' | 'ntu-skeleton' | 'bvh' | 'live' | ... */
  format: string;
  /** File name or URL it came from, when known. */
  source?: string;
  /** Ids of every body seen in the file. */
  bodiesSeen: string[];
  /** Id of the body kept (null when none was ever tracked). */
  bodyChosen: string | null;
  /** Frame rate of the source before resampling. */
  sourceFps: number;
  /** True when the source was not already a regular 30 fps. */
  resampled: boolean;
  /** Human-readable notes (bad frames treated as no body, resampling, dropped bodies, ...). */
  warnings: string[];
}

export interface Recording {
  fps: number;
  frameCount: number;
  /** frameCount * 25 * 3, world metres. Frames without a body hold zeros. */
  positions: Float32Array;
  /** frameCount * 25, in [0,1]; 1 where the source says nothing. */
  confidence: Float32Array;
  /** 1 where a body was tracked in the frame, 0 for "no body". */
  present: Uint8Array;
  /** Seconds from the first frame. */
  timestamps: Float64Array;
  info: RecordingInfo;
}

/** A view of one frame (no copy). */
export interface FrameView {
  index: number;
  time: number;
  present: boolean;
  positions: Float32Array;
  confidence: Float32Array;
}

export function frameAt(rec: Recording, i: number): FrameView {
  return {
    index: i,
    time: rec.timestamps[i]!,
    present: rec.present[i] === 1,
    positions: rec.positions.subarray(i * JOINT_COUNT * 3, (i + 1) * JOINT_COUNT * 3),
    confidence: rec.confidence.subarray(i * JOINT_COUNT, (i + 1) * JOINT_COUNT),
  };
}

export function emptyRecording(frameCount: number, info: RecordingInfo, fps = CANONICAL_FPS): Recording {
  const timestamps = new Float64Array(frameCount);
  for (let i = 0; i < frameCount; i++) timestamps[i] = i / fps;
  return {
    fps,
    frameCount,
    positions: new Float32Array(frameCount * JOINT_COUNT * 3),
    confidence: new Float32Array(frameCount * JOINT_COUNT),
    present: new Uint8Array(frameCount),
    timestamps,
    info,
  };
}
