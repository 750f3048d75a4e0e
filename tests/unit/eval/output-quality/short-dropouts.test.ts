/*
 * A short dropout judged: development stretch 610058 (a seed in no split, committed models) loses the
 * operator twice for 0.8 s with the arms raised. Bridged as the live camera bridges it (bridgeShortGaps in
 * scoreRecording), the avatar's arms do not come down into the idle motion and swing back up 3 rad,
 * which our own detector flagged in 50 output frames.
 */
import { describe, expect, it } from 'vitest';
import { inputTrack, judgeOutput, OutputRecorder } from '../../../../src/eval/output-quality/index.js';
import { scoreRecording } from '../../../../src/pipeline/index.js';
import { freshSynthCase } from '../../pipeline/validation-case.js';

describe('The output through a short dropout', () => {
  it('plays the motion between the bodies, and our own detector flags none of it', async () => {
    const { rec, models, settings } = await freshSynthCase('stretch', 610058);
    const gaps: [number, number][] = [];
    for (let t = 1; t < rec.frameCount; t++) {
      if (rec.present[t - 1] && !rec.present[t]) gaps.push([t, t]);
      if (!rec.present[t - 1] && rec.present[t] && gaps.length) gaps.at(-1)![1] = t;
    }
    // The two dropouts, each under 1 s body to body.
    expect(gaps.map(([a, b]) => b - a)).toEqual([25, 25]);
    const shown = new OutputRecorder(rec);
    const idle: number[] = [];
    await scoreRecording(rec, models, settings, (f) => {
      shown.add(f);
      if (f.idle) idle.push(f.i);
    });
    expect(idle).toEqual([]);
    const report = await judgeOutput(inputTrack(rec), shown.finish(), models, settings);
    expect(report.summary.flaggedFrames).toBe(0);
  }, 60_000);
});
