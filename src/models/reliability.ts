import { contactChannels, FEATURE_SIZE, JOINT_COUNT, JOINT_NAMES, type MeasuredJoints } from '../core/index.js';
import { checkModelOutput } from './output-check.js';
import type { ReliabilityModel } from './model-types.js';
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
    this.lastMeasured = new Uint8Array(window * JOINT_COUNT).fill(1);
    this.lastProx = new Float32Array(window * channels);
  }

  private readonly scratch = new Float64Array(FEATURE_SIZE);
  /** The last window scored (its poses and proximity), for the next call's overlap. */
  private readonly lastPoses: Float32Array;
  private readonly lastMeasured: Uint8Array;
  private readonly lastProx: Float32Array;
  private readonly mask: MeasuredJoints = { flags: new Uint8Array(0), offset: 0 };
  private hasLast = false;

  async score(windows: Float32Array, batch: number, measured?: Uint8Array): Promise<Float32Array> {
    const per = this.window * FEATURE_SIZE;
    if (!Number.isInteger(batch) || batch < 0 || windows.length !== batch * per) {
      throw new RangeError(
        `reliability: ${windows.length} values are not ${batch} windows of ${this.window} x ${FEATURE_SIZE}`,
      );
    }
    const perMask = this.window * JOINT_COUNT;
    if (measured && measured.length !== batch * perMask) {
      throw new RangeError(
        `reliability: ${measured.length} measured flags are not ${batch} windows of ${this.window} x ${JOINT_COUNT}`,
      );
    }
    const out = new Float32Array(batch * JOINT_COUNT);
    for (let b0 = 0; b0 < batch; b0 += this.maxBatch) {
      const n = Math.min(this.maxBatch, batch - b0);
      const poses = windows.subarray(b0 * per, (b0 + n) * per);
      const feeds: Record<string, ReturnType<typeof floatTensor>> = {
        [this.inputName]: floatTensor(poses, [n, this.window, FEATURE_SIZE]),
      };
      if (this.proximityName) {
        const mask = measured?.subarray(b0 * perMask, (b0 + n) * perMask) ?? null;
        feeds[this.proximityName] = floatTensor(this.proximity(poses, mask, n), [n, this.window, this.channels]);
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
   * instead of decoding the pose again (a row is the same when its pose and its measured flags are).
   * `measured` (n * window * 25) leaves out the hand points that were not measured; null: all measured.
   */
  private proximity(poses: Float32Array, measured: Uint8Array | null, n: number): Float32Array {
    const W = this.window;
    const C = this.channels;
    const F = FEATURE_SIZE;
    const M = JOINT_COUNT;
    const all = this.allMeasured(n * W * M);
    const flags = measured ?? all;
    const mask = this.mask;
    mask.flags = flags;
    const same = (r: number, pb: Float32Array, mb: Uint8Array, s: number): boolean =>
      sameRow(poses, r * F, pb, s * F) && sameFlags(flags, r * M, mb, s * M);
    const prox = new Float32Array(n * W * C);
    for (let r = 0; r < n * W; r++) {
      const k = r % W;
      if (k > 0 && same(r, poses, flags, r - 1)) prox.copyWithin(r * C, (r - 1) * C, r * C);
      else if (r >= W && k < W - 1 && same(r, poses, flags, r - W + 1))
        prox.copyWithin(r * C, (r - W + 1) * C, (r - W + 2) * C);
      else if (r < W - 1 && this.hasLast && same(r, this.lastPoses, this.lastMeasured, r + 1))
        prox.set(this.lastProx.subarray((r + 1) * C, (r + 2) * C), r * C);
      else {
        mask.offset = r * M;
        contactChannels(poses, r * F, prox, r * C, C, this.scratch, mask);
      }
    }
    const from = (n - 1) * W;
    this.lastPoses.set(poses.subarray(from * F, (from + W) * F));
    this.lastMeasured.set(flags.subarray(from * M, (from + W) * M));
    this.lastProx.set(prox.subarray(from * C, (from + W) * C));
    this.hasLast = true;
    return prox;
  }

  private all = new Uint8Array(0);
  /** `length` flags all 1 (a call without a mask), kept between calls. */
  private allMeasured(length: number): Uint8Array {
    if (this.all.length < length) this.all = new Uint8Array(length).fill(1);
    return this.all.subarray(0, length);
  }
}

function sameFlags(a: Uint8Array, oa: number, b: Uint8Array, ob: number): boolean {
  for (let j = 0; j < JOINT_COUNT; j++) if (a[oa + j] !== b[ob + j]) return false;
  return true;
}

function sameRow(a: Float32Array, oa: number, b: Float32Array, ob: number): boolean {
  for (let c = 0; c < FEATURE_SIZE; c++) if (a[oa + c] !== b[ob + c]) return false;
  return true;
}
