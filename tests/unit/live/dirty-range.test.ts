/* The frames of the live window the shell must redraw: everything written since it was last told. */
import { describe, expect, it } from 'vitest';
import { DirtyRange } from '../../../src/live/dirty-range.js';

describe('DirtyRange', () => {
  it('runs from the first frame written to the newest, and is told once', () => {
    const d = new DirtyRange();
    expect(d.take()).toBeNull();
    d.written(10, 14);
    d.written(14, 20);
    expect(d.take()).toEqual({ start: 10, end: 20 });
    expect(d.take()).toBeNull();
    d.written(20, 22);
    expect(d.take()).toEqual({ start: 20, end: 22 });
  });

  it('is the whole window when the window shifts', () => {
    const d = new DirtyRange();
    d.written(10, 14);
    d.all(1800);
    expect(d.take()).toEqual({ start: 0, end: 1800 });
  });
});
