import {
  bodyFrame,
  decodePose,
  DecorumError,
  DEFAULT_BONE_LENGTH,
  encodePose,
  FEATURE_SIZE,
  headingOf,
  isMeasured,
  JOINT_COUNT,
  type RootTransform,
} from '../core/index.js';
import type { PipelineInput } from './pipeline-types.js';
import type { PipelineSettings } from './settings.js';

/** A validated, ready-to-score input frame. */
export interface PreparedFrame {
  features: Float32Array;
  root: RootTransform;
  positions: ArrayLike<number>;
  confidence: ArrayLike<number> | null;
  /** Per part, 1 when untracked (MeasuredEvidence); set once the frame's scores are masked. */
  untracked?: Uint8Array;
  /** Per joint, 1 where the score is masked for the sensor's own guess (MeasuredEvidence.guessed); set with untracked. */
  guessed?: Uint8Array;
}

/**
 * Turns a PipelineInput into features, root, positions and confidence, or null when nobody is tracked
 * (no data, or mean confidence under the setting). Throws DecorumError for malformed data.
 */
export function prepareInput(input: PipelineInput, frame: number, s: PipelineSettings): PreparedFrame | null {
  const { features, positions, confidence } = input;
  if (!features && !positions) return null;
  if (confidence) {
    if (confidence.length !== JOINT_COUNT)
      throw new DecorumError(`needs ${JOINT_COUNT} values`, { frame, field: 'confidence' });
    let sum = 0;
    for (let j = 0; j < JOINT_COUNT; j++) {
      const c = confidence[j]!;
      if (!Number.isFinite(c)) throw new DecorumError('not a finite number', { frame, field: `confidence[${j}]` });
      sum += c;
    }
    if (sum / JOINT_COUNT < s.minTrackingConfidence) return null;
  }
  if (positions) checkFinite(positions, FEATURE_SIZE, frame, 'positions');
  let f: Float32Array;
  let root: RootTransform | null = input.root ?? null;
  if (features) {
    checkFinite(features, FEATURE_SIZE, frame, 'features');
    f = features;
    if (!root && positions) {
      root = { position: [positions[0]!, positions[1]!, positions[2]!], heading: headingOf(bodyFrame(positions)) };
    }
  } else {
    const tmp = new Float64Array(FEATURE_SIZE);
    const r = encodePose(positions!, tmp);
    f = Float32Array.from(tmp);
    root ??= r;
  }
  root ??= { position: [0, 0, 0], heading: 0 };
  const pos = positions ?? decodePose(f, root, DEFAULT_BONE_LENGTH);
  return { features: f, root, positions: pos, confidence: confidence ?? null };
}

function checkFinite(a: ArrayLike<number>, n: number, frame: number, field: string): void {
  if (a.length !== n) throw new DecorumError(`needs ${n} values, got ${a.length}`, { frame, field });
  for (let i = 0; i < n; i++)
    if (!Number.isFinite(a[i]!)) throw new DecorumError('not a finite number', { frame, field: `${field}[${i}]` });
}

/** The frame's measured flags (1: measured; all 1 without confidences) into out (25). */
export function measuredFlags(p: PreparedFrame, out: Uint8Array): Uint8Array {
  for (let j = 0; j < JOINT_COUNT; j++) out[j] = !p.confidence || isMeasured(p.confidence[j]!) ? 1 : 0;
  return out;
}
