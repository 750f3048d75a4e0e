import { annotators, type LabelFile, type LabelSegment } from './label-file.js';

/**
 * How an imported label file joins the labels being edited (label mode's Import). Into the editor go
 * this annotator's segments, or, while the editor is still empty, those of a file of one annotator
 * (continuing someone's labels). Every other annotator's segments are kept for comparison under a name
 * of their own, never written over anyone's saved labels. No DOM, so the rules are unit-tested in Node.
 */
export interface ImportPlan {
  /** The file's annotator whose segments go into the editor ('' = unnamed), or null: none do. */
  into: string | null;
  /** Those segments, in the file's order (empty when `into` is null). */
  segments: LabelSegment[];
  /** The file's other annotators, sorted as `annotators` sorts them: each is kept for comparison. */
  kept: string[];
}

/** The plan for `file` imported by annotator `me`; null when the file has no segments at all. */
export function planImport(file: LabelFile, me: string, editorEmpty: boolean): ImportPlan | null {
  const groups = annotators(file);
  if (!groups.length) return null;
  const into = groups.includes(me) ? me : groups.length <= 1 && editorEmpty ? (groups[0] ?? '') : null;
  return { into, segments: into === null ? [] : segmentsBy(file, into), kept: groups.filter((g) => g !== into) };
}

/** The segments of one annotator ('' = the unnamed ones). */
export function segmentsBy(file: LabelFile, annotator: string): LabelSegment[] {
  return file.segments.filter((s) => (s.annotator ?? '') === annotator);
}

/** One annotator's segments of `file` as a label file of their own, every segment renamed to `as`. */
export function keptFile(file: LabelFile, annotator: string, as: string): LabelFile {
  return { ...file, segments: segmentsBy(file, annotator).map((s) => ({ ...s, annotator: as })) };
}

/**
 * `name` when nobody has it, else "name (suffix)", "name (suffix 2)", ...: a kept annotator never lands on
 * labels already saved under that name (`suffix` is the translated "imported").
 */
export function freeName(name: string, taken: ReadonlySet<string>, suffix: string): string {
  if (!taken.has(name)) return name;
  for (let k = 1; ; k++) {
    const n = `${name} (${suffix}${k > 1 ? ` ${k}` : ''})`;
    if (!taken.has(n)) return n;
  }
}
