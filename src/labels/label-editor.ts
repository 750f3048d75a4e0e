import { PART_NAMES, type PartName } from '../core/index.js';
import { sortParts, type LabelFile, type LabelSegment } from './label-file.js';

/**
 * One annotator's labels of one recording while they are being edited: a list of non-overlapping
 * inappropriate segments (painting over a range replaces what was there, like a brush), with unlimited
 * undo and redo. No DOM, so the editing rules are unit-tested in Node.
 */
export interface Brush {
  /** Empty = whole body. */
  parts: PartName[];
  note: string;
}

type Segs = readonly Readonly<LabelSegment>[];

export class LabelEditor {
  private segs: Segs;
  private readonly undoStack: Segs[] = [];
  private readonly redoStack: Segs[] = [];
  private readonly listeners = new Set<() => void>();

  constructor(
    readonly frameCount: number,
    readonly fps: number,
    readonly annotator: string,
    initial: readonly LabelSegment[] = [],
  ) {
    this.segs = normalise(
      initial.map((s) => this.own(s)),
      frameCount,
    );
  }

  get segments(): Segs {
    return this.segs;
  }

  /** The labels as a label file (every segment carries this annotator's name, when there is one). */
  toLabelFile(): LabelFile {
    return {
      version: 1,
      frameCount: this.frameCount,
      fps: this.fps,
      segments: this.segs.map((s) => ({ ...s, ...(s.parts ? { parts: [...s.parts] } : {}) })),
    };
  }

