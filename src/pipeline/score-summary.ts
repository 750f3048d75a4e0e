import { PART_COUNT, PART_NAMES, type PartName } from '../core/index.js';
import { FLAG_BASELINE, FLAG_GUESS, FLAG_PROPOSED } from './flags.js';
import type { FrameOutput } from './pipeline-types.js';
import type { PipelineSettings } from './settings.js';

/** A scored recording in numbers (`decorum score`'s summary; the CLI adds the judged output to it). */
export interface ScoreSummary {
  frames: number;
  /** Frames with a tracked body, the bridged ones too. */
  present: number;
  /**
   * Frames of nobody played as the motion between the bodies either side (a gap of up to 1 s,
   * bridgeShortGaps in scoreRecording); 0 from createPipeline, whose live input arrives bridged.
   */
  bridged: number;
  idle: number;
  /** Frames where any part was flagged. */
  flagged: number;
  /** Frames each part was flagged. */
  parts: Record<PartName, number>;
  /** Frames where a part was held by each method, and by the sensor's guess (both legs; legs-guard.ts). */
  byMethod: { proposed: number; baseline: number; guess: number };
  /** Times a replacement began (some part went from live to flagged while none was). */
  replacements: number;
  /** Frames each segment was shown, by name. */
  segments: Record<string, number>;
  method: PipelineSettings['method'];
}

/** Counts frames into a ScoreSummary as they come out, in order. */
export class SummaryCounter {
  readonly summary: ScoreSummary;
  private live = true;

  constructor(method: PipelineSettings['method']) {
    this.summary = {
      frames: 0,
      present: 0,
      bridged: 0,
      idle: 0,
      flagged: 0,
      parts: Object.fromEntries(PART_NAMES.map((p) => [p, 0])) as Record<PartName, number>,
      byMethod: { proposed: 0, baseline: 0, guess: 0 },
      replacements: 0,
      segments: {},
      method,
    };
  }

  add(f: FrameOutput): void {
    const s = this.summary;
    const any = f.flaggedParts.length > 0;
    if (any && this.live) s.replacements++;
    this.live = !any;
    s.frames++;
    if (f.present) s.present++;
    if (f.idle) s.idle++;
    if (f.flaggedParts.length) s.flagged++;
    let bits = 0;
    for (let q = 0; q < PART_COUNT; q++) {
      if (f.partFlags[q]) s.parts[PART_NAMES[q]!]++;
      bits |= f.partFlags[q]!;
    }
    if (bits & FLAG_PROPOSED) s.byMethod.proposed++;
    if (bits & FLAG_BASELINE) s.byMethod.baseline++;
    if (bits & FLAG_GUESS) s.byMethod.guess++;
    if (f.segment) s.segments[f.segment.name] = (s.segments[f.segment.name] ?? 0) + 1;
  }
}
