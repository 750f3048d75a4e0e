import { FEATURE_SIZE } from '../core/index.js';
import { checkModelOutput } from './output-check.js';
import type { SelectorModel } from './model-types.js';
import type { SerialSession } from './ort.js';
import { floatTensor } from './ort.js';

/**
 * The LSTM segment selector behind the SelectorModel port (softmax inside the graph). A NaN or infinite
 * probability, or other than one per segment, throws ModelOutputError naming the output and the segment.
 */
export class OnnxSelectorModel implements SelectorModel {
  constructor(
    private readonly session: SerialSession,
    readonly window: number,
    readonly segmentCount: number,
    private readonly inputName = 'poses',
    private readonly outputName = 'probabilities',
  ) {}

  async probabilities(poses: Float32Array): Promise<Float32Array> {
    if (poses.length !== this.window * FEATURE_SIZE) {
      throw new RangeError(
        `selector: expected ${this.window} poses of ${FEATURE_SIZE} values, got ${poses.length} values`,
      );
    }
    const res = await this.session.run({ [this.inputName]: floatTensor(poses, [1, this.window, FEATURE_SIZE]) });
    const p = res[this.outputName];
    if (!p) throw new Error(`selector: the model gave no "${this.outputName}" output`);
    const data = p.data as Float32Array;
    checkModelOutput(data, 1, this.segmentCount, 'selector', this.outputName, 0, (k) => `segment ${k}`);
    return Float32Array.from(data);
  }
}
