import { createWriteStream } from 'node:fs';
import { rename, rm } from 'node:fs/promises';
import { Readable } from 'node:stream';
import { pipeline } from 'node:stream/promises';
import { DecorumError } from '../../core/index.js';

/**
 * Writes text chunks to `path` through a temporary file renamed at the end, so a failure half-way never
 * leaves a truncated file where a good one was (or where the user expects one).
 */
export async function writeTextFile(path: string, chunks: Iterable<string>): Promise<void> {
  const tmp = `${path}.${process.pid}.tmp`;
  try {
    await pipeline(Readable.from(batches(chunks)), createWriteStream(tmp));
    await rename(tmp, path);
  } catch (e) {
    await rm(tmp, { force: true });
    if (e instanceof DecorumError) throw e;
    const why = (e as NodeJS.ErrnoException).code ?? (e as Error).message;
    throw new DecorumError(`cannot write the file (${why})`, { file: path });
  }
}

/** Many small chunks as ~1 MB strings, so the stream is not called per frame. */
function* batches(chunks: Iterable<string>): Generator<string> {
  let pending = '';
  for (const c of chunks) {
    pending += c;
    if (pending.length >= 1 << 20) {
      yield pending;
      pending = '';
    }
  }
  if (pending) yield pending;
}
