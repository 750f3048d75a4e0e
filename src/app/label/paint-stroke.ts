import type { Brush, LabelEditor } from '../../labels/index.js';
import type { LanePaint } from './lane-layout.js';

/**
 * Drawing ranges with a held key (L marks, E erases): the stroke covers every frame the playhead passes
 * while the key is down, playing or stepping, and becomes one edit (one undo step) when it ends. No DOM,
 * so it is unit-tested in Node.
 */
export class PaintStroke {
  /** First and last frame covered so far, inclusive. */
  lo: number;
  hi: number;
  /** Where the playhead was last seen. */
  last: number;

  constructor(
    readonly erase: boolean,
    frame: number,
  ) {
    this.lo = frame;
    this.hi = frame;
    this.last = frame;
  }

  /**
   * Covers `frame` too. False (and nothing covered) when playback looped back to the start: the caller
   * ends this stroke, keeping what was painted, and starts another from there.
   */
  follow(frame: number, playing: boolean): boolean {
    if (playing && frame < this.last) return false;
    this.lo = Math.min(this.lo, frame);
    this.hi = Math.max(this.hi, frame);
    this.last = frame;
    return true;
  }

  /** The stroke as one edit: [lo, hi] marked with the brush's parts and note, or made appropriate again. */
  applyTo(editor: LabelEditor, brush: Brush): void {
    if (this.erase) editor.erase(this.lo, this.hi + 1);
    else editor.mark(this.lo, this.hi + 1, brush);
  }

  /** What the lanes draw over your lane meanwhile (a copy: the stroke goes on changing). */
  overlay(): LanePaint {
    return { lo: this.lo, hi: this.hi, erase: this.erase };
  }
}
