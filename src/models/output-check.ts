import { DecorumError } from '../core/index.js';

/**
 * A model gave a value that is not a finite number (NaN, +-Infinity) or the wrong number of values.
 * Never read as a score: a NaN compares false with every threshold, so it would pass as "appropriate".
 * `window` is the window of the batch it came from (the caller knows which frame that is and says so:
 * src/pipeline/reliability-windows.ts and frame-step.ts rethrow it naming the frame); `detail` is the message without where.
 */
export class ModelOutputError extends DecorumError {
  constructor(
    readonly detail: string,
    readonly output: string,
    readonly window: number,
  ) {
    super(`${detail} (window ${window} of the batch)`, { field: output });
  }
}

/**
 * Throws ModelOutputError unless `data` holds `windows * per` finite numbers. `model` names the model in the
 * message, `output` its ONNX output, `first` the batch index of data's first window, and `what(i)` names
 * value i of a window (a joint, a segment).
 */
export function checkModelOutput(
  data: ArrayLike<number>,
  windows: number,
  per: number,
  model: string,
  output: string,
  first: number,
  what: (i: number) => string,
): void {
  if (data.length !== windows * per) {
    throw new ModelOutputError(
      `${model} model output "${output}" has ${data.length} values for ${windows} x ${per}`,
      output,
      first,
    );
  }
  for (let k = 0; k < data.length; k++) {
    const v = data[k]!;
    if (Number.isFinite(v)) continue;
    const w = Math.floor(k / per);
    throw new ModelOutputError(`${model} model output "${output}" is ${v} for ${what(k - w * per)}`, output, first + w);
  }
}
