import { mkdir, writeFile } from 'node:fs/promises';
import { dirname, join } from 'node:path';
import { sampleFiles } from '../samples.js';

/** Writes the built-in samples under `root` (default public/samples); returns the paths written. */
export async function writeSamples(root = 'public/samples'): Promise<string[]> {
  const out: string[] = [];
  for (const f of sampleFiles()) {
    const p = join(root, f.path);
    await mkdir(dirname(p), { recursive: true });
    await writeFile(p, f.text);
    out.push(p);
  }
  return out;
}
