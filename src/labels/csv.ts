import { DecorumError, PART_NAMES, type PartName } from '../core/index.js';
import {
  MAX_LABEL_FRAMES,
  annotators,
  cmp,
  sortParts,
  validateLabelFile,
  type LabelFile,
  type LabelSegment,
} from './label-file.js';

/**
 * Per-frame CSV for spreadsheets: `frame,time,label,parts,annotator,note`, one row per frame and annotator
 * (label `appropriate` / `inappropriate`, parts joined by `;`, empty = whole body). RFC 4180 quoting.
 */
export const CSV_COLUMNS = ['frame', 'time', 'label', 'parts', 'annotator', 'note'] as const;

interface FrameState {
  /** 'all' = whole body. */
  parts: Set<PartName> | 'all';
  notes: string[];
}

export function labelsToCsv(file: LabelFile): string {
  const lines = [CSV_COLUMNS.join(',')];
  const names = annotators(file);
  for (const name of names.length ? names : ['']) {
    const states = frameStates(file, name);
    for (let f = 0; f < file.frameCount; f++) {
      const s = states[f];
      const parts = !s ? '' : s.parts === 'all' ? '' : sortParts([...s.parts]).join(';');
      lines.push(
        [
          String(f),
          formatTime(f / file.fps),
          s ? 'inappropriate' : 'appropriate',
          parts,
          name,
          s ? s.notes.join('; ') : '',
        ]
          .map(csvField)
          .join(','),
      );
    }
  }
  return lines.join('\n') + '\n';
}

/** Overlapping segments of one annotator merge per frame: parts unite, notes are kept in order. */
function frameStates(file: LabelFile, name: string): (FrameState | undefined)[] {
  const states: (FrameState | undefined)[] = new Array(file.frameCount);
  for (const seg of file.segments) {
    if ((seg.annotator ?? '') !== name) continue;
    for (let f = seg.start; f < seg.end && f < file.frameCount; f++) {
      const s = (states[f] ??= { parts: new Set(), notes: [] });
      if (!seg.parts?.length) s.parts = 'all';
      else if (s.parts !== 'all') for (const p of seg.parts) s.parts.add(p);
      if (seg.note && !s.notes.includes(seg.note)) s.notes.push(seg.note);
    }
  }
  return states;
}

function formatTime(t: number): string {
  return String(Math.round(t * 1e6) / 1e6);
}

function csvField(v: string): string {
  return /[",\r\n]/.test(v) || /^\s|\s$/.test(v) ? `"${v.replace(/"/g, '""')}"` : v;
}

export interface CsvImportOptions {
  /** Defaults to the last frame + 1. */
  frameCount?: number;
  /** Defaults to what the time column implies, else 30. */
  fps?: number;
}

/** Reads the CSV above (columns in any order, header required; `time`, `parts`, `annotator`, `note` optional). */
export function csvToLabels(text: string, fileName = 'labels.csv', opts: CsvImportOptions = {}): LabelFile {
  const rows = parseCsv(text, fileName);
  const header = rows.shift();
  if (!header)
    throw new DecorumError('empty file (expected a header row frame,time,label,parts,annotator)', { file: fileName });
  const col = new Map(header.cells.map((h, i) => [h.trim().toLowerCase(), i]));
  for (const need of ['frame', 'label']) {
    if (!col.has(need))
      throw new DecorumError(`the header has no "${need}" column (found: ${header.cells.join(', ')})`, {
        file: fileName,
        line: header.line,
      });
  }
  const get = (r: string[], name: string): string => {
    const i = col.get(name);
    return i === undefined ? '' : (r[i] ?? '').trim();
  };

  // Per annotator, per frame; Map keeps the annotators in first-seen order.
  const byAnnotator = new Map<string, Map<number, FrameState>>();
  let lastFrame = -1;
  let fpsFrom: { frame: number; time: number } | undefined;
  for (const { cells, line } of rows) {
    if (cells.length === 1 && cells[0]!.trim() === '') continue;
    const where = (field: string) => ({ file: fileName, line, field });
    const frameText = get(cells, 'frame');
    const frame = Number(frameText);
    if (!/^\d+$/.test(frameText) || frame >= MAX_LABEL_FRAMES) {
      throw new DecorumError(
        `must be a whole frame number >= 0 (below ${MAX_LABEL_FRAMES}), got "${frameText}"`,
        where('frame'),
      );
    }
    const timeText = get(cells, 'time');
    if (timeText) {
      const time = Number(timeText);
      if (!Number.isFinite(time) || time < 0)
        throw new DecorumError(`must be seconds >= 0, got "${timeText}"`, where('time'));
      if (frame > 0 && time > 0 && (!fpsFrom || frame > fpsFrom.frame)) fpsFrom = { frame, time };
    }
    const label = get(cells, 'label').toLowerCase();
    let on: boolean;
    if (label === 'inappropriate' || label === '1') on = true;
    else if (label === 'appropriate' || label === '0' || label === '') on = false;
    else
      throw new DecorumError(`must be "appropriate" or "inappropriate", got "${get(cells, 'label')}"`, where('label'));
    const parts = parseParts(get(cells, 'parts'), where('parts'));
    lastFrame = Math.max(lastFrame, frame);
    const name = get(cells, 'annotator');
    let frames = byAnnotator.get(name);
    if (!frames) byAnnotator.set(name, (frames = new Map()));
    if (!on) continue;
    const s = frames.get(frame) ?? { parts: new Set<PartName>(), notes: [] };
    if (!parts.length) s.parts = 'all';
    else if (s.parts !== 'all') for (const p of parts) s.parts.add(p);
    const note = get(cells, 'note');
    if (note && !s.notes.includes(note)) s.notes.push(note);
    frames.set(frame, s);
  }

  const frameCount = opts.frameCount ?? lastFrame + 1;
  if (lastFrame >= frameCount) {
    throw new DecorumError(`frame ${lastFrame} is past the recording's ${frameCount} frames`, {
      file: fileName,
      field: 'frame',
    });
  }
  const fps = opts.fps ?? (fpsFrom ? Math.round((fpsFrom.frame / fpsFrom.time) * 1000) / 1000 : 30);
  const segments: LabelSegment[] = [];
  for (const [name, frames] of [...byAnnotator].sort((a, b) => cmp(a[0], b[0]))) {
    segments.push(...runsToSegments(frames, name));
  }
  return validateLabelFile({ version: 1, frameCount, fps, segments }, fileName);
}

