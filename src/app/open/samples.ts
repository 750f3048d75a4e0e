import { DecorumError } from '../../core/errors.js';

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
}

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
      if (typeof v !== 'string' || !v) throw new DecorumError('expected a non-empty string', { file, field: `samples[${i}].${k}` });
      return v;
    };
    const file_ = field('file');
    if (file_.includes('..') || /^[a-z]+:/i.test(file_) || file_.startsWith('/')) {
      throw new DecorumError('must be a path inside samples/', { file, field: `samples[${i}].file` });
    }
    const entry: SampleEntry = { id: field('id'), title: field('title'), file: file_ };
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

export function sampleUrl(baseUrl: string, s: SampleEntry): string {
  return new URL(`samples/${s.file}`, baseUrl).href;
}
