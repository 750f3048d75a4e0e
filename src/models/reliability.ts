import { FACE_PROXIMITY_CHANNELS, faceProximity } from '../core/features/face-proximity.js';
import { FEATURE_SIZE, JOINT_COUNT } from '../core/skeleton/joints.js';
import type { ReliabilityModel } from './types.js';
import type { SerialSession } from './ort.js';
import { floatTensor } from './ort.js';

/**
 * The LSTM autoencoder behind the ReliabilityModel port. Normalisation and the per-joint score formula
 * (MODEL_CARD.md, "Score") are inside the ONNX graph, so this only batches windows: large batches are
 * cut into runs of at most `maxBatch` windows to bound wasm memory. When the model has a `proximity` input,
 * its channels come from the windows' poses here (src/core/features/face-proximity.ts, the same function
 * the training export ran), so callers pass pose windows only.
 */
export class OnnxReliabilityModel implements ReliabilityModel {
  constructor(
    private readonly session: SerialSession,
    readonly window: number,
    readonly maxBatch = 512,
    private readonly inputName = 'windows',
    private readonly outputName = 'scores',
    private readonly proximityName?: string,
  ) {}

  private readonly scratch = new Float64Array(FEATURE_SIZE);

  async score(windows: Float32Array, batch: number): Promise<Float32Array> {
    const per = this.window * FEATURE_SIZE;
    if (!Number.isInteger(batch) || batch < 0 || windows.length !== batch * per) {
      throw new RangeError(`reliability: ${windows.length} values are not ${batch} windows of ${this.window} x ${FEATURE_SIZE}`);
    }
    const out = new Float32Array(batch * JOINT_COUNT);
    for (let b0 = 0; b0 < batch; b0 += this.maxBatch) {
      const n = Math.min(this.maxBatch, batch - b0);
      const poses = windows.subarray(b0 * per, (b0 + n) * per);
      const feeds: Record<string, ReturnType<typeof floatTensor>> = { [this.inputName]: floatTensor(poses, [n, this.window, FEATURE_SIZE]) };
      if (this.proximityName) {
        const rows = n * this.window;
        const prox = new Float32Array(rows * FACE_PROXIMITY_CHANNELS);
        for (let r = 0; r < rows; r++) faceProximity(poses, r * FEATURE_SIZE, prox, r * FACE_PROXIMITY_CHANNELS, this.scratch);
        feeds[this.proximityName] = floatTensor(prox, [n, this.window, FACE_PROXIMITY_CHANNELS]);
      }
      const res = await this.session.run(feeds);
      const scores = res[this.outputName];
      if (!scores) throw new Error(`reliability: the model gave no "${this.outputName}" output`);
      out.set(scores.data as Float32Array, b0 * JOINT_COUNT);
    }
    return out;
  }
}
