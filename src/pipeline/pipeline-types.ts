import type { PartName, RootTransform } from '../core/index.js';
import type { LiveBlend } from './live-blend.js';
import type { PipelineSettings } from './settings.js';

/** One frame in. Give features or positions (or both); neither, or null, means nobody is tracked. */
export interface PipelineInput {
  /** 75 pose features (src/core/features); computed from positions when absent. */
  features?: Float32Array | null;
  /** Root transform; computed from positions when absent (identity when only features are given). */
  root?: RootTransform | null;
  /** 25 per-joint tracking confidences in [0, 1]; all 1 when absent. */
  confidence?: ArrayLike<number> | null;
  /** 75 joint positions, world metres; decoded from the features with adult bone lengths when absent. */
  positions?: ArrayLike<number> | null;
}

export interface SegmentRef {
  index: number;
  name: string;
  /** The segment frame shown at this frame. */
  tau: number;
}

export interface FrameOutput {
  i: number;
  /** A body was tracked (and not lost) in this frame. */
  present: boolean;
  /** The avatar plays idle motion: nobody tracked, or every part unreliable. */
  idle: boolean;
  /** Proposed (autoencoder) scores, 25; zeros without a body. */
  scores: Float32Array;
  /** Baseline (rules) scores, 25; zeros without a body. */
  baselineScores: Float32Array;
  /** Per joint, FLAG_PROPOSED | FLAG_BASELINE of the methods in use that flag it. */
  jointFlags: Uint8Array;
  /**
   * Per part (PART_NAMES order), the methods holding it flagged (after hysteresis and dwell; a leg kept
   * replaced with the other, FrameStep.keepLegsTogether, reports the other's), and FLAG_GUESS on a part a
   * guard replaces for the sensor's guess (both legs: legs-guard.ts; an arm: shown-guard.ts); 0 = live.
   */
  partFlags: Uint8Array;
  flaggedJoints: number[];
  flaggedParts: PartName[];
  /**
   * Parts none of whose scores rest on measured joints (measured-evidence.ts): only inferred or placed,
   * so they are reported as untracked and never flagged by the autoencoder; empty without a body.
   */
  untrackedParts: PartName[];
  segment: SegmentRef | null;
  /** The output pose: 75 features and the root, ready for the avatar. */
  features: Float32Array;
  root: RootTransform;
  /** Some joint is still inertializing towards its source. */
  blending: boolean;
  /** Per joint, the inertialization offset (rad) still between the shown pose and its source; 0 = settled. */
  offsets: Float32Array;
}

/** Stages timed when a clock is given (benchmarks only; the outputs never depend on it). */
export const STAGES = ['features', 'reliability', 'baseline', 'flags', 'selection', 'compose'] as const;
export type Stage = (typeof STAGES)[number];

export interface PipelineOptions {
  /** Frame rate of the input (default 30). */
  fps?: number;
  /** Milliseconds clock (e.g. performance.now) to time each stage of every step into stageMs. */
  clock?: () => number;
  /** Root shown before anyone is tracked (default: the origin, facing +Z). */
  initialRoot?: RootTransform;
  /** Blending for a live display (LIVE_BLEND); default off. See LiveBlend. */
  liveBlend?: LiveBlend;
  /**
   * Frames the scores look ahead, which is the display delay: 0 (a causal detector, no delay) up to the
   * model card's thresholds.lookaheadFrames, which is the default. Fewer than calibrated catch each reach
   * later and flag no more frames (the thresholds were set for the wider window).
   */
  lookahead?: number;
}

/** One frame's result from Pipeline.stepMany. */
export type StepResult = { output: FrameOutput | null; error?: undefined } | { error: unknown; taken: boolean };

export interface Pipeline {
  /**
   * One frame in; out comes the frame `delay` frames before it (null while the first frames fill the
   * lookahead), so output i is always input i.
   *
   * Throws DecorumError naming the frame for a frame it refuses: malformed input, or a reliability score
   * that is not a finite number (a NaN would pass every threshold as "appropriate"). A refused frame is
   * not taken: nothing changes, and the next frame gets its index and is scored as if it had not come.
   * A selector that gives no finite probabilities throws too, for the frame being composed (the one
   * `delay` frames back); the frame stepped in was taken (`taken` counts it), that one output is lost,
   * and the next step composes as usual.
   */
  step(input: PipelineInput): Promise<FrameOutput | null>;
  /**
   * Frames that arrived together (a pose estimate releases a few 30 fps ticks at once), stepped as
   * step() would one by one, with the same outputs bit for bit, but their windows scored by the
   * autoencoder in one batch: a batch of n costs the runtime little more than the pair one frame runs
   * (reliability-windows.ts). One result per input, in order: its output, or what step() would have
   * thrown for it (`taken`: whether the frame was taken all the same, as after a selector failure).
   */
  stepMany(inputs: readonly PipelineInput[]): Promise<StepResult[]>;
  /** Frames taken in since the last reset (refused ones not counted): the index the next one gets. */
  readonly taken: number;
  /**
   * The frames still held back by the lookahead (at the end of a recording). The stream may go on
   * afterwards as after a gap in tracking; output i is still input i.
   */
  flush(): Promise<FrameOutput[]>;
  /** Frames between a frame going in and coming out (the lookahead). */
  readonly delay: number;
  /** With a clock: milliseconds each stage (STAGES order) took in the last step. */
  readonly stageMs: Float64Array | null;
  /** Back to frame 0, forgetting the performer. */
  reset(): void;
  /** Takes effect from the next frame (the state so far is kept). */
  setSettings(s: PipelineSettings): void;
  readonly settings: PipelineSettings;
}
