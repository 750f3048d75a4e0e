/**
 * The timeline's zoom: which frames the strip (and the label lanes under it) show, and how a frame maps
 * to an x. Pure maths and a small state holder, no DOM, so the rules are unit-tested in Node
 * (tests/unit/app/playback/timeline-zoom.test.ts).
 *
 * A window is `start` (the frame at the left edge, may be fractional) and `span` (frames from the left
 * edge to the right edge). Unzoomed it is {0, frameCount - 1}: frame 0 at the left edge and the last
 * frame at the right, as the strip always drew it. Zoomed in, the window holds at least MIN_SPAN
 * frames, so each frame of a recording is a block wide enough to point at.
 */
export interface ZoomWindow {
  start: number;
  span: number;
}

/** Fewest frames the window shows (zoomed all the way in). */
export const MIN_SPAN = 6;
/** One wheel notch or one +/- press zooms by this factor. */
export const ZOOM_STEP = 1.5;

export function fullSpan(frameCount: number): number {
  return Math.max(1, frameCount - 1);
}

export function fullWindow(frameCount: number): ZoomWindow {
  return { start: 0, span: fullSpan(frameCount) };
}

export function isFull(w: ZoomWindow, frameCount: number): boolean {
  return w.start <= 0 && w.span >= fullSpan(frameCount);
}

/** The window moved and sized back inside the recording. */
export function clampWindow(w: ZoomWindow, frameCount: number, minSpan = MIN_SPAN): ZoomWindow {
  const full = fullSpan(frameCount);
  const span = Math.min(full, Math.max(Math.min(minSpan, full), Number.isFinite(w.span) ? w.span : full));
  const start = Math.min(full - span, Math.max(0, Number.isFinite(w.start) ? w.start : 0));
  return { start, span };
}

/**
 * Zooms by `factor` (> 1 in, < 1 out) keeping frame `anchor` where it is on screen (the frame under the
 * pointer for the wheel, the playhead for the keys).
 */
export function zoomAt(
  w: ZoomWindow,
  frameCount: number,
  anchor: number,
  factor: number,
  minSpan = MIN_SPAN,
): ZoomWindow {
  if (!(factor > 0) || !Number.isFinite(factor)) return clampWindow(w, frameCount, minSpan);
  const span = clampWindow({ start: 0, span: w.span / factor }, frameCount, minSpan).span;
  const a = Math.min(fullSpan(frameCount), Math.max(0, anchor));
  const start = a - ((a - w.start) * span) / w.span;
  return clampWindow({ start, span }, frameCount, minSpan);
}

/** Moves the window by `frames` (negative: earlier). */
export function panBy(w: ZoomWindow, frameCount: number, frames: number, minSpan = MIN_SPAN): ZoomWindow {
  return clampWindow({ start: w.start + frames, span: w.span }, frameCount, minSpan);
}

/**
 * Keeps `frame` in view: unchanged while it is inside the window, else the window pages so the frame
 * sits a tenth of the way in from the edge it came from (playback running off the right edge turns the
 * page rather than dragging the view frame by frame).
 */
export function follow(w: ZoomWindow, frameCount: number, frame: number, minSpan = MIN_SPAN): ZoomWindow {
  if (frame >= w.start && frame <= w.start + w.span) return w;
  const start = frame < w.start ? frame - w.span * 0.9 : frame - w.span * 0.1;
  return clampWindow({ start, span: w.span }, frameCount, minSpan);
}

/** The x of a frame, for a strip whose frames run from x0 to x1. */
export function frameToX(w: ZoomWindow, frame: number, x0: number, x1: number): number {
  return x0 + ((frame - w.start) / w.span) * (x1 - x0);
}

/** The frame (an integer in [0, frameCount)) nearest x. */
export function xToFrame(w: ZoomWindow, x: number, x0: number, x1: number, frameCount: number): number {
  const f = w.start + ((x - x0) / Math.max(1, x1 - x0)) * w.span;
  return Math.min(Math.max(0, frameCount - 1), Math.max(0, Math.round(f)));
}

