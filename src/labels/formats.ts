import { DecorumError } from '../core/index.js';
import { csvToLabels, labelsToCsv } from './csv.js';
import { eafToLabels, labelsToEaf, type EafExportOptions } from './eaf.js';
import { parseLabelFile, serializeLabelFile, type LabelFile } from './label-file.js';

/**
 * Label files in any of the three formats, read against the recording they label: the frame count must
 * match (labels made for another recording are refused rather than silently cut or padded).
 */
export type LabelFormat = 'json' | 'csv' | 'eaf';
export const LABEL_FORMATS: readonly LabelFormat[] = ['json', 'csv', 'eaf'];

/** By extension, else by the first character (`{` JSON, `<` XML, anything else CSV). */
export function detectLabelFormat(fileName: string, text: string): LabelFormat {
  const ext = /\.([a-z]+)$/i.exec(fileName)?.[1]?.toLowerCase();
  if (ext === 'json') return 'json';
  if (ext === 'csv' || ext === 'tsv' || ext === 'txt') return 'csv';
  if (ext === 'eaf' || ext === 'xml') return 'eaf';
  const first = text.replace(/^\ufeff/, '').trimStart()[0];
  return first === '{' ? 'json' : first === '<' ? 'eaf' : 'csv';
}

export interface ReadLabels {
  labels: LabelFile;
  format: LabelFormat;
  warnings: string[];
}

export function readLabels(text: string, fileName: string, recording: { frameCount: number; fps: number }): ReadLabels {
  const format = detectLabelFormat(fileName, text);
  if (format === 'json') {
    const labels = parseLabelFile(text, fileName);
    if (labels.frameCount !== recording.frameCount) {
      throw new DecorumError(
        `the labels are for ${labels.frameCount} frames but the recording has ${recording.frameCount}`,
        { file: fileName, field: 'frameCount' },
      );
    }
    return { labels, format, warnings: [] };
  }
  if (format === 'csv') {
    return {
      labels: csvToLabels(text, fileName, { frameCount: recording.frameCount, fps: recording.fps }),
      format,
      warnings: [],
    };
  }
  // ELAN times are milliseconds: the recording's own fps turns them into its frames.
  const r = eafToLabels(text, fileName, { frameCount: recording.frameCount, fps: recording.fps });
  return { labels: r.labels, format, warnings: r.warnings };
}

export function writeLabels(labels: LabelFile, format: LabelFormat, eaf: EafExportOptions = {}): string {
  return format === 'json'
    ? serializeLabelFile(labels)
    : format === 'csv'
      ? labelsToCsv(labels)
      : labelsToEaf(labels, eaf);
}

export const LABEL_MIME: Record<LabelFormat, string> = {
  json: 'application/json',
  csv: 'text/csv',
  eaf: 'application/xml',
};
