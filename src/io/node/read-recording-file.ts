import { createReadStream } from 'node:fs';
import { stat } from 'node:fs/promises';
import { DecorumError, type Recording } from '../../core/index.js';
import type { ReadOptions } from '../read-recording.js';
import { readRecording } from '../read-recording.js';

/** Reads a recording file from disk, streamed in 1 MB chunks (never the whole file in memory). */
export async function readRecordingFile(path: string, options?: ReadOptions): Promise<Recording> {
  try {
    const s = await stat(path);
    if (s.isDirectory()) throw new DecorumError('is a directory, not a recording file', { file: path });
  } catch (e) {
    if (e instanceof DecorumError) throw e;
    throw new DecorumError(`cannot read the file (${(e as NodeJS.ErrnoException).code ?? (e as Error).message})`, {
      file: path,
    });
  }
  const stream = createReadStream(path, { highWaterMark: 1 << 20 });
  try {
    return await readRecording({ name: path, data: stream }, options);
  } finally {
    stream.destroy();
  }
}
