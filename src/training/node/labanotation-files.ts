import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Recording } from '../../core/index.js';
import { readKinectReaderCsvText } from '../../io/index.js';

/** The real Kinect v2 recordings on disk (public/samples/labanotation, MIT; split in ../labanotation.ts). */
export const LABANOTATION_DIR = new URL('../../../public/samples/labanotation/', import.meta.url).pathname;

export function readLabanotation(file: string, dir = LABANOTATION_DIR): Recording {
  return readKinectReaderCsvText(readFileSync(join(dir, file), 'utf8'), file);
}
