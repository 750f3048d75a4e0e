import {
  CONTACT_KINDS,
  type ContactKind,
  DecorumError,
  FEATURE_SIZE,
  JOINT_COUNT,
  JOINT_NAMES,
} from '../core/index.js';

/**
 * The parts of models/model-card.json the run time depends on, checked when the models load so a
 * mismatched or hand-edited card fails loudly instead of scoring against the wrong thresholds.
 * (The card holds much more for people: training data, seeds, hashes, evaluation; see MODEL_CARD.md.)
 */
export interface TensorSpec {
  name: string;
  dtype: string;
  shape: (number | string)[];
}

export interface OnnxFileInfo {
  file: string;
  sha256: string;
  inputs: TensorSpec[];
  outputs: TensorSpec[];
  window: number;
}

export interface SegmentRow {
  name: string;
  offset: number;
  length: number;
  idle: boolean;
}

export interface ModelCard {
  jointNames: string[];
  featureSize: number;
  reliability: OnnxFileInfo & { scoreFrames: number };
  selector: OnnxFileInfo;
  thresholds: { joint: number[]; holdFrames: number; lookaheadFrames: number };
  library: {
    file: string;
    sha256: string;
    dtype: 'float32';
    frames: number;
    K: number;
    channelScale: number[];
    segments: SegmentRow[];
  };
  /** Everything else in the file, untouched. */
  [key: string]: unknown;
}

export const MODEL_CARD_FILE = 'model-card.json';

