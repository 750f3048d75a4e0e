import { describe, expect, it } from 'vitest';
import {
  MIN_SPAN,
  clampWindow,
  follow,
  frameToX,
  fullWindow,
  isFull,
  panBy,
  tickStepFrames,
  TimelineView,
  visibleFrames,
  xToFrame,
  zoomAt,
} from '../../../../src/app/playback/timeline-zoom.js';

describe('timeline zoom maths', () => {
  const n = 1200;
  it('unzoomed maps frame 0 to the left edge and the last frame to the right, as the strip always did', () => {
    const w = fullWindow(n);
    expect(frameToX(w, 0, 92, 1000)).toBe(92);
    expect(frameToX(w, n - 1, 92, 1000)).toBe(1000);
    expect(xToFrame(w, 92, 92, 1000, n)).toBe(0);
    expect(xToFrame(w, 1000, 92, 1000, n)).toBe(n - 1);
    expect(xToFrame(w, 5000, 92, 1000, n)).toBe(n - 1);
    expect(isFull(w, n)).toBe(true);
  });

  it('zooms around the anchor: the anchor frame stays where it was on screen', () => {
    const w = fullWindow(n);
    const z = zoomAt(w, n, 300, 4);
    expect(z.span).toBeCloseTo((n - 1) / 4);
    expect(frameToX(z, 300, 0, 1000)).toBeCloseTo(frameToX(w, 300, 0, 1000));
    expect(isFull(z, n)).toBe(false);
  });

  it('zooms in down to single frames and no further, and out to the whole recording and no further', () => {
    let w = fullWindow(n);
    for (let i = 0; i < 100; i++) w = zoomAt(w, n, 600, 1.5);
    expect(w.span).toBe(MIN_SPAN);
    // At 1000 px a frame is then a block over a hundred pixels wide.
    expect(1000 / w.span).toBeGreaterThan(100);
    expect(xToFrame(w, frameToX(w, 601, 0, 1000), 0, 1000, n)).toBe(601);
    for (let i = 0; i < 100; i++) w = zoomAt(w, n, 600, 1 / 1.5);
    expect(w).toEqual(fullWindow(n));
  });

  it('keeps the window inside the recording when zooming at an edge or panning past it', () => {
    const z = zoomAt(fullWindow(n), n, 0, 10);
    expect(z.start).toBe(0);
    const end = zoomAt(fullWindow(n), n, n - 1, 10);
    expect(end.start + end.span).toBeCloseTo(n - 1);
    expect(panBy(z, n, -500).start).toBe(0);
    const far = panBy(z, n, 1e9);
    expect(far.start + far.span).toBeCloseTo(n - 1);
    expect(clampWindow({ start: NaN, span: NaN }, n)).toEqual(fullWindow(n));
    // A recording shorter than the smallest window: the whole of it.
    expect(zoomAt(fullWindow(3), 3, 1, 10)).toEqual(fullWindow(3));
  });

  it('turns the page when the playhead leaves the window, and leaves it alone inside', () => {
    const w = { start: 100, span: 100 };
    expect(follow(w, n, 150)).toBe(w);
    expect(follow(w, n, 201)).toEqual({ start: 191, span: 100 });
    expect(follow(w, n, 50)).toEqual({ start: 0, span: 100 });
  });

  it('lists the frames in view and spaces ruler ticks by frames when zoomed in, seconds when not', () => {
    expect(visibleFrames({ start: 10.5, span: 6 }, n)).toEqual({ first: 10, last: 17 });
    expect(tickStepFrames(100, 30)).toBe(1);
    expect(tickStepFrames(20, 30)).toBe(5);
    // The whole 40 s at 1000 px: 5-second ticks, as before zooming existed.
    expect(tickStepFrames(1000 / 1199, 30)).toBe(150);
    expect(tickStepFrames(1000 / 1199, 30) % 30).toBe(0);
  });

  it('shares one window between the strip and the lanes, and tells them when it changes', () => {
    const v = new TimelineView();
    let calls = 0;
    v.onChange(() => calls++);
    v.setFrameCount(n);
    v.setGeometry(92, 1000);
    expect(v.zoomed).toBe(false);
    v.zoom(2, 600);
    expect(v.zoomed).toBe(true);
    expect(v.frameAt(v.x(700))).toBe(700);
    v.reset();
    expect(v.zoomed).toBe(false);
    expect(calls).toBe(4);
    v.setFrameCount(600); // another recording: unzoomed over its frames
    expect(v.window).toEqual(fullWindow(600));
  });
});
