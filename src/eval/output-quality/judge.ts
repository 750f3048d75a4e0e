import { JOINT_NAMES, PART_COUNT } from '../../core/index.js';
import type { Models, MotionSegment } from '../../models/index.js';
import type { PipelineSettings, ScoreOptions } from '../../pipeline/index.js';
import { footSlide, interpenetration, jointLimitFrames } from './body.js';
import { calmEpisodes } from './calm.js';
import type { CalmEpisode } from './calm.js';
import { addedGestureFrames, restPose } from './gesture.js';
import { inputMotionQuantiles, seamMeasure } from './seam.js';
import { outputFlags } from './still-polite.js';
import type { InputTrack, OutputTrack } from './tracks.js';

/** What `decorum score` puts in its summary as "output" (scripts check these). */
export interface OutputSummary {
  /** Output frames our own detector would replace (goal 0). */
  flaggedFrames: number;
  /**
   * Largest joint step at a seam over that joint's own 99th-percentile input step, or over its source's
   * own step that frame when that is larger (goal <= 1).
   */
  worstSeamStepRatio: number;
  /** Replaced frames playing an addressing gesture the operator was not making (goal 0). */
  addedGestures: number;
  /** Frames where a replaced arm goes into the torso or head (goal 0). */
  interpenetrationFrames: number;
  /** Largest slide of a replaced leg's ankle while the operator's foot was planted, mm. */
  footSlideMm: number;
}

/** The measures that make the per-frame output score, and the worst moment's name. */
export const OUTPUT_MEASURES = [
  'seam',
  'flagged',
  'addedGesture',
  'interpenetration',
  'footSlide',
  'jointLimit',
] as const;
export type OutputMeasure = (typeof OUTPUT_MEASURES)[number];

export interface OutputReport {
  summary: OutputSummary;
  /** The operator's own 99th-percentile joint step (rad/frame) and acceleration (rad/frame^2), all joints pooled. */
  inputStepP99: number;
  inputAccelP99: number;
  /**
   * The largest seam step over that joint's own 99th-percentile input step: frame, joint, its step and
   * the joint's p99 (rad), and the ratio (null: no seam at all).
   */
  worstSeam: {
    frame: number;
    joint: string;
    step: number;
    inputP99: number;
    /** What the step was held against: the p99, or the source's own step that frame when larger. */
    allowed: number;
    ratio: number;
  } | null;
  /** The largest seam acceleration over that joint's own p99 input acceleration. */
  worstSeamAccelRatio: number;
  /** Frames where a replaced joint breaks a joint limit (the baseline's bend and hinge rules). */
  jointLimitFrames: number;
  /** Frames where some part follows a segment while someone is tracked (idle frames not counted). */
  replacedFrames: number;
  /** Per arm replacement, the hand's rise and speed against the operator's seconds before. */
  calm: CalmEpisode[];
  /** The largest hand rise (m) and speed ratio over every replacement. */
  worstHandRiseM: number;
  worstHandSpeedRatio: number;
  /**
   * Per frame, the output score: the largest of the measures, each 1 at its goal's limit (a seam step at
   * the joint's own input p99; 2 mm of slide in the frame) and 2 for a frame that breaks a yes/no goal
   * (more for a deeper interpenetration).
   */
  frameScore: Float32Array;
  /** Per frame, the measure behind frameScore (index into OUTPUT_MEASURES; -1: none). */
  frameMeasure: Int8Array;
  /** The frame with the highest output score, and what it is (null when every frame scores 0). */
  worst: { frame: number; measure: OutputMeasure; score: number } | null;
}

const BROKEN = 2;
/** Foot slide per frame (mm) that scores 1. */
const SLIDE_MM_AT_1 = 2;
/** Penetration depth (m) that adds 1 to a penetrating frame's score. */
const DEPTH_AT_1 = 0.02;

/**
 * Judges the output of one recording: every measure but "still polite", which needs the models
 * (judgeOutput runs both). `flagged` (per frame) may be given to fold it into the score.
 */
