import type { Recording } from '../core/index.js';
import { writeAzureJson } from './azure-json-writer.js';
import { writeBvh } from './bvh-writer.js';
import { writeKinectReaderCsv } from './kinectreader-csv.js';

/**
 * Writers by output file extension. Each takes a Recording and yields text chunks, so whatever makes
 * a Recording (a reader, the pipeline's composed output) can be written to any of them.
 */
export const WRITERS: Record<string, { format: string; write: (rec: Recording) => Iterable<string> }> = {
  json: { format: 'Azure Kinect offline_processor JSON', write: (rec) => writeAzureJson(rec) },
  bvh: { format: 'BVH', write: (rec) => writeBvh(rec) },
  csv: { format: 'KinectReader CSV', write: (rec) => writeKinectReaderCsv(rec) },
};

/** The writer for a path's extension, or null. */
export function writerFor(path: string): (typeof WRITERS)[string] | null {
  const m = /\.([a-z0-9]+)$/i.exec(path);
  return (m && WRITERS[m[1]!.toLowerCase()]) || null;
}
