import { DecorumError } from '../../core/index.js';
import { type LabelFile, parseLabelFile } from '../../labels/index.js';

/**
 * The built-in samples, listed in public/samples/index.json (written by the generator, see src/synth).
 */
export interface SampleEntry {
  id: string;
  title: string;
  /** Path under samples/, e.g. "generated/receptionist-nose-scratch.json". */
  file: string;
  description?: string;
  /** The app opens this one when the URL names none. */
  default?: boolean;
  /** Localised titles, e.g. { ja: "..." }. */
  titles?: Record<string, string>;
  group?: string;
  /** The labels the sample ships with (a label file under samples/, e.g. the generator's truth). */
  labels?: string;
}

/** Largest shipped label file read (they are a few hundred bytes). */
const MAX_LABEL_BYTES = 4 * 1024 * 1024;

export function parseSampleIndex(text: string, file = 'samples/index.json'): SampleEntry[] {
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    throw new DecorumError(`not JSON (${(e as Error).message})`, { file });
  }
  const list = Array.isArray(raw) ? raw : (raw as { samples?: unknown })?.samples;
  if (!Array.isArray(list)) throw new DecorumError('expected a list of samples', { file, field: 'samples' });
  return list.map((s, i): SampleEntry => {
    const o = s as Record<string, unknown>;
    const field = (k: string): string => {
      const v = o[k];
      if (typeof v !== 'string' || !v)
        throw new DecorumError('expected a non-empty string', { file, field: `samples[${i}].${k}` });
      return v;
    };
    const inside = (k: string): string => {
      const v = field(k);
      if (v.includes('..') || /^[a-z]+:/i.test(v) || v.startsWith('/') || v.includes('\\')) {
        throw new DecorumError('must be a path inside samples/', { file, field: `samples[${i}].${k}` });
      }
      return v;
    };
    const entry: SampleEntry = { id: field('id'), title: field('title'), file: inside('file') };
    if (o.labels !== undefined) entry.labels = inside('labels');
    if (typeof o.description === 'string') entry.description = o.description;
    if (o.default === true) entry.default = true;
    if (typeof o.group === 'string') entry.group = o.group;
    if (o.titles && typeof o.titles === 'object') entry.titles = o.titles as Record<string, string>;
    return entry;
  });
}

export async function loadSampleIndex(baseUrl: string): Promise<SampleEntry[]> {
  const url = new URL('samples/index.json', baseUrl).href;
  const res = await fetch(url);
  if (!res.ok) throw new DecorumError(`HTTP ${res.status}`, { file: 'samples/index.json' });
  return parseSampleIndex(await res.text());
}

/**
 * The labels a sample ships with, checked against the recording they label; null when it ships none.
 * Throws DecorumError when the file is missing, damaged or made for another length.
 */
export async function loadSampleLabels(baseUrl: string, s: SampleEntry, frameCount: number): Promise<LabelFile | null> {
  if (!s.labels) return null;
  const name = `samples/${s.labels}`;
  const res = await fetch(new URL(name, baseUrl).href);
  if (!res.ok) throw new DecorumError(`HTTP ${res.status}`, { file: name });
  const text = await res.text();
  if (text.length > MAX_LABEL_BYTES) throw new DecorumError('too large for a label file', { file: name });
  const labels = parseLabelFile(text, name);
  if (labels.frameCount !== frameCount) {
    throw new DecorumError(`labels ${labels.frameCount} frames, the sample has ${frameCount}`, {
      file: name,
      field: 'frameCount',
    });
  }
  return labels;
}

export function sampleUrl(baseUrl: string, s: SampleEntry): string {
  return new URL(`samples/${s.file}`, baseUrl).href;
}
