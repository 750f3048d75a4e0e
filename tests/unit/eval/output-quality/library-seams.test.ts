/*
 * A seam between two stored motions judged: in development cross-legs 610050 (a seed in no split, committed
 * models) the torso plays bow-15-a, which ends at 17.5 s and is picked again, 0.13 rad from where it ended.
 * The blend joins no motion of the operator's, so it goes at half the pace a blend into the library may
 * (LIBRARY_SEAM_PACE in src/pipeline/joint-sources.ts): at the whole of it SpineBase turned 1.08 times the
 * operator's own 99th-percentile step.
 */
import { describe, expect, it } from 'vitest';
import { inputTrack, judgeOutput, OutputRecorder } from '../../../../src/eval/output-quality/index.js';
import { scoreRecording } from '../../../../src/pipeline/index.js';
import { freshSynthCase } from '../../pipeline/validation-case.js';

describe('A segment picked again', () => {
  it("reconnects no faster than the operator's own 99th-percentile step", async () => {
    const { rec, models, settings } = await freshSynthCase('cross-legs', 610050);
    const shown = new OutputRecorder(rec);
    const reconnects: number[] = [];
    let last: { name: string; tau: number } | null = null;
    await scoreRecording(rec, models, settings, (f) => {
      shown.add(f);
      const seg = f.segment;
      if (seg && last && seg.name === last.name && seg.tau < last.tau) reconnects.push(f.i);
      last = seg ? { name: seg.name, tau: seg.tau } : null;
    });
    // The case is still the one described: bow-15-a picked again as it ends, about 17.5 s in.
    expect(reconnects.some((i) => Math.abs(i / 30 - 17.5) < 0.5)).toBe(true);
    const report = await judgeOutput(inputTrack(rec), shown.finish(), models, settings);
    expect(report.summary.worstSeamStepRatio).toBeLessThanOrEqual(1);
    expect(report.summary.flaggedFrames).toBe(0);
  }, 60_000);
});
