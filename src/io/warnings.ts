import { DecorumError } from '../core/index.js';

export interface Problem {
  message: string;
  frame?: number;
  field?: string;
  line?: number;
}

/**
 * Collects a reader's warnings. A long file with a glitch every few seconds must not produce thousands
 * of lines, so only the first few bad frames are spelled out and the rest are counted. The first bad
 * frame is kept whole: if no frame turns out usable it becomes the error's "first problem".
 */
export class WarningLog {
  private readonly notes: string[] = [];
  private badShown = 0;
  badFrames = 0;
  first: Problem | null = null;

  constructor(
    readonly file: string,
    private readonly maxBadShown = 10,
  ) {}

  note(message: string): void {
    if (!this.notes.includes(message)) this.notes.push(message);
  }

  /** A frame (or one body in it) that could not be used: it becomes "no body". */
  badFrame(p: Problem): void {
    this.badFrames++;
    this.first ??= p;
    if (this.badShown++ < this.maxBadShown) this.notes.push(describe(p) + '; treated as no body');
  }

  list(): string[] {
    const out = [...this.notes];
    const hidden = this.badFrames - this.maxBadShown;
    if (hidden > 0) out.push(`${plural(hidden, 'more bad frame')} treated as no body`);
    return out;
  }

  /** The error for a file in which no frame has a usable body. */
  noBodyError(): DecorumError {
    const p = this.first;
    if (!p) return new DecorumError('no body in any frame', { file: this.file });
    return new DecorumError(`no body in any frame (first problem: ${p.message})`, {
      file: this.file,
      frame: p.frame,
      field: p.field,
      line: p.line,
    });
  }
}

function describe(p: Problem): string {
  const where: string[] = [];
  if (p.line !== undefined) where.push(`line ${p.line}`);
  if (p.frame !== undefined) where.push(`frame ${p.frame}`);
  if (p.field) where.push(`field "${p.field}"`);
  return (where.length ? where.join(', ') + ': ' : '') + p.message;
}

/** A value's kind for messages: `"abc"` (string), 12, null, an array, an object. */
export function kind(v: unknown): string {
  if (v === null) return 'null';
  if (v === undefined) return 'nothing';
  if (Array.isArray(v)) return `an array of ${v.length}`;
  if (typeof v === 'string') return `the string ${JSON.stringify(v.length > 20 ? v.slice(0, 20) + '...' : v)}`;
  if (typeof v === 'object') return 'an object';
  return String(v);
}

/** "1 frame", "3 frames". */
export const plural = (n: number, noun: string): string => `${n} ${noun}${n === 1 ? '' : 's'}`;