export function parseModelCard(text: string, file = MODEL_CARD_FILE): ModelCard {
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    throw new DecorumError(`not JSON (${(e as Error).message})`, { file });
  }
  const obj = (v: unknown, field: string): Record<string, unknown> => {
    if (typeof v !== 'object' || v === null || Array.isArray(v))
      throw new DecorumError('expected an object', { file, field });
    return v as Record<string, unknown>;
  };
  const num = (v: unknown, field: string): number => {
    if (typeof v !== 'number' || !Number.isFinite(v))
      throw new DecorumError('expected a finite number', { file, field });
    return v;
  };
  const str = (v: unknown, field: string): string => {
    if (typeof v !== 'string' || !v) throw new DecorumError('expected a non-empty string', { file, field });
    return v;
  };
  const nums = (v: unknown, n: number, field: string): number[] => {
    if (!Array.isArray(v) || v.length !== n) throw new DecorumError(`expected ${n} numbers`, { file, field });
    return v.map((x, i) => num(x, `${field}[${i}]`));
  };
  const card = obj(raw, '');
  const joints = card.jointNames;
  if (!Array.isArray(joints) || joints.length !== JOINT_COUNT || joints.some((n, i) => n !== JOINT_NAMES[i])) {
    throw new DecorumError('joint order differs from the Kinect v2 order this build uses', {
      file,
      field: 'jointNames',
    });
  }
  if (card.featureSize !== FEATURE_SIZE)
    throw new DecorumError(`expected ${FEATURE_SIZE}`, { file, field: 'featureSize' });
  const onnxInfo = (key: 'reliability' | 'selector'): OnnxFileInfo => {
    const o = obj(card[key], key);
    const specs = (v: unknown, field: string): TensorSpec[] => {
      if (!Array.isArray(v) || !v.length) throw new DecorumError('expected a list of tensors', { file, field });
      return v.map((t, i) => {
        const s = obj(t, `${field}[${i}]`);
        if (!Array.isArray(s.shape))
          throw new DecorumError('expected a shape', { file, field: `${field}[${i}].shape` });
        return {
          name: str(s.name, `${field}[${i}].name`),
          dtype: str(s.dtype, `${field}[${i}].dtype`),
          shape: s.shape as (number | string)[],
        };
      });
    };
    const window = num(o.window, `${key}.window`);
    if (!Number.isInteger(window) || window < 1)
      throw new DecorumError('expected a positive integer', { file, field: `${key}.window` });
    return {
      file: str(o.file, `${key}.file`),
      sha256: str(o.sha256, `${key}.sha256`),
      inputs: specs(o.inputs, `${key}.inputs`),
      outputs: specs(o.outputs, `${key}.outputs`),
      window,
    };
  };
  const reliability = {
    ...onnxInfo('reliability'),
    scoreFrames: num(obj(card.reliability, 'reliability').scoreFrames, 'reliability.scoreFrames'),
  };
  const selector = onnxInfo('selector');
  const thr = obj(card.thresholds, 'thresholds');
  /** thr[key], a whole number of frames from min to 300; `min` when absent (a card from before it). */
  const frameCount = (key: string, min: number): number => {
    const v = thr[key] === undefined ? min : num(thr[key], `thresholds.${key}`);
    if (!Number.isInteger(v) || v < min || v > 300) {
      throw new DecorumError(`expected a whole number of frames from ${min} to 300`, {
        file,
        field: `thresholds.${key}`,
      });
    }
    return v;
  };
  // Before the score hold: the score itself (1 frame); before the lookahead: a causal hold (0).
  const holdFrames = frameCount('holdFrames', 1);
  const lookaheadFrames = frameCount('lookaheadFrames', 0);
  const thresholds = { joint: nums(thr.joint, JOINT_COUNT, 'thresholds.joint'), holdFrames, lookaheadFrames };
  const lib = obj(card.library, 'library');
  const K = num(lib.K, 'library.K');
  if (!Array.isArray(lib.segments) || lib.segments.length !== K)
    throw new DecorumError(`expected ${K} segments`, { file, field: 'library.segments' });
  let offset = 0;
  const segments = lib.segments.map((s, i): SegmentRow => {
    const o = obj(s, `library.segments[${i}]`);
    const row = {
      name: str(o.name, `library.segments[${i}].name`),
      offset: num(o.offset, `library.segments[${i}].offset`),
      length: num(o.length, `library.segments[${i}].length`),
      idle: o.idle === true,
    };
    if (row.offset !== offset || row.length < 1 || !Number.isInteger(row.length)) {
      throw new DecorumError('segments must be contiguous, in order, each at least one frame', {
        file,
        field: `library.segments[${i}]`,
      });
    }
    offset += row.length;
    return row;
  });
  const frames = num(lib.frames, 'library.frames');
  if (frames !== offset)
    throw new DecorumError(`segments hold ${offset} frames, not ${frames}`, { file, field: 'library.frames' });
  if (lib.dtype !== 'float32')
    throw new DecorumError('only float32 libraries are supported', { file, field: 'library.dtype' });
  const selectorK = selector.outputs[0]?.shape[1];
  if (selectorK !== K)
    throw new DecorumError(`selector gives ${String(selectorK)} probabilities for ${K} segments`, {
      file,
      field: 'selector.outputs',
    });
  return {
    ...card,
    jointNames: joints as string[],
    featureSize: FEATURE_SIZE,
    reliability,
    selector,
    thresholds,
    library: {
      file: str(lib.file, 'library.file'),
      sha256: str(lib.sha256, 'library.sha256'),
      dtype: 'float32',
      frames,
      K,
      channelScale: nums(lib.channelScale, FEATURE_SIZE, 'library.channelScale'),
      segments,
    },
  };
}

/**
 * Per joint (25), what its proposed score means when it is a contact channel's (the card's
 * proximity.scoredWith and proximity.kinds), for the explanation: a hand tip over its threshold means the
 * hand came to the face ('face'), a thumb a hand in a pocket or the arms crossed ('rest'), a foot the legs
 * crossed ('legs'); null for a joint scored by its rotation. Cards from before the kinds scored the face
 * alone. Unknown names and kinds are left out: this is explanation text, not a scoring input.
 */
export function contactHintsOf(card: Record<string, unknown>): (ContactKind | null)[] {
  const hints: (ContactKind | null)[] = new Array<ContactKind | null>(JOINT_COUNT).fill(null);
  const prox = card.proximity;
  if (typeof prox !== 'object' || prox === null) return hints;
  const { scoredWith: names, kinds } = prox as { scoredWith?: unknown; kinds?: unknown };
  if (!Array.isArray(names)) return hints;
  names.forEach((n, c) => {
    const j = (JOINT_NAMES as readonly string[]).indexOf(String(n));
    const kind = Array.isArray(kinds) ? kinds[c] : 'face';
    if (j >= 0 && (CONTACT_KINDS as readonly unknown[]).includes(kind)) hints[j] = kind as ContactKind;
  });
  return hints;
}
