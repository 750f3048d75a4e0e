/**
 * The frames of the live window written since the shell was last told, so that it redraws only those
 * (the timeline strip, the body map) a few times a second instead of on every chunk. When the window
 * drops its oldest frames every frame moves, and all of it is dirty.
 */
export class DirtyRange {
  private range: [number, number] | null = null;

  /** Frames [start, end) were written after the ones before: the range runs to the newest write. */
  written(start: number, end: number): void {
    this.range = this.range ? [Math.min(this.range[0], start), end] : [start, end];
  }

  /** The window shifted: its whole capacity is dirty. */
  all(capacity: number): void {
    this.range = [0, capacity];
  }

  /** The range to redraw, once; null when nothing was written since. */
  take(): { start: number; end: number } | null {
    const r = this.range;
    this.range = null;
    return r ? { start: r[0], end: r[1] } : null;
  }
}
