import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import type { ModelSource } from '../source.js';

/** Model files from a folder on disk (Node only: CLI, tests, training evaluation). */
export function fsModelSource(dir: string): ModelSource {
  return {
    name: dir,
    async bytes(file) {
      const b = await readFile(join(dir, file));
      return new Uint8Array(b.buffer, b.byteOffset, b.byteLength);
    },
  };
}

/** The committed models (models/ at the repository root). */
export const REPO_MODELS_DIR = new URL('../../../models/', import.meta.url).pathname;
