import { DecorumError, JOINT_COUNT } from '../core/index.js';

/**
 * Everything that tunes the runtime pipeline, as one plain object: the app's panel edits it, replay
 * links carry it (serializeSettings gives the same string for the same settings on every run), and the
 * CLI takes it from flags. Frame counts are at 30 fps.
 */
export type Method = 'proposed' | 'baseline' | 'both';
export const METHODS: readonly Method[] = ['proposed', 'baseline', 'both'];

export interface PipelineSettings {
  /** Which reliability drives the flags; 'both' flags a part when either method does. */
  method: Method;
  /** Per-joint thresholds (25) for the proposed scores; null = the model card's calibrated thresholds. */
  thresholds: number[] | null;
  /** Multiplies the proposed thresholds (1 = as calibrated; >1 flags less). */
  thresholdScale: number;
  /** Threshold of the baseline's scores (its scores are 1 at the limit of each rule). */
  baselineThreshold: number;
  /** A live part is flagged when a joint's score reaches enter * threshold ... */
  hysteresisEnter: number;
  /** ... and a flagged part is live again once every joint's score is below exit * threshold. */
  hysteresisExit: number;
  /** A part keeps its state (live or flagged) at least this many frames before it may change. */
  minDwellFrames: number;
  /** Inertialization half-life of the offsets at both edges of a replacement, seconds. */
  blendHalfLife: number;
  /** Keep the playing segment unless the selector rates another higher by more than this. */
  reselectMargin: number;
  /** Weight of the velocity term in eq. 2 (0 = the paper's pose-only L1). */
  velocityWeight: number;
  /** Eq. 2 never connects into a segment's last this-many frames, so a continuation can play. */
  segmentTailFrames: number;
  /** Mean tracking confidence below which the input counts as lost (idle motion takes over). */
  minTrackingConfidence: number;
}

export const DEFAULT_SETTINGS: Readonly<PipelineSettings> = Object.freeze({
  method: 'proposed',
  thresholds: null,
  thresholdScale: 1,
  baselineThreshold: 1,
  hysteresisEnter: 1,
  hysteresisExit: 0.8,
  minDwellFrames: 8, // ~0.27 s: long enough to stop flicker, short enough to leave the 0.5 s latency budget
  blendHalfLife: 0.1,
  reselectMargin: 0.1,
  velocityWeight: 0,
  segmentTailFrames: 15,
  minTrackingConfidence: 0.2,
} satisfies PipelineSettings);

/** Field order of the serialised form; never reorder (replay links depend on it). */
const KEYS = [
  'method',
  'thresholds',
  'thresholdScale',
  'baselineThreshold',
  'hysteresisEnter',
  'hysteresisExit',
  'minDwellFrames',
  'blendHalfLife',
  'reselectMargin',
  'velocityWeight',
  'segmentTailFrames',
  'minTrackingConfidence',
] as const satisfies readonly (keyof PipelineSettings)[];

type NumericKey = Exclude<(typeof KEYS)[number], 'method' | 'thresholds'>;
/** [min, max, integer] per numeric field. */
const RANGES: Record<NumericKey, [number, number, boolean]> = {
  thresholdScale: [0.01, 100, false],
  baselineThreshold: [0.01, 100, false],
  hysteresisEnter: [0.1, 10, false],
  hysteresisExit: [0.05, 10, false],
  minDwellFrames: [0, 300, true],
  blendHalfLife: [0.001, 5, false],
  reselectMargin: [0, 1, false],
  velocityWeight: [0, 100, false],
  segmentTailFrames: [0, 300, true],
  minTrackingConfidence: [0, 1, false],
};

/**
 * Checks a whole or partial settings object and fills what is missing from the defaults. Unknown keys
 * and out-of-range values throw a DecorumError naming the field, so a bad link or flag never runs.
 */
export function validateSettings(input: unknown, source = 'settings'): PipelineSettings {
  if (typeof input !== 'object' || input === null || Array.isArray(input)) {
    throw new DecorumError('settings must be an object', { file: source });
  }
  const o = input as Record<string, unknown>;
  for (const k of Object.keys(o)) {
    if (!(KEYS as readonly string[]).includes(k)) throw new DecorumError('unknown setting', { file: source, field: k });
  }
  const s: PipelineSettings = { ...DEFAULT_SETTINGS, thresholds: null };
  if (o.method !== undefined) {
    if (!METHODS.includes(o.method as Method)) {
      throw new DecorumError(`must be one of ${METHODS.join(', ')}`, { file: source, field: 'method' });
    }
    s.method = o.method as Method;
  }
  if (o.thresholds !== undefined && o.thresholds !== null) {
    const t = o.thresholds;
    const arr = ArrayBuffer.isView(t) ? Array.from(t as Float32Array) : t;
    if (!Array.isArray(arr) || arr.length !== JOINT_COUNT) {
      throw new DecorumError(`must be ${JOINT_COUNT} numbers or null`, { file: source, field: 'thresholds' });
    }
    arr.forEach((v, j) => {
      if (typeof v !== 'number' || !Number.isFinite(v) || v <= 0) {
        throw new DecorumError('must be a positive number', { file: source, field: `thresholds[${j}]` });
      }
    });
    s.thresholds = (arr as number[]).slice();
  }
  for (const k of Object.keys(RANGES) as NumericKey[]) {
    const v = o[k];
    if (v === undefined) continue;
    const [lo, hi, int] = RANGES[k];
    if (typeof v !== 'number' || !Number.isFinite(v) || v < lo || v > hi || (int && !Number.isInteger(v))) {
      throw new DecorumError(`must be ${int ? 'an integer' : 'a number'} in [${lo}, ${hi}]`, {
        file: source,
        field: k,
      });
    }
    s[k] = v;
  }
  if (s.hysteresisExit > s.hysteresisEnter) {
    throw new DecorumError('must not exceed hysteresisEnter', { file: source, field: 'hysteresisExit' });
  }
  return s;
}

/** Canonical JSON: fixed key order, every field present, so equal settings give equal strings. */
export function serializeSettings(s: PipelineSettings): string {
  const v = validateSettings(s);
  const ordered: Record<string, unknown> = {};
  for (const k of KEYS) ordered[k] = v[k];
  return JSON.stringify(ordered);
}

export function parseSettings(text: string, source = 'settings'): PipelineSettings {
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    throw new DecorumError(`not JSON (${(e as Error).message})`, { file: source });
  }
  return validateSettings(raw, source);
}

/** The proposed method's effective per-joint thresholds: settings' or the model's, times the scale. */
export function effectiveThresholds(s: PipelineSettings, modelThresholds: ArrayLike<number>): Float64Array {
  const base = s.thresholds ?? Array.from(modelThresholds);
  if (base.length !== JOINT_COUNT)
    throw new DecorumError(`model thresholds must have ${JOINT_COUNT} values`, { field: 'thresholds' });
  const out = new Float64Array(JOINT_COUNT);
  for (let j = 0; j < JOINT_COUNT; j++) out[j] = base[j]! * s.thresholdScale;
  return out;
}
