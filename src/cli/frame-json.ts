import { JOINT_NAMES, PART_NAMES } from '../core/index.js';
import { type FrameOutput, methodsOf } from '../pipeline/index.js';

/** JSON form of one frame for `decorum score`: names instead of indices, scores rounded to 1e-5. */
export function frameToJson(f: FrameOutput): Record<string, unknown> {
  const round = (a: ArrayLike<number>, k = 1e5): number[] => Array.from(a, (v) => Math.round(v * k) / k);
  return {
    i: f.i,
    present: f.present,
    idle: f.idle,
    scores: f.present ? round(f.scores) : null,
    baselineScores: f.present ? round(f.baselineScores) : null,
    flaggedJoints: f.flaggedJoints.map((j) => JOINT_NAMES[j]),
    flaggedParts: f.flaggedParts,
    flaggedBy: PART_NAMES.flatMap((_, q) => (f.partFlags[q] ? [methodsOf(f.partFlags[q]!)] : [])),
    segment: f.segment,
    root: { position: round(f.root.position, 1e6), heading: Math.round(f.root.heading * 1e6) / 1e6 },
    features: round(f.features, 1e6),
  };
}
