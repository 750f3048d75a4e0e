import type { PartName } from '../core/index.js';
import type { Brush, LabelEditor } from './label-editor.js';
import type { LabelSegment } from './label-file.js';

/**
 * Label mode's edits at the playhead, beside the editing rules (label-editor.ts): a part key or the note
 * changes the range under the playhead, or, where there is none (and always while painting), the brush
 * that the next marks get. No DOM, so the rules are unit-tested in Node.
 */

/** The range a part or note edit goes to: its index, or -1 for the brush. */
export function editTarget(editor: LabelEditor | null, frame: number, painting: boolean): number {
  if (!editor || painting) return -1;
  return editor.segmentAt(frame);
}

/** Toggles `part` on the range at the playhead (through the editor, undoable); else returns the brush with it toggled. */
export function togglePartAt(
  editor: LabelEditor | null,
  brush: Brush,
  frame: number,
  painting: boolean,
  part: PartName,
): Brush {
  const i = editTarget(editor, frame, painting);
  if (editor && i >= 0) {
    editor.togglePart(i, part);
    return brush;
  }
  const has = brush.parts.includes(part);
  return { ...brush, parts: has ? brush.parts.filter((p) => p !== part) : [...brush.parts, part] };
}

/** Sets the note of the range at the playhead; else returns the brush with that note. */
export function setNoteAt(
  editor: LabelEditor | null,
  brush: Brush,
  frame: number,
  painting: boolean,
  note: string,
): Brush {
  const i = editTarget(editor, frame, painting);
  if (editor && i >= 0) {
    editor.setNote(i, note);
    return brush;
  }
  return { ...brush, note };
}

/**
 * The frame [ or ] jumps to: the next range edge after `frame` (dir 1) or the last before it (dir -1),
 * an edge being a range's first or last frame; undefined when there is none that way.
 */
export function edgeFrom(segments: readonly Readonly<LabelSegment>[], frame: number, dir: -1 | 1): number | undefined {
  const edges = [...new Set(segments.flatMap((s) => [s.start, Math.max(s.start, s.end - 1)]))].sort((a, b) => a - b);
  return dir > 0 ? edges.find((e) => e > frame) : [...edges].reverse().find((e) => e < frame);
}
