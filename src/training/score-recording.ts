import { FEATURE_SIZE, JOINT_COUNT } from '../core/index.js';
import type { ReliabilityModel } from '../models/index.js';
import type { FeatureRows } from './recording-features.js';

/**
 * Per-joint reliability scores for every frame of a recording (frames * 25), the window for frame t being
 * frames t-29..t, with frame 0 repeated in front before 30 frames exist (the rule the model card states),
 * each row with its measured flags (the contact channels use only measured hand points).
 * Frames with nobody tracked are NaN: evaluation leaves them out.
 */
export async function scoreRows(model: ReliabilityModel, rows: FeatureRows, chunk = 1024): Promise<Float32Array> {
  const W = model.window;
  const out = new Float32Array(rows.frames * JOINT_COUNT);
  const per = W * FEATURE_SIZE;
  const perMask = W * JOINT_COUNT;
  for (let f0 = 0; f0 < rows.frames; f0 += chunk) {
    const n = Math.min(chunk, rows.frames - f0);
    const windows = new Float32Array(n * per);
    const measured = new Uint8Array(n * perMask);
    for (let b = 0; b < n; b++) {
      for (let k = 0; k < W; k++) {
        const src = Math.max(0, f0 + b - W + 1 + k);
        windows.set(rows.features.subarray(src * FEATURE_SIZE, (src + 1) * FEATURE_SIZE), b * per + k * FEATURE_SIZE);
        measured.set(rows.measured.subarray(src * JOINT_COUNT, (src + 1) * JOINT_COUNT), b * perMask + k * JOINT_COUNT);
      }
    }
    out.set(await model.score(windows, n, measured), f0 * JOINT_COUNT);
  }
  for (let f = 0; f < rows.frames; f++) {
    if (!rows.tracked[f]) out.fill(NaN, f * JOINT_COUNT, (f + 1) * JOINT_COUNT);
  }
  return out;
}
