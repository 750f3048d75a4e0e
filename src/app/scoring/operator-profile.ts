import { JOINT_COUNT } from '../../core/index.js';
import type { AppStore } from '../app-state.js';

/**
 * The operator's calibrated thresholds (the evaluation view's Calibrate), kept in the browser so that a
 * kiosk that reloads, or restarts in the morning, keeps them. Stored with the model thresholds they were
 * calibrated against: scores of a retrained model mean something else, so a profile for other models is
 * dropped rather than applied. A page opened from a replay link never takes it (the link's settings are
 * what its sender saw).
 */
const KEY = 'decorum.operator';

export interface OperatorProfile {
  /** The settings' per-joint thresholds. */
  thresholds: number[];
  /** The model's calibrated thresholds when it was made. */
  model: number[];
}

type Storage = Pick<globalThis.Storage, 'getItem' | 'setItem' | 'removeItem'>;

function storage(): Storage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null; // storage disabled: the calibration lasts for this page only
  }
}

const joints = (v: unknown): v is number[] =>
  Array.isArray(v) && v.length === JOINT_COUNT && v.every((x) => typeof x === 'number' && Number.isFinite(x) && x > 0);

/** The stored profile, or null when there is none or it is not one (a hand-edited or foreign value). */
export function readOperatorProfile(s: Storage | null = storage()): OperatorProfile | null {
  let raw: unknown;
  try {
    raw = JSON.parse(s?.getItem(KEY) ?? 'null');
  } catch {
    return null;
  }
  if (typeof raw !== 'object' || raw === null) return null;
  const { thresholds, model } = raw as Record<string, unknown>;
  return joints(thresholds) && joints(model) ? { thresholds: thresholds.slice(), model: model.slice() } : null;
}

/** Stores (or with null, forgets) the operator's thresholds. */
export function writeOperatorProfile(profile: OperatorProfile | null, s: Storage | null = storage()): void {
  try {
    if (profile) s?.setItem(KEY, JSON.stringify(profile));
    else s?.removeItem(KEY);
  } catch {
    // Full or disabled storage: the calibration still holds for this page.
  }
}

const sameModel = (a: readonly number[], b: ArrayLike<number>): boolean =>
  a.length === b.length && a.every((v, j) => Math.abs(v - b[j]!) <= 1e-6 * Math.max(1, Math.abs(v)));

/** Applies the stored profile once the models are known, unless the page was opened from a link. */
export function installOperatorProfile(store: AppStore, openedFromLink: boolean, s: Storage | null = storage()): void {
  if (openedFromLink) return;
  const off = store.on('models', ({ thresholds }) => {
    off();
    const p = readOperatorProfile(s);
    if (!p) return;
    if (!sameModel(p.model, thresholds)) {
      console.warn('decorum: the stored operator calibration is for other models; the model thresholds are used');
      writeOperatorProfile(null, s);
      return;
    }
    if (store.settings.thresholds === null) store.setSettings({ ...store.settings, thresholds: p.thresholds });
  });
}
