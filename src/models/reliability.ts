import { FEATURE_SIZE, JOINT_COUNT } from '../core/skeleton/joints.js';
import type { ReliabilityModel } from './types.js';
import type { SerialSession } from './ort.js';
import { floatTensor } from './ort.js';

/**
 * The LSTM autoencoder behind the ReliabilityModel port. Normalisation and the per-joint score formula
 * (MODEL_CARD.md, "Score") are inside the ONNX graph, so this only batches windows: large batches are
 * cut into runs of at most `maxBatch` windows to bound wasm memory.
 */
export class OnnxReliabilityModel implements ReliabilityModel {
  constructor(
    private readonly session: SerialSession,
    readonly window: number,
    readonly maxBatch = 512,
    private readonly inputName = 'windows',
    private readonly outputName = 'scores',
  ) {}

  async score(windows: Float32Array, batch: number): Promise<Float32Array> {
    const per = this.window * FEATURE_SIZE;
    if (!Number.isInteger(batch) || batch < 0 || windows.length !== batch * per) {
      throw new RangeError(`reliability: ${windows.length} values are not ${batch} windows of ${this.window} x ${FEATURE_SIZE}`);
    }
    const out = new Float32Array(batch * JOINT_COUNT);
    for (let b0 = 0; b0 < batch; b0 += this.maxBatch) {
      const n = Math.min(this.maxBatch, batch - b0);
      const input = floatTensor(windows.subarray(b0 * per, (b0 + n) * per), [n, this.window, FEATURE_SIZE]);
      const res = await this.session.run({ [this.inputName]: input });
      const scores = res[this.outputName];
      if (!scores) throw new Error(`reliability: the model gave no "${this.outputName}" output`);
      out.set(scores.data as Float32Array, b0 * JOINT_COUNT);
    }
    return out;
  }
}
