import { DecorumError, type Recording } from '../core/index.js';
import { AzureJsonReader } from './azure-json.js';
import type { BvhReadOptions } from './bvh.js';
import { BvhReader } from './bvh.js';
import type { FormatId } from './detect-format.js';
import { describeUnknown, detectFormat, DETECT_CHARS } from './detect-format.js';
import { KinectReaderCsvReader } from './kinectreader-csv.js';
import { NtuSkeletonReader } from './ntu-skeleton.js';
import type { RecordingData, TextSink } from './text-input.js';
import { drain, peek, textChunks } from './text-input.js';

export interface RecordingInput {
  /** File name or URL, for messages and RecordingInfo.source (not used to guess the format). */
  name: string;
  data: RecordingData;
}

export interface ReadOptions {
  bvh?: BvhReadOptions;
}

/**
 * The one way in for every recording, in the browser and in Node: detects the format from the content,
 * streams it through that format's reader and returns the canonical 30 fps Recording.
 * Throws DecorumError (file, line, frame, field) for unknown formats and whole-file problems; a few bad
 * frames only become warnings in info.warnings.
 */
export async function readRecording(input: RecordingInput, options: ReadOptions = {}): Promise<Recording> {
  const chunks = textChunks(input.data)[Symbol.asyncIterator]();
  const { head, rest } = await peek(chunks, DETECT_CHARS);
  const format = detectFormat(head);
  if (!format) {
    await chunks.return?.(undefined); // releases a browser stream's lock, closes a generator
    throw new DecorumError(describeUnknown(head), { file: input.name });
  }
  return drain(rest, createReader(format, input.name, options));
}

export function createReader(format: FormatId, file: string, options: ReadOptions = {}): TextSink<Recording> {
  switch (format) {
    case 'azure-json':
      return new AzureJsonReader(file);
    case 'kinectreader-csv':
      return new KinectReaderCsvReader(file);
    case 'ntu-skeleton':
      return new NtuSkeletonReader(file);
    case 'bvh':
      return new BvhReader(file, options.bvh);
  }
}