/** The frames [first, last] at least partly in view. */
export function visibleFrames(w: ZoomWindow, frameCount: number): { first: number; last: number } {
  const first = Math.max(0, Math.floor(w.start));
  const last = Math.min(frameCount - 1, Math.ceil(w.start + w.span));
  return { first, last: Math.max(first, last) };
}

/** Frames between ruler ticks so neighbours are at least minPx apart: 1, 2, 5, 10, 15 frames, then seconds. */
export function tickStepFrames(pxPerFrame: number, fps: number, minPx = 70): number {
  const steps = [1, 2, 5, 10, 15].concat([1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 1800, 3600].map((s) => s * fps));
  return steps.find((s) => s * pxPerFrame >= minPx) ?? steps[steps.length - 1]!;
}

/**
 * The window shared by the strip and the lanes under it. The strip owns the geometry (its x0..x1 in CSS
 * pixels) and the frame count; anyone may zoom or pan; listeners redraw.
 */
export class TimelineView {
  window: ZoomWindow = { start: 0, span: 1 };
  frameCount = 0;
  x0 = 0;
  x1 = 1;
  private readonly listeners = new Set<() => void>();
  private laneAnchor: Element | null = null;
  private readonly lanes: Element[] = [];

  onChange(fn: () => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** A new recording: unzoomed. */
  setFrameCount(n: number): void {
    this.frameCount = n;
    this.set(fullWindow(n), true);
  }

  setGeometry(x0: number, x1: number): void {
    if (x0 === this.x0 && x1 === this.x1) return;
    this.x0 = x0;
    this.x1 = Math.max(x0 + 1, x1);
    this.emit();
  }

  get zoomed(): boolean {
    return !isFull(this.window, this.frameCount);
  }

  /** Pixels per frame at the current zoom. */
  get pxPerFrame(): number {
    return (this.x1 - this.x0) / this.window.span;
  }

  x(frame: number): number {
    return frameToX(this.window, frame, this.x0, this.x1);
  }

  frameAt(x: number): number {
    return xToFrame(this.window, x, this.x0, this.x1, this.frameCount);
  }

  /** The frame under x, not rounded (an edge between two frames is at a whole number). */
  position(x: number): number {
    return this.window.start + ((x - this.x0) / Math.max(1, this.x1 - this.x0)) * this.window.span;
  }

  zoom(factor: number, anchor: number): void {
    this.set(zoomAt(this.window, this.frameCount, anchor, factor));
  }

  pan(frames: number): void {
    this.set(panBy(this.window, this.frameCount, frames));
  }

  reset(): void {
    this.set(fullWindow(this.frameCount));
  }

  follow(frame: number): void {
    this.set(follow(this.window, this.frameCount, frame));
  }

  /** The strip says where lanes go: right under it, in the order they were added. */
  attachLanes(anchor: Element): void {
    this.laneAnchor = anchor;
    this.mountLanes();
  }

  /** A lane under the timeline (label mode's lanes), sharing its zoom; mounted once the strip is there. */
  addLane(el: Element): void {
    if (!this.lanes.includes(el)) this.lanes.push(el);
    this.mountLanes();
  }

  private mountLanes(): void {
    let prev = this.laneAnchor;
    if (!prev) return;
    for (const el of this.lanes) {
      prev.after(el);
      prev = el;
    }
  }

  private set(w: ZoomWindow, always = false): void {
    if (!always && w.start === this.window.start && w.span === this.window.span) return;
    this.window = w;
    this.emit();
  }

  private emit(): void {
    for (const fn of [...this.listeners]) fn();
  }
}

const views = new WeakMap<object, TimelineView>();

/** The one timeline view of an app (keyed by its store). */
export function timelineView(owner: object): TimelineView {
  let v = views.get(owner);
  if (!v) views.set(owner, (v = new TimelineView()));
  return v;
}
