import { DecorumError } from '../core/index.js';

/**
 * Incremental JSON parser for documents shaped like `{ ..., "<key>": [item, item, ...], ... }` where the
 * array is huge and each item is small (Azure Kinect offline_processor files: ~230 MB, ~13 KB a frame).
 * Text arrives in chunks of any size, split anywhere; each item of the streamed array is built as a plain
 * value, handed to `onItem` and dropped, so memory stays at one item plus the other top-level keys.
 *
 * Numbers of up to 15 significant digits parse to exactly the double JSON.parse gives, longer ones to
 * within 2 ulp (see number()). Beyond JSON it accepts the literals NaN, Infinity and -Infinity (Python's
 * json writes them) so that a reader can report a non-finite number as a bad frame instead of failing
 * the whole file. nlohmann::json, which writes the Azure files, writes NaN as null.
 *
 * No streaming JSON package is in the dependency set; this one shape needs a few hundred lines, not a
 * library.
 */
export interface JsonStreamHandlers {
  /** Each element of the streamed array, in order. */
  onItem(value: unknown, index: number): void;
  /** Each other top-level key, once its value is complete. */
  onTopKey?(key: string, value: unknown): void;
}

enum S {
  Value,
  ArrayValueOrEnd,
  KeyOrEnd,
  Key,
  Colon,
  CommaOrEnd,
  Done,
}

interface Level {
  value: Record<string, unknown> | unknown[] | null;
  isArray: boolean;
  key: string;
  /** The streamed array: items go to onItem, value is null. */
  streamed: boolean;
}

/** 10^k for the fast number path (exact for k <= 22). */
const POW10 = Array.from({ length: 23 }, (_, k) => 10 ** k);

export class JsonItemStream {
  private buf = '';
  private pos = 0;
  private state = S.Value;
  private readonly stack: Level[] = [];
  private line = 1;
  private items = 0;
  private inStream = false;
  private sawStream = false;
  private started = false;

  constructor(
    private readonly streamKey: string,
    private readonly handlers: JsonStreamHandlers,
    private readonly file: string,
  ) {}

  /** Items handed out so far. */
  get itemCount(): number {
    return this.items;
  }

  /** Whether the document had the streamed key as an array. */
  get streamSeen(): boolean {
    return this.sawStream;
  }

  write(text: string): void {
    this.buf = this.pos < this.buf.length ? this.buf.slice(this.pos) + text : text;
    this.pos = 0;
    this.run(false);
  }

  end(): void {
    this.run(true);
    if (this.state !== S.Done) {
      const where = this.stack.length ? ` inside ${this.path()}` : '';
      throw this.error(this.started ? `truncated JSON: the input ended${where}` : 'empty JSON document');
    }
  }

  /** Where the parser is, e.g. frames[12].bodies[0].joint_positions[3]. */
  private path(): string {
    let p = '';
    for (const l of this.stack) {
      if (l.isArray) p += `[${l.streamed ? this.items : (l.value as unknown[]).length}]`;
      else if (l.key) p += (p ? '.' : '') + l.key;
    }
    return p || 'the top-level object';
  }

  private error(message: string): DecorumError {
    return new DecorumError(message, {
      file: this.file,
      line: this.line,
      frame: this.inStream ? this.items : undefined,
    });
  }

  private run(final: boolean): void {
    const s = this.buf;
    const n = s.length;
    let i = this.pos;
    for (;;) {
      let c = 0;
      while (i < n) {
        c = s.charCodeAt(i);
        if (c === 10) this.line++;
        else if (c !== 32 && c !== 9 && c !== 13) break;
        i++;
      }
      if (i >= n) break;
      this.started = true;
      const state = this.state;
      if (state === S.Value || state === S.ArrayValueOrEnd) {
        if (c === 93 /* ] */ && state === S.ArrayValueOrEnd) {
          i++;
          this.close();
          continue;
        }
        if (c === 123 /* { */) {
          this.open(false);
          i++;
          continue;
        }
        if (c === 91 /* [ */) {
          this.open(true);
          i++;
          continue;
        }
        if (this.stack.length === 0) throw this.error('not a JSON object: the document must start with "{"');
        let end: number;
        let value: unknown;
        if (c === 34 /* " */) {
          end = this.stringEnd(s, i);
          if (end < 0) break;
          value = this.stringValue(s, i, end);
          end++;
        } else if (c === 45 /* - */ || (c >= 48 && c <= 57)) {
          const r = this.number(s, i, final);
          if (r === null) break;
          [value, end] = r;
        } else {
          const r = this.literal(s, i, final);
          if (r === null) break;
          [value, end] = r;
        }
        i = end;
        this.add(value);
      } else if (state === S.KeyOrEnd || state === S.Key) {
        if (c === 125 /* } */ && state === S.KeyOrEnd) {
          i++;
          this.close();
          continue;
        }
        if (c !== 34) throw this.error(`expected a quoted key, found ${show(s, i)}`);
        const end = this.stringEnd(s, i);
        if (end < 0) break;
        this.stack[this.stack.length - 1]!.key = this.stringValue(s, i, end);
        i = end + 1;
        this.state = S.Colon;
      } else if (state === S.Colon) {
        if (c !== 58 /* : */) throw this.error(`expected ":", found ${show(s, i)}`);
        i++;
        this.state = S.Value;
      } else if (state === S.CommaOrEnd) {
        const top = this.stack[this.stack.length - 1]!;
        if (c === 44 /* , */) {
          i++;
          this.state = top.isArray ? S.Value : S.Key;
        } else if (c === (top.isArray ? 93 : 125)) {
          i++;
          this.close();
        } else {
          throw this.error(`expected "," or "${top.isArray ? ']' : '}'}", found ${show(s, i)}`);
        }
      } else {
        throw this.error(`unexpected ${show(s, i)} after the end of the document`);
      }
    }
    this.pos = i;
    if (final && i < n) throw this.error(`truncated JSON: the input ended inside a value (${show(s, i)})`);
  }

