import { DecorumError, PART_COUNT, PART_NAMES, type PartName } from '../core/index.js';

/**
 * The label file the CLI's `eval` reads and the app's label mode writes (documented in README.md,
 * "Label files"). Frames are half-open ranges [start, end); every frame no segment covers is appropriate.
 * A segment without `parts` means the whole body, so the frame mask is always the OR of the part masks.
 */
export const LABEL_FILE_VERSION = 1;
export const LABEL_VALUES = ['inappropriate'] as const;
export type LabelValue = (typeof LABEL_VALUES)[number];

export interface LabelSegment {
  /** First frame, inclusive. */
  start: number;
  /** Frame after the last one (exclusive). */
  end: number;
  label: LabelValue;
  /** Body parts at fault; omitted or empty = the whole body. */
  parts?: PartName[];
  annotator?: string;
  note?: string;
}

export interface LabelFile {
  version: 1;
  frameCount: number;
  fps: number;
  segments: LabelSegment[];
}

/** Guards against a hostile file making the app allocate gigabytes for masks (about 4.6 days at 30 fps). */
export const MAX_LABEL_FRAMES = 12_000_000;
const MAX_TEXT = 10_000;
const TOP_KEYS = new Set(['version', 'frameCount', 'fps', 'segments']);
const SEGMENT_KEYS = new Set(['start', 'end', 'label', 'parts', 'annotator', 'note']);

/** Parses and validates untrusted label-file text; every problem names the file and the field. */
export function parseLabelFile(text: string, fileName = 'labels.json'): LabelFile {
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    throw new DecorumError(`not valid JSON (${(e as Error).message})`, { file: fileName });
  }
  return validateLabelFile(raw, fileName);
}

/** Validates an already-parsed value (e.g. from IndexedDB) as a LabelFile; returns a clean copy. */
export function validateLabelFile(raw: unknown, fileName = 'labels.json'): LabelFile {
  const fail = (msg: string, field?: string): never => {
    throw new DecorumError(msg, field === undefined ? { file: fileName } : { file: fileName, field });
  };
  if (!isObject(raw)) fail('a label file is a JSON object {"version":1,"frameCount":...,"fps":...,"segments":[...]}');
  const o = raw as Record<string, unknown>;
  for (const k of Object.keys(o)) if (!TOP_KEYS.has(k)) fail(`unknown field (expected ${[...TOP_KEYS].join(', ')})`, k);
  if (o.version !== LABEL_FILE_VERSION) fail(`must be ${LABEL_FILE_VERSION}, got ${show(o.version)}`, 'version');
  const frameCount = o.frameCount;
  if (!isInt(frameCount) || frameCount < 0 || frameCount > MAX_LABEL_FRAMES) {
    fail(`must be a whole number of frames in [0, ${MAX_LABEL_FRAMES}], got ${show(frameCount)}`, 'frameCount');
  }
  const fps = o.fps;
  if (typeof fps !== 'number' || !Number.isFinite(fps) || fps <= 0 || fps > 1000) {
    fail(`must be a number in (0, 1000], got ${show(fps)}`, 'fps');
  }
  if (!Array.isArray(o.segments)) fail(`must be an array, got ${show(o.segments)}`, 'segments');
  const segments = (o.segments as unknown[]).map((s, i) =>
    validateSegment(s, `segments[${i}]`, frameCount as number, fail),
  );
  return { version: 1, frameCount: frameCount as number, fps: fps as number, segments };
}

function validateSegment(
  s: unknown,
  at: string,
  frameCount: number,
  fail: (msg: string, field?: string) => never,
): LabelSegment {
  if (!isObject(s)) return fail(`must be an object {"start","end","label",...}, got ${show(s)}`, at);
  const o = s as Record<string, unknown>;
  for (const k of Object.keys(o))
    if (!SEGMENT_KEYS.has(k)) fail(`unknown field (expected ${[...SEGMENT_KEYS].join(', ')})`, `${at}.${k}`);
  const { start, end } = o;
  if (!isInt(start) || start < 0) fail(`must be a whole frame number >= 0, got ${show(start)}`, `${at}.start`);
  if (!isInt(end) || end <= (start as number) || end > frameCount) {
    fail(
      `must be a whole frame number in (start, frameCount] = (${start as number}, ${frameCount}], got ${show(end)}`,
      `${at}.end`,
    );
  }
  if (!LABEL_VALUES.includes(o.label as LabelValue))
    fail(`must be one of ${LABEL_VALUES.join(', ')}, got ${show(o.label)}`, `${at}.label`);
  const seg: LabelSegment = { start: start as number, end: end as number, label: o.label as LabelValue };
  if (o.parts !== undefined) {
    if (!Array.isArray(o.parts)) fail(`must be an array of ${PART_NAMES.join(', ')}`, `${at}.parts`);
    const parts = o.parts as unknown[];
    parts.forEach((p, k) => {
      if (!PART_NAMES.includes(p as PartName))
        fail(`must be one of ${PART_NAMES.join(', ')}, got ${show(p)}`, `${at}.parts[${k}]`);
      if (parts.indexOf(p) !== k) fail(`"${p as string}" is listed twice`, `${at}.parts[${k}]`);
    });
    if (parts.length) seg.parts = sortParts(parts as PartName[]);
  }
  for (const key of ['annotator', 'note'] as const) {
    const v = o[key];
    if (v === undefined) continue;
    if (typeof v !== 'string' || v.length > MAX_TEXT)
      fail(`must be a string of at most ${MAX_TEXT} characters`, `${at}.${key}`);
    if (v) seg[key] = v;
  }
  return seg;
}