/** Consecutive frames with the same parts and note become one segment. */
function runsToSegments(frames: Map<number, FrameState>, annotator: string): LabelSegment[] {
  const keyOf = (s: FrameState) =>
    (s.parts === 'all' ? '*' : sortParts([...s.parts]).join(';')) + '\u0000' + s.notes.join('; ');
  const out: LabelSegment[] = [];
  let cur: { seg: LabelSegment; key: string } | undefined;
  for (const f of [...frames.keys()].sort((a, b) => a - b)) {
    const s = frames.get(f)!;
    const key = keyOf(s);
    if (cur && cur.seg.end === f && cur.key === key) {
      cur.seg.end = f + 1;
      continue;
    }
    const seg: LabelSegment = { start: f, end: f + 1, label: 'inappropriate' };
    if (s.parts !== 'all' && s.parts.size) seg.parts = sortParts([...s.parts]);
    if (annotator) seg.annotator = annotator;
    if (s.notes.length) seg.note = s.notes.join('; ');
    out.push(seg);
    cur = { seg, key };
  }
  return out;
}

function parseParts(text: string, where: { file: string; line: number; field: string }): PartName[] {
  if (!text || text === '*' || text.toLowerCase() === 'all') return [];
  const parts = text.split(/[;|,\s]+/).filter(Boolean);
  for (const p of parts) {
    if (!PART_NAMES.includes(p as PartName))
      throw new DecorumError(`"${p}" is not a body part (${PART_NAMES.join(', ')})`, where);
  }
  return parts as PartName[];
}

/** RFC 4180 rows with the line each starts on; quoted fields may hold commas, quotes and newlines. */
export function parseCsv(text: string, fileName: string): { cells: string[]; line: number }[] {
  const rows: { cells: string[]; line: number }[] = [];
  let cells: string[] = [];
  let field = '';
  let line = 1;
  let rowLine = 1;
  let i = text.charCodeAt(0) === 0xfeff ? 1 : 0;
  let quoted = false;
  for (; i < text.length; i++) {
    const c = text[i]!;
    if (quoted) {
      if (c === '"') {
        if (text[i + 1] === '"') {
          field += '"';
          i++;
        } else quoted = false;
      } else {
        if (c === '\n') line++;
        field += c;
      }
    } else if (c === '"' && field === '') quoted = true;
    else if (c === ',') {
      cells.push(field);
      field = '';
    } else if (c === '\n' || c === '\r') {
      if (c === '\r' && text[i + 1] === '\n') i++;
      cells.push(field);
      rows.push({ cells, line: rowLine });
      cells = [];
      field = '';
      rowLine = ++line;
    } else field += c;
  }
  if (quoted) throw new DecorumError('a quoted field is never closed', { file: fileName, line: rowLine });
  if (field !== '' || cells.length) {
    cells.push(field);
    rows.push({ cells, line: rowLine });
  }
  return rows;
}
