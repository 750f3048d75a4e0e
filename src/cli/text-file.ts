import { readFile, writeFile } from 'node:fs/promises';
import { DecorumError } from '../core/index.js';

/** Why a file operation failed, short: the error code (ENOENT, EACCES...) or the message. */
export function ioReason(e: unknown): string {
  return (e as NodeJS.ErrnoException).code ?? (e as Error).message;
}

/** A whole text file; a failure is "cannot read the <what> (<reason>)" naming the file (exit 2). */
export async function readTextFile(path: string, what: string): Promise<string> {
  try {
    return await readFile(path, 'utf8');
  } catch (e) {
    throw new DecorumError(`cannot read the ${what} (${ioReason(e)})`, { file: path });
  }
}

/** Writes a whole text file; a failure is "cannot write the <what> (<reason>)" naming the file (exit 2). */
export async function writeTextFile(path: string, text: string, what: string): Promise<void> {
  try {
    await writeFile(path, text);
  } catch (e) {
    throw new DecorumError(`cannot write the ${what} (${ioReason(e)})`, { file: path });
  }
}