export function judgeMotion(
  input: InputTrack,
  out: OutputTrack,
  segments: readonly MotionSegment[],
  flagged: Uint8Array | null = null,
): OutputReport {
  if (input.frames !== out.frames) throw new RangeError(`input has ${input.frames} frames, output ${out.frames}`);
  const n = out.frames;
  const own = inputMotionQuantiles(input);
  const seam = seamMeasure(out, own, { input, segments });
  const depth = interpenetration(out);
  const slide = footSlide(input, out);
  const limits = jointLimitFrames(out);
  const rest = restPose(segments);
  const added = rest ? addedGestureFrames(input, out, segments, rest) : new Uint8Array(n);
  const calm = calmEpisodes(input, out);

  const frameScore = new Float32Array(n);
  const frameMeasure = new Int8Array(n).fill(-1);
  const put = (t: number, m: OutputMeasure, v: number): void => {
    if (v > frameScore[t]!) {
      frameScore[t] = v;
      frameMeasure[t] = OUTPUT_MEASURES.indexOf(m);
    }
  };
  let interpenetrationFrames = 0;
  let addedGestures = 0;
  let jointLimitCount = 0;
  let replacedFrames = 0;
  for (let t = 0; t < n; t++) {
    if (seam.ratio[t]! > 0) put(t, 'seam', seam.ratio[t]!);
    if (flagged?.[t]) put(t, 'flagged', BROKEN);
    if (added[t]) {
      addedGestures++;
      put(t, 'addedGesture', BROKEN);
    }
    if (depth[t]! > 0) {
      interpenetrationFrames++;
      put(t, 'interpenetration', BROKEN + depth[t]! / DEPTH_AT_1);
    }
    if (slide.mm[t]! > 0) put(t, 'footSlide', slide.mm[t]! / SLIDE_MM_AT_1);
    if (limits[t]) {
      jointLimitCount++;
      put(t, 'jointLimit', BROKEN);
    }
    if (out.present[t] && !out.idle[t]) {
      for (let q = 0; q < PART_COUNT; q++) {
        if (out.replaced[t * PART_COUNT + q]) {
          replacedFrames++;
          break;
        }
      }
    }
  }
  let worst: OutputReport['worst'] = null;
  for (let t = 0; t < n; t++) {
    if (frameScore[t]! > (worst?.score ?? 0))
      worst = { frame: t, measure: OUTPUT_MEASURES[frameMeasure[t]!]!, score: frameScore[t]! };
  }
  let flaggedFrames = 0;
  if (flagged) for (let t = 0; t < n; t++) flaggedFrames += flagged[t]!;
  return {
    summary: {
      flaggedFrames,
      worstSeamStepRatio: round(seam.worst.ratio, 1e3),
      addedGestures,
      interpenetrationFrames,
      footSlideMm: round(slide.worstMm, 10),
    },
    inputStepP99: own.pooled.step,
    inputAccelP99: own.pooled.accel,
    worstSeam:
      seam.worst.frame >= 0
        ? {
            frame: seam.worst.frame,
            joint: JOINT_NAMES[seam.worst.joint]!,
            step: seam.worst.step,
            inputP99: own.step[seam.worst.joint]!,
            allowed: seam.worst.allowed,
            ratio: seam.worst.ratio,
          }
        : null,
    worstSeamAccelRatio: seam.worstAccel.ratio,
    jointLimitFrames: jointLimitCount,
    replacedFrames,
    calm,
    worstHandRiseM: calm.reduce((m, e) => Math.max(m, e.handRiseM), 0),
    worstHandSpeedRatio: calm.reduce((m, e) => Math.max(m, e.speedRatio), 0),
    frameScore,
    frameMeasure,
    worst,
  };
}

/** Every measure of one recording's output, "still polite" included (runs the pipeline on the output). */
export async function judgeOutput(
  input: InputTrack,
  out: OutputTrack,
  models: Models,
  settings: PipelineSettings,
  options: Pick<ScoreOptions, 'lookahead'> = {},
): Promise<OutputReport> {
  const { flagged } = await outputFlags(out, models, settings, options, input.neverMeasured);
  return judgeMotion(input, out, models.library.segments, flagged);
}

const round = (v: number, k: number): number => Math.round(v * k) / k;
