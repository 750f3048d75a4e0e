/**
 * Every reader takes text in chunks, whatever the caller holds: a string, bytes, a browser File's
 * ReadableStream or a Node stream (AsyncIterable). Big inputs are cut into slices so that no reader ever
 * needs the whole document as one string (an Azure Kinect JSON of 10 minutes is ~230 MB).
 */
export type RecordingData = Uint8Array | string | ReadableStream<Uint8Array> | AsyncIterable<Uint8Array>;

/** Slice size for strings and byte arrays given whole. */
const SLICE = 1 << 20;

export async function* textChunks(data: RecordingData): AsyncGenerator<string> {
  if (typeof data === 'string') {
    const s = data.charCodeAt(0) === 0xfeff ? data.slice(1) : data;
    for (let i = 0; i < s.length; i += SLICE) yield s.slice(i, i + SLICE);
    return;
  }
  // TextDecoder in stream mode keeps a UTF-8 sequence that straddles two chunks intact and drops a BOM.
  const decoder = new TextDecoder('utf-8');
  if (data instanceof Uint8Array) {
    for (let i = 0; i < data.length; i += SLICE) {
      const text = decoder.decode(data.subarray(i, i + SLICE), { stream: true });
      if (text) yield text;
    }
  } else if (isReadableStream(data)) {
    // getReader rather than for-await: not every browser makes ReadableStream async-iterable.
    const reader = data.getReader();
    try {
      for (;;) {
        const { done, value } = await reader.read();
        if (done) break;
        const text = decoder.decode(value, { stream: true });
        if (text) yield text;
      }
    } finally {
      reader.releaseLock();
    }
  } else {
    for await (const chunk of data) {
      const text = decoder.decode(chunk, { stream: true });
      if (text) yield text;
    }
  }
  const rest = decoder.decode();
  if (rest) yield rest;
}

function isReadableStream(d: unknown): d is ReadableStream<Uint8Array> {
  return typeof (d as ReadableStream).getReader === 'function';
}

/** Reads chunks until at least `min` characters (or the end) are there, for format detection. */
export async function peek(
  chunks: AsyncIterator<string>,
  min: number,
): Promise<{ head: string; rest: AsyncIterable<string> }> {
  const taken: string[] = [];
  let length = 0;
  let done = false;
  while (length < min) {
    const r = await chunks.next();
    if (r.done) {
      done = true;
      break;
    }
    taken.push(r.value);
    length += r.value.length;
  }
  const head = taken.join('');
  async function* rest(): AsyncGenerator<string> {
    try {
      if (head) yield head;
      if (done) return;
      for (;;) {
        const r = await chunks.next();
        if (r.done) return;
        yield r.value;
      }
    } finally {
      // A reader that stops early (bad file) must release the source: a browser stream's lock, a file.
      await chunks.return?.();
    }
  }
  return { head, rest: rest() };
}

/**
 * Splits pushed text into lines (LF or CRLF), calling onLine with the 1-based line number. The last
 * line needs no newline.
 */
export class LineSplitter {
  private carry = '';
  private lineNo = 0;
  constructor(private readonly onLine: (line: string, lineNo: number) => void) {}

  write(text: string): void {
    let s = this.carry ? this.carry + text : text;
    let start = 0;
    for (;;) {
      const nl = s.indexOf('\n', start);
      if (nl < 0) break;
      const end = nl > start && s.charCodeAt(nl - 1) === 13 ? nl - 1 : nl;
      this.onLine(s.slice(start, end), ++this.lineNo);
      start = nl + 1;
    }
    this.carry = start < s.length ? s.slice(start) : '';
    s = '';
  }

  end(): void {
    if (this.carry) {
      const c = this.carry.endsWith('\r') ? this.carry.slice(0, -1) : this.carry;
      this.carry = '';
      this.onLine(c, ++this.lineNo);
    }
  }

  get lines(): number {
    return this.lineNo;
  }
}

/** The reader interface every format implements: push text, then end() gives the Recording. */
export interface TextSink<T> {
  write(text: string): void;
  end(): T;
}

/** Feeds an async text stream through a sink. */
export async function drain<T>(chunks: AsyncIterable<string>, sink: TextSink<T>): Promise<T> {
  for await (const c of chunks) sink.write(c);
  return sink.end();
}
