import { describe, expect, it } from 'vitest';
import { ratioRgb } from '../../../../src/app/panel/colour.js';
import { AT_LIMIT, outputLaneColumns, outputLaneRatio } from '../../../../src/app/panel/output-lane.js';

describe('the output lane', () => {
  it('shows each column the worst frame under it, so a one-frame seam is never averaged away', () => {
    const score = new Float32Array(100);
    score[37] = 1.8;
    score[80] = 0.4;
    const cols = outputLaneColumns(score, 0, 100, 10, 100);
    expect(Array.from(cols)).toEqual([0, 0, 0, 1.7999999523162842, 0, 0, 0, 0, 0.4000000059604645, 0]);
  });

  it('zoomed in, one frame fills several columns', () => {
    const score = Float32Array.from([0, 2, 0, 0]);
    const cols = outputLaneColumns(score, 0, 2, 8, 4);
    // Frames 0 and 1 of 4 fill the 8 columns: frame 1 takes the middle four.
    expect(Array.from(cols)).toEqual([0, 0, 2, 2, 2, 2, 0, 0]);
  });

  it('follows the visible window', () => {
    const score = new Float32Array(50);
    score[5] = 3;
    expect(Math.max(...outputLaneColumns(score, 10, 40, 20, 50))).toBe(0);
    expect(Math.max(...outputLaneColumns(score, 0, 10, 20, 50))).toBe(3);
  });

  it('has nothing to show without a judged output', () => {
    expect(Array.from(outputLaneColumns(new Float32Array(0), 0, 10, 4, 10))).toEqual([-1, -1, -1, -1]);
  });

  it('shows a goal met at its limit in amber, and only a score past it in the red of a threshold crossed', () => {
    const amber = ratioRgb(0.999);
    expect(ratioRgb(outputLaneRatio(1))).toEqual(amber);
    expect(ratioRgb(outputLaneRatio(1.0003))).toEqual(amber); // a seam at the limit, float rounding
    expect(ratioRgb(outputLaneRatio(0.5))).toEqual(ratioRgb(0.5));
    const past = ratioRgb(outputLaneRatio(AT_LIMIT + 0.01));
    expect(past).toEqual(ratioRgb(1.01));
    expect(past).not.toEqual(amber);
    // The input's scale itself is untouched: a joint at exactly its threshold is red.
    expect(ratioRgb(1)).not.toEqual(amber);
  });
});
