import {
  decodePose,
  emptyRecording,
  FEATURE_SIZE,
  JOINT_COUNT,
  medianBoneLengths,
  type Recording,
} from '../core/index.js';
import type { Models } from '../models/index.js';
import type { ScoreSummary } from './score-summary.js';
import { scoreRecording } from './batch-scoring.js';
import type { PipelineSettings } from './settings.js';

/**
 * The corrected motion as a Recording, ready for any writer (BVH, Azure JSON, CSV): the pipeline's
 * output pose of every frame, turned back into positions by FK with the performer's median bone lengths.
 * Every frame has a body (idle motion fills the frames where nobody was tracked) at full confidence.
 */
export async function composeRecording(
  rec: Recording,
  models: Models,
  settings: PipelineSettings,
): Promise<{ recording: Recording; summary: ScoreSummary }> {
  const bones = medianBoneLengths(rec.positions, rec.present, rec.frameCount);
  const out = emptyRecording(
    rec.frameCount,
    {
      ...rec.info,
      format: 'composed',
      warnings: [...rec.info.warnings, `composed by the pipeline (method ${settings.method})`],
    },
    rec.fps,
  );
  out.timestamps.set(rec.timestamps);
  out.confidence.fill(1);
  out.present.fill(1);
  const pos = new Float64Array(FEATURE_SIZE);
  const { summary } = await scoreRecording(rec, models, settings, (f) => {
    decodePose(f.features, f.root, bones, pos);
    out.positions.set(pos, f.i * JOINT_COUNT * 3);
  });
  return { recording: out, summary };
}
