import { PART_COUNT, PART_NAMES } from '../../core/index.js';
import { t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';

/**
 * The panel's word on untracked parts (ScoreTrack.untrackedAt: parts none of whose scores rests on a
 * measured joint, so the autoencoder never flags them). They are neither replaced nor inappropriate:
 * the line says only that nothing measured them: the sensor guessed them (Kinect's inferred joints, a
 * placed hand tip), or Decorum filled them in across a short loss of tracking (the gap bridge). Pure, so
 * it is tested without a DOM.
 */
export type Translate = (key: StringKey, params?: Record<string, string | number>) => string;

/** Part indices whose bit is set (6 bits, 1 = untracked); none for null. */
export function untrackedParts(bits: ArrayLike<number> | null | undefined): number[] {
  const out: number[] = [];
  if (!bits) return out;
  for (let p = 0; p < PART_COUNT; p++) if (bits[p]) out.push(p);
  return out;
}

/**
 * "Not tracked (not measured: ...): Left leg, Right arm", or '' when every part is
 * tracked. The parts are in the body's order (PART_NAMES), joined as the language joins a list.
 */
export function untrackedLine(bits: ArrayLike<number> | null | undefined, tr: Translate = t): string {
  const parts = untrackedParts(bits);
  if (!parts.length) return '';
  const names = parts.map((p) => tr(`part.${PART_NAMES[p]!}`)).join(tr('panel.untracked.sep'));
  return tr('panel.untracked', { parts: names });
}