  onChange(fn: () => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** Index of the segment covering frame, or -1. */
  segmentAt(frame: number): number {
    return this.segs.findIndex((s) => s.start <= frame && frame < s.end);
  }

  /** Marks [start, end) inappropriate with the brush's parts and note, replacing labels there. */
  mark(start: number, end: number, brush: Brush = { parts: [], note: '' }): boolean {
    [start, end] = this.clampRange(start, end);
    if (end <= start) return false;
    const seg: LabelSegment = { start, end, label: 'inappropriate' };
    if (brush.parts.length) seg.parts = sortParts(brush.parts);
    if (brush.note) seg.note = brush.note;
    return this.commit([...cut(this.segs, start, end), this.own(seg)]);
  }

  /** Makes [start, end) appropriate again. */
  erase(start: number, end: number): boolean {
    [start, end] = this.clampRange(start, end);
    if (end <= start) return false;
    return this.commit(cut(this.segs, start, end));
  }

  /** Adds or removes one part on segment i (removing the last part leaves it whole-body). */
  togglePart(i: number, part: PartName): boolean {
    const s = this.segs[i];
    if (!s) return false;
    const has = s.parts?.includes(part) ?? false;
    const parts = has ? s.parts!.filter((p) => p !== part) : sortParts([...(s.parts ?? []), part]);
    return this.replace(i, { ...s, parts });
  }

  /**
   * Moves range i's edges to [start, end) (dragged on the timeline), one undoable step. An edge stops at
   * the neighbouring range and the range keeps at least one frame (src/labels/range-drag.ts).
   */
  resize(i: number, start: number, end: number): boolean {
    const s = this.segs[i];
    if (!s || !Number.isFinite(start) || !Number.isFinite(end)) return false;
    const floor = i > 0 ? this.segs[i - 1]!.end : 0;
    const ceil = i + 1 < this.segs.length ? this.segs[i + 1]!.start : this.frameCount;
    const a = Math.min(ceil - 1, Math.max(floor, Math.round(start)));
    const b = Math.min(ceil, Math.max(a + 1, Math.round(end)));
    return this.replace(i, { ...s, start: a, end: b });
  }

  setNote(i: number, note: string): boolean {
    const s = this.segs[i];
    if (!s) return false;
    return this.replace(i, { ...s, note });
  }

  remove(i: number): boolean {
    if (!this.segs[i]) return false;
    return this.commit(this.segs.filter((_, k) => k !== i));
  }

  /** Replaces every label (an import); undoable like any other edit. */
  replaceAll(segments: readonly LabelSegment[]): boolean {
    return this.commit(segments.map((s) => this.own(s)));
  }

  get canUndo(): boolean {
    return this.undoStack.length > 0;
  }

  get canRedo(): boolean {
    return this.redoStack.length > 0;
  }

  undo(): boolean {
    const prev = this.undoStack.pop();
    if (!prev) return false;
    this.redoStack.push(this.segs);
    this.segs = prev;
    this.changed();
    return true;
  }

  redo(): boolean {
    const next = this.redoStack.pop();
    if (!next) return false;
    this.undoStack.push(this.segs);
    this.segs = next;
    this.changed();
    return true;
  }

  private replace(i: number, seg: LabelSegment): boolean {
    return this.commit(this.segs.map((s, k) => (k === i ? this.own(seg) : s)));
  }

  private commit(next: LabelSegment[]): boolean {
    const norm = normalise(next, this.frameCount);
    if (sameSegments(norm, this.segs)) return false;
    this.undoStack.push(this.segs);
    this.redoStack.length = 0;
    this.segs = norm;
    this.changed();
    return true;
  }

  private own(s: Readonly<LabelSegment>): LabelSegment {
    const out: LabelSegment = { start: s.start, end: s.end, label: 'inappropriate' };
    if (s.parts?.length) out.parts = sortParts(s.parts.filter((p) => PART_NAMES.includes(p)));
    if (this.annotator) out.annotator = this.annotator;
    if (s.note) out.note = s.note;
    return out;
  }

  private clampRange(a: number, b: number): [number, number] {
    const lo = Math.max(0, Math.min(a, b));
    const hi = Math.min(this.frameCount, Math.max(a, b));
    return [Math.round(lo), Math.round(hi)];
  }

  private changed(): void {
    for (const fn of [...this.listeners]) fn();
  }
}

/** Segments with [start, end) removed (a segment spanning it splits in two). */
function cut(segs: Segs, start: number, end: number): LabelSegment[] {
  const out: LabelSegment[] = [];
  for (const s of segs) {
    if (s.end <= start || s.start >= end) out.push({ ...s });
    else {
      if (s.start < start) out.push({ ...s, end: start });
      if (s.end > end) out.push({ ...s, start: end });
    }
  }
  return out;
}

/**
 * Sorted, clamped, frozen; later segments win where they overlap (an import may overlap); touching
 * segments with the same parts and note merge, so a painted range is one segment however it was painted.
 */
function normalise(segs: readonly LabelSegment[], frameCount: number): Segs {
  const clamped = segs
    .map((s) => ({ ...s, start: Math.max(0, s.start), end: Math.min(frameCount, s.end) }))
    .filter((s) => s.end > s.start);
  let flat = [...clamped].sort((a, b) => a.start - b.start);
  if (flat.some((s, i) => i > 0 && s.start < flat[i - 1]!.end)) {
    // Overlaps (imports only: edits cut first): replay in the given order so later ones win.
    flat = [];
    for (const s of clamped) flat = [...cut(flat, s.start, s.end), s];
    flat.sort((a, b) => a.start - b.start);
  }
  const out: LabelSegment[] = [];
  for (const s of flat) {
    const last = out[out.length - 1];
    if (last && last.end === s.start && sameContent(last, s)) last.end = s.end;
    else out.push({ ...s });
  }
  for (const s of out) {
    if (s.parts && !s.parts.length) delete s.parts;
    if (s.note === '') delete s.note;
    Object.freeze(s.parts);
    Object.freeze(s);
  }
  return Object.freeze(out);
}

function sameContent(a: Readonly<LabelSegment>, b: Readonly<LabelSegment>): boolean {
  return (
    (a.parts ?? []).join() === (b.parts ?? []).join() &&
    (a.note ?? '') === (b.note ?? '') &&
    a.annotator === b.annotator
  );
}

function sameSegments(a: Segs, b: Segs): boolean {
  return (
    a.length === b.length && a.every((s, i) => s.start === b[i]!.start && s.end === b[i]!.end && sameContent(s, b[i]!))
  );
}