  private open(isArray: boolean): void {
    const parent = this.stack[this.stack.length - 1];
    if (!parent && isArray) throw this.error('not a JSON object: the document must start with "{"');
    const streamed = isArray && this.stack.length === 1 && parent!.key === this.streamKey;
    if (streamed) {
      this.inStream = true;
      this.sawStream = true;
    }
    const value = streamed ? null : isArray ? [] : {};
    this.stack.push({ value, isArray, key: '', streamed });
    this.state = isArray ? S.ArrayValueOrEnd : S.KeyOrEnd;
  }

  private close(): void {
    const level = this.stack.pop()!;
    if (level.streamed) {
      this.inStream = false;
      this.state = S.CommaOrEnd;
      return;
    }
    this.add(level.value);
  }

  private add(value: unknown): void {
    const parent = this.stack[this.stack.length - 1];
    if (!parent) {
      this.state = S.Done;
      return;
    }
    this.state = S.CommaOrEnd;
    if (parent.isArray) {
      if (parent.streamed) this.handlers.onItem(value, this.items++);
      else (parent.value as unknown[]).push(value);
      return;
    }
    const obj = parent.value as Record<string, unknown>;
    // A "__proto__" key must become an own property, as JSON.parse does, not the prototype.
    if (parent.key === '__proto__') {
      Object.defineProperty(obj, parent.key, { value, enumerable: true, writable: true, configurable: true });
    } else obj[parent.key] = value;
    if (this.stack.length === 1) this.handlers.onTopKey?.(parent.key, value);
  }

  /** Index of the closing quote, or -1 when the string runs past the buffer. */
  private stringEnd(s: string, i: number): number {
    const n = s.length;
    let j = i + 1;
    while (j < n) {
      const c = s.charCodeAt(j);
      if (c === 34) return j;
      if (c === 92) {
        j += 2;
        continue;
      }
      if (c < 32) throw this.error('control character inside a string (a string cannot span lines)');
      j++;
    }
    return -1;
  }

  private stringValue(s: string, i: number, end: number): string {
    const raw = s.slice(i + 1, end);
    if (raw.indexOf('\\') < 0) return raw;
    try {
      return JSON.parse(s.slice(i, end + 1)) as string;
    } catch {
      throw this.error(`bad escape in string ${JSON.stringify(raw.slice(0, 40))}`);
    }
  }

  /** [value, end] or null when the number may continue in the next chunk. */
  private number(s: string, i: number, final: boolean): [number, number] | null {
    const n = s.length;
    let j = i;
    const neg = s.charCodeAt(j) === 45;
    if (neg) j++;
    if (j < n && s.charCodeAt(j) === 73 /* I */) {
      const r = this.literal(s, j, final);
      return r && [-(r[0] as number), r[1]];
    }
    let mant = 0;
    let digits = 0;
    let frac = 0;
    let simple = true;
    let d = 0;
    while (j < n && (d = s.charCodeAt(j) - 48) >= 0 && d <= 9) {
      mant = mant * 10 + d;
      digits++;
      j++;
    }
    if (j < n && s.charCodeAt(j) === 46 /* . */) {
      j++;
      while (j < n && (d = s.charCodeAt(j) - 48) >= 0 && d <= 9) {
        mant = mant * 10 + d;
        digits++;
        frac++;
        j++;
      }
      if (frac === 0 && j < n) throw this.error(`bad number ${show(s, i)}`);
    }
    if (j < n && (s.charCodeAt(j) | 32) === 101 /* e */) {
      simple = false;
      j++;
      if (j < n && (s.charCodeAt(j) === 43 || s.charCodeAt(j) === 45)) j++;
      const e0 = j;
      while (j < n && (d = s.charCodeAt(j) - 48) >= 0 && d <= 9) j++;
      if (j === e0 && j < n) throw this.error(`bad number ${show(s, i)}`);
    }
    if (j >= n && !final) return null;
    if (digits === 0) throw this.error(`bad number ${show(s, i)}`);
    // Up to 15 digits mant < 2^53 and 10^frac is exact, so the division is correctly rounded: the same
    // double Number() gives. Longer mantissas (nlohmann prints float32 values with 17 digits) are
    // within 2 ulp of it (mant rounds once or twice on the way); parsing them through Number() would
    // cost a substring per number, a third of the reader's time on a real file.
    if (simple && frac <= 22 && digits <= (frac > 0 ? 24 : 15)) return [(neg ? -mant : mant) / POW10[frac]!, j];
    const v = Number(s.slice(i, j));
    if (Number.isNaN(v)) throw this.error(`bad number ${show(s, i)}`);
    return [v, j];
  }

  private literal(s: string, i: number, final: boolean): [unknown, number] | null {
    for (const [word, value] of LITERALS) {
      if (s.startsWith(word, i)) return [value, i + word.length];
      const avail = s.length - i;
      if (!final && avail < word.length && word.startsWith(s.slice(i))) return null;
    }
    throw this.error(`unexpected ${show(s, i)}`);
  }
}

const LITERALS: readonly (readonly [string, unknown])[] = [
  ['true', true],
  ['false', false],
  ['null', null],
  ['NaN', NaN],
  ['Infinity', Infinity],
];

function show(s: string, i: number): string {
  return JSON.stringify(s.slice(i, i + 12));
}
