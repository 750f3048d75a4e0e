import { contactChannels } from '../core/features/contact-channels.js';
import { FEATURE_SIZE, JOINT_COUNT, JOINT_NAMES } from '../core/skeleton/joints.js';
import { checkModelOutput } from './output-check.js';
import type { ReliabilityModel } from './types.js';
import type { SerialSession } from './ort.js';
import { floatTensor } from './ort.js';

/**
 * The LSTM autoencoder behind the ReliabilityModel port. Normalisation and the per-joint score formula
 * (MODEL_CARD.md, "Score") are inside the ONNX graph, so this only batches windows: large batches are
 * cut into runs of at most `maxBatch` windows to bound wasm memory. When the model has a `proximity` input,
 * its channels come from the windows' poses here (src/core/features/contact-channels.ts, the same function
 * the training export ran), so callers pass pose windows only.
 *
 * Every output value is checked: a NaN or infinite score, or a run giving the wrong number of scores, throws
 * ModelOutputError (src/models/output-check.ts) naming the output, the window of the batch and the joint;
 * it is never passed on as a score (a NaN under every threshold would read as "appropriate").
 */
export class OnnxReliabilityModel implements ReliabilityModel {
  constructor(
    private readonly session: SerialSession,
    readonly window: number,
    readonly maxBatch = 512,
    private readonly inputName = 'windows',
    private readonly outputName = 'scores',
    private readonly proximityName?: string,
    /** Contact channels the `proximity` input takes (2: face only, 6: with the postures). */
    private readonly channels = 2,
  ) {
    this.lastPoses = new Float32Array(window * FEATURE_SIZE);
    this.lastProx = new Float32Array(window * channels);
  }

  private readonly scratch = new Float64Array(FEATURE_SIZE);
  /** The last window scored (its poses and proximity), for the next call's overlap. */
  private readonly lastPoses: Float32Array;
  private readonly lastProx: Float32Array;
  private hasLast = false;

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
        feeds[this.proximityName] = floatTensor(this.proximity(poses, n), [n, this.window, this.channels]);
      }
      const res = await this.session.run(feeds);
      const scores = res[this.outputName];
      if (!scores) throw new Error(`reliability: the model gave no "${this.outputName}" output`);
      const data = scores.data as Float32Array;
      checkModelOutput(data, n, JOINT_COUNT, 'reliability', this.outputName, b0, (j) => `joint ${JOINT_NAMES[j]}`);
      out.set(data, b0 * JOINT_COUNT);
    }
    return out;
  }

  /**
   * Contact channels of every window row. Windows of one recording overlap (row k of a window is row k + 1
   * of the one before, also across calls: the live pipeline sends one window a frame) and start-of-tracking
   * windows repeat their first pose, so a row equal to the one it would repeat takes that row's values
   * instead of decoding the pose again.
   */
  private proximity(poses: Float32Array, n: number): Float32Array {
    const W = this.window;
    const C = this.channels;
    const F = FEATURE_SIZE;
    const prox = new Float32Array(n * W * C);
    for (let r = 0; r < n * W; r++) {
      const k = r % W;
      if (k > 0 && sameRow(poses, r * F, poses, (r - 1) * F)) prox.copyWithin(r * C, (r - 1) * C, r * C);
      else if (r >= W && k < W - 1 && sameRow(poses, r * F, poses, (r - W + 1) * F)) prox.copyWithin(r * C, (r - W + 1) * C, (r - W + 2) * C);
      else if (r < W - 1 && this.hasLast && sameRow(poses, r * F, this.lastPoses, (r + 1) * F)) prox.set(this.lastProx.subarray((r + 1) * C, (r + 2) * C), r * C);
      else contactChannels(poses, r * F, prox, r * C, C, this.scratch);
    }
    const from = (n - 1) * W;
    this.lastPoses.set(poses.subarray(from * F, (from + W) * F));
    this.lastProx.set(prox.subarray(from * C, (from + W) * C));
    this.hasLast = true;
    return prox;
  }
}

function sameRow(a: Float32Array, oa: number, b: Float32Array, ob: number): boolean {
  for (let c = 0; c < FEATURE_SIZE; c++) if (a[oa + c] !== b[ob + c]) return false;
  return true;
}
