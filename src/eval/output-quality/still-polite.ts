import { FEATURE_SIZE, JOINT_COUNT, PLACED_CONFIDENCE } from '../../core/index.js';
import type { Models } from '../../models/index.js';
import {
  effectiveThresholds,
  FLAG_METHODS,
  flagsItsPart,
  type PipelineSettings,
  type ScoreOptions,
  scoreRecording,
} from '../../pipeline/index.js';
import type { OutputTrack } from './tracks.js';

/**
 * "Still polite": the shown motion, a body in every frame (idle motion where nobody was tracked), run
 * through the same pipeline and settings as the input. A frame counts when the pipeline would replace
 * some part of it for a method's flag: the correction itself looks inappropriate to our own detector. The
 * output's own rules for the sensor's guesses (FLAG_GUESS) are not the detector's verdict and do not count.
 *
 * Every shown joint counts as measured (the sensor's own guesses too: the avatar shows them) but those in
 * `neverMeasured` (InputTrack): a point the source never measures, such as a Kinect v1 or webcam hand tip
 * a reader placed straight along the hand, is read as the detector reads it on the input, in every frame.
 * Taken as measured, that straight guess reached the face where the real curled finger may not, and the
 * judge flagged output the detector, by that rule, had passed (the training split's real views, 1,051 -> 270).
 */
export async function outputFlags(
  out: OutputTrack,
  models: Models,
  settings: PipelineSettings,
  options: Pick<ScoreOptions, 'lookahead'> = {},
  neverMeasured: ArrayLike<number> | null = null,
): Promise<{ flagged: Uint8Array; ratio: Float32Array }> {
  const n = out.frames;
  const flagged = new Uint8Array(n);
  const ratio = new Float32Array(n);
  const thr = effectiveThresholds(settings, models.thresholds.joint);
  const rec = judgedRecording(out, neverMeasured);
  await scoreRecording(
    rec,
    models,
    settings,
    (f) => {
      for (let q = 0; q < f.partFlags.length; q++) if (f.partFlags[q]! & FLAG_METHODS) flagged[f.i] = 1;
      let r = 0;
      for (let j = 0; j < JOINT_COUNT; j++) if (flagsItsPart(j)) r = Math.max(r, f.scores[j]! / thr[j]!);
      ratio[f.i] = r;
    },
    options.lookahead !== undefined ? { lookahead: options.lookahead } : {},
  );
  return { flagged, ratio };
}

/** The recording outputFlags scores: the shown poses, someone in every frame, confidence as said above. */
export function judgedRecording(
  out: OutputTrack,
  neverMeasured: ArrayLike<number> | null,
): Parameters<typeof scoreRecording>[0] {
  const n = out.frames;
  if (out.positions.length !== n * FEATURE_SIZE) throw new RangeError('output track positions do not match its frames');
  const confidence = new Float32Array(n * JOINT_COUNT).fill(1);
  if (neverMeasured)
    for (let j = 0; j < JOINT_COUNT; j++)
      if (neverMeasured[j]) for (let t = 0; t < n; t++) confidence[t * JOINT_COUNT + j] = PLACED_CONFIDENCE;
  return { fps: out.fps, frameCount: n, positions: out.positions, confidence, present: new Uint8Array(n).fill(1) };
}
