import { FEATURE_SIZE, JOINT_COUNT } from '../../core/index.js';
import type { Models } from '../../models/index.js';
import {
  effectiveThresholds,
  flagsItsPart,
  type PipelineSettings,
  type ScoreOptions,
  scoreRecording,
} from '../../pipeline/index.js';
import type { OutputTrack } from './tracks.js';

/**
 * "Still polite": the shown motion, a body in every frame (idle motion where nobody was tracked), run
 * through the same pipeline and settings as the input. A frame counts when the pipeline would replace
 * some part of it: the correction itself looks inappropriate to our own detector.
 */
export async function outputFlags(
  out: OutputTrack,
  models: Models,
  settings: PipelineSettings,
  options: Pick<ScoreOptions, 'lookahead'> = {},
): Promise<{ flagged: Uint8Array; ratio: Float32Array }> {
  const n = out.frames;
  const flagged = new Uint8Array(n);
  const ratio = new Float32Array(n);
  const thr = effectiveThresholds(settings, models.thresholds.joint);
  const rec = {
    fps: out.fps,
    frameCount: n,
    positions: out.positions,
    confidence: new Float32Array(n * JOINT_COUNT).fill(1),
    present: new Uint8Array(n).fill(1),
  };
  if (out.positions.length !== n * FEATURE_SIZE) throw new RangeError('output track positions do not match its frames');
  await scoreRecording(
    rec,
    models,
    settings,
    (f) => {
      if (f.flaggedParts.length) flagged[f.i] = 1;
      let r = 0;
      for (let j = 0; j < JOINT_COUNT; j++) if (flagsItsPart(j)) r = Math.max(r, f.scores[j]! / thr[j]!);
      ratio[f.i] = r;
    },
    options.lookahead !== undefined ? { lookahead: options.lookahead } : {},
  );
  return { flagged, ratio };
}
