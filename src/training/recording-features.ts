import { encodePose, FEATURE_SIZE, isMeasured, JOINT_COUNT, type Recording } from '../core/index.js';

/**
 * A recording as the models see it: one 75-value pose feature row per frame (encodePose).
 * Frames with no body hold the last tracked pose (the first tracked pose before any was seen), because a
 * window of rest poses would look like an anomaly to the autoencoder; `tracked` says which rows are real.
 * The runtime pipeline feeds its windows the same way (documented in the model card).
 */
export interface FeatureRows {
  frames: number;
  /** frames * 75 float32. */
  features: Float32Array;
  /** 1 where a body was tracked. */
  tracked: Uint8Array;
  /**
   * frames * 25: 1 where the joint was measured (confidence >= MEASURED_CONFIDENCE), 0 where the sensor
   * inferred it or a reader placed it; filled rows copy the mask of the pose they hold. The contact
   * channels read it (contact-channels.ts).
   */
  measured: Uint8Array;
}

export function recordingFeatures(rec: Recording): FeatureRows {
  const n = rec.frameCount;
  const features = new Float32Array(n * FEATURE_SIZE);
  const tracked = new Uint8Array(n);
  const measured = new Uint8Array(n * JOINT_COUNT);
  const row = new Float64Array(FEATURE_SIZE);
  let last = -1;
  let firstTracked = -1;
  for (let f = 0; f < n; f++) {
    if (rec.present[f] !== 1) continue;
    encodePose(rec.positions.subarray(f * JOINT_COUNT * 3, (f + 1) * JOINT_COUNT * 3), row);
    features.set(row, f * FEATURE_SIZE);
    for (let j = 0; j < JOINT_COUNT; j++)
      measured[f * JOINT_COUNT + j] = isMeasured(rec.confidence[f * JOINT_COUNT + j]!) ? 1 : 0;
    tracked[f] = 1;
    if (firstTracked < 0) firstTracked = f;
    // fill the untracked gap behind this frame with the previous tracked pose
    for (let g = last + 1; g < f; g++) {
      const src = last >= 0 ? last : f;
      features.copyWithin(g * FEATURE_SIZE, src * FEATURE_SIZE, (src + 1) * FEATURE_SIZE);
      measured.copyWithin(g * JOINT_COUNT, src * JOINT_COUNT, (src + 1) * JOINT_COUNT);
    }
    last = f;
  }
  if (last >= 0) {
    for (let g = last + 1; g < n; g++) {
      features.copyWithin(g * FEATURE_SIZE, last * FEATURE_SIZE, (last + 1) * FEATURE_SIZE);
      measured.copyWithin(g * JOINT_COUNT, last * JOINT_COUNT, (last + 1) * JOINT_COUNT);
    }
  }
  return { frames: n, features, tracked, measured };
}

/** Features of positions with a body in every frame (the generator's noise-free truth). */
export function featuresOfPositions(positions: Float32Array, frames: number): Float32Array {
  const out = new Float32Array(frames * FEATURE_SIZE);
  const row = new Float64Array(FEATURE_SIZE);
  for (let f = 0; f < frames; f++) {
    encodePose(positions.subarray(f * JOINT_COUNT * 3, (f + 1) * JOINT_COUNT * 3), row);
    out.set(row, f * FEATURE_SIZE);
  }
  return out;
}