/**
 * Writes a label file: stable key order, segments sorted, one segment per line so files diff well.
 * The output parses back to an equal LabelFile.
 */
export function serializeLabelFile(file: LabelFile): string {
  const segs = sortSegments(file.segments).map((s) => '    ' + JSON.stringify(cleanSegment(s)));
  const body = segs.length ? `[\n${segs.join(',\n')}\n  ]` : '[]';
  return `{\n  "version": ${LABEL_FILE_VERSION},\n  "frameCount": ${file.frameCount},\n  "fps": ${file.fps},\n  "segments": ${body}\n}\n`;
}

function cleanSegment(s: LabelSegment): LabelSegment {
  const out: LabelSegment = { start: s.start, end: s.end, label: s.label };
  if (s.parts?.length) out.parts = sortParts(s.parts);
  if (s.annotator) out.annotator = s.annotator;
  if (s.note) out.note = s.note;
  return out;
}

export function sortSegments(segments: readonly LabelSegment[]): LabelSegment[] {
  return [...segments].sort(
    (a, b) =>
      a.start - b.start ||
      a.end - b.end ||
      cmp(a.annotator ?? '', b.annotator ?? '') ||
      cmp((a.parts ?? []).join(), (b.parts ?? []).join()) ||
      cmp(a.note ?? '', b.note ?? ''),
  );
}

/** Code-unit order, so sorting does not depend on the user's locale. */
export function cmp(a: string, b: string): number {
  return a < b ? -1 : a > b ? 1 : 0;
}

export function sortParts(parts: readonly PartName[]): PartName[] {
  return [...new Set(parts)].sort((a, b) => PART_NAMES.indexOf(a) - PART_NAMES.indexOf(b));
}

export function emptyLabelFile(frameCount: number, fps = 30): LabelFile {
  return { version: 1, frameCount, fps, segments: [] };
}

/** Selects the segments one annotator made (undefined = every segment; '' = the unnamed annotator). */
export interface MaskOptions {
  annotator?: string;
}

function selected(file: LabelFile, opts: MaskOptions): LabelSegment[] {
  if (opts.annotator === undefined) return file.segments;
  return file.segments.filter((s) => (s.annotator ?? '') === opts.annotator);
}

/** 1 for every inappropriate frame (any part), 0 for appropriate ones. */
export function frameMask(file: LabelFile, opts: MaskOptions = {}): Uint8Array {
  const m = new Uint8Array(file.frameCount);
  for (const s of selected(file, opts)) m.fill(1, s.start, Math.min(s.end, file.frameCount));
  return m;
}

/** frameCount * 6 (PART_NAMES order): 1 where that part is inappropriate; a segment without parts marks all six. */
export function partMask(file: LabelFile, opts: MaskOptions = {}): Uint8Array {
  const m = new Uint8Array(file.frameCount * PART_COUNT);
  for (const s of selected(file, opts)) {
    const parts = s.parts?.length ? s.parts.map((p) => PART_NAMES.indexOf(p)) : PART_NAMES.map((_, i) => i);
    for (let f = s.start; f < Math.min(s.end, file.frameCount); f++) for (const p of parts) m[f * PART_COUNT + p] = 1;
  }
  return m;
}

/** The mask of one part (PART_NAMES order), frameCount long. */
export function singlePartMask(parts: Uint8Array, part: number): Uint8Array {
  const n = parts.length / PART_COUNT;
  const m = new Uint8Array(n);
  for (let f = 0; f < n; f++) m[f] = parts[f * PART_COUNT + part]!;
  return m;
}

/** Every annotator named in the file, sorted ('' for segments without one). */
export function annotators(file: LabelFile): string[] {
  return [...new Set(file.segments.map((s) => s.annotator ?? ''))].sort(cmp);
}

/** Ranges [start, end) of consecutive 1s in a mask. */
export function maskRanges(mask: ArrayLike<number>): { start: number; end: number }[] {
  const out: { start: number; end: number }[] = [];
  let start = -1;
  for (let i = 0; i <= mask.length; i++) {
    const on = i < mask.length && mask[i] === 1;
    if (on && start < 0) start = i;
    else if (!on && start >= 0) {
      out.push({ start, end: i });
      start = -1;
    }
  }
  return out;
}

function isObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function isInt(v: unknown): v is number {
  return typeof v === 'number' && Number.isSafeInteger(v);
}

function show(v: unknown): string {
  if (v === undefined) return 'nothing';
  const s = JSON.stringify(v) ?? String(v);
  return s.length > 60 ? s.slice(0, 57) + '...' : s;
}
