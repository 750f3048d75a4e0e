import { PART_COUNT } from '../core/skeleton/joints.js';
import type { Recording } from '../core/recording/recording.js';
import type { FeatureRows } from './recording-features.js';
import { recordingFeatures } from './recording-features.js';
import type { Split } from './labanotation.js';
import { LABANOTATION_SPLIT, readLabanotation } from './labanotation.js';

/**
 * What the models learn from, with fixed seeds. Splits never share a seed, a body or a real recording.
 */
export const SPLITS: readonly Split[] = ['train', 'validation', 'test'];

export interface DatasetItem {
  name: string;
  split: Split;
  source: 'synth' | 'labanotation';
  scenario: string;
  /** True when the scenario contains no inappropriate behaviour at all. */
  appropriate: boolean;
  seed?: number;
  seconds?: number;
  file?: string;
}

export interface LoadedItem {
  recording: Recording;
  rows: FeatureRows;
  /** frames * 6, 1 where the part is labelled inappropriate. */
  parts: Uint8Array;
}

export function planDataset(_quick: boolean): DatasetItem[] {
  const items: DatasetItem[] = [];
  for (const [file, split] of Object.entries(LABANOTATION_SPLIT)) {
    items.push({ name: `labanotation/${file}`, split, source: 'labanotation', scenario: 'labanotation', appropriate: true, file });
  }
  return items;
}

export function loadItem(item: DatasetItem): LoadedItem {
  const recording = readLabanotation(item.file!);
  const rows = recordingFeatures(recording);
  return { recording, rows, parts: new Uint8Array(rows.frames * PART_COUNT) };
}
