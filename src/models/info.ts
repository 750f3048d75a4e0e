import type { ContactKind } from '../core/index.js';
import { contactHintsOf } from './card.js';
import type { Models } from './model-types.js';

/** What a worker tells the page about the models it loaded (the scoring worker and the live worker alike). */
export interface ModelInfo {
  /** Names of the library's segments, by index. */
  segmentNames: string[];
  /** The model card's calibrated per-joint thresholds. */
  thresholds: number[];
  /** Per joint, what its score says when a contact channel gives it (contactHintsOf); null: its rotation. */
  contactHints: (ContactKind | null)[];
  /** Workers the autoencoder runs on at once (1: the worker's own thread). */
  scoringThreads: number;
}

export function modelInfo(m: Models): ModelInfo {
  const segmentNames: string[] = [];
  for (const s of m.library.segments) segmentNames[s.index] = s.name;
  return {
    segmentNames,
    thresholds: Array.from(m.thresholds.joint),
    contactHints: contactHintsOf(m.card),
    scoringThreads: m.reliability.parallelism ?? 1,
  };
}
