import { FEATURE_SIZE } from '../core/skeleton/joints.js';
import type { SelectorModel } from './types.js';
import type { SerialSession } from './ort.js';
import { floatTensor } from './ort.js';

/** The LSTM segment selector behind the SelectorModel port (softmax inside the graph). */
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
      throw new RangeError(`selector: expected ${this.window} poses of ${FEATURE_SIZE} values, got ${poses.length} values`);
    }
    const res = await this.session.run({ [this.inputName]: floatTensor(poses, [1, this.window, FEATURE_SIZE]) });
    const p = res[this.outputName];
    if (!p) throw new Error(`selector: the model gave no "${this.outputName}" output`);
    return Float32Array.from(p.data as Float32Array);
  }
}
