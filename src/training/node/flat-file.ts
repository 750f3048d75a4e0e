import { createHash } from 'node:crypto';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';

/** One flat little-endian float32 array on disk, as the Python side reads it (numpy.fromfile '<f4'). */
export interface FlatFileEntry {
  file: string;
  dtype: 'float32';
  shape: number[];
  sha256: string;
}

const LITTLE_ENDIAN = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

export function float32LE(values: Float32Array): Uint8Array {
  if (LITTLE_ENDIAN) return new Uint8Array(values.buffer, values.byteOffset, values.byteLength);
  const out = new Uint8Array(values.length * 4);
  const view = new DataView(out.buffer);
  values.forEach((v, i) => view.setFloat32(i * 4, v, true));
  return out;
}

export function sha256(bytes: Uint8Array): string {
  return createHash('sha256').update(bytes).digest('hex');
}

export function writeFlatFloat32(dir: string, file: string, values: Float32Array, shape: number[]): FlatFileEntry {
  const count = shape.reduce((a, b) => a * b, 1);
  if (count !== values.length)
    throw new Error(`${file}: shape ${shape.join('x')} does not hold ${values.length} values`);
  const bytes = float32LE(values);
  writeFileSync(join(dir, file), bytes);
  return { file, dtype: 'float32', shape, sha256: sha256(bytes) };
}
