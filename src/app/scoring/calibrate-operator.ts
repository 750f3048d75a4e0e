import { JOINT_COUNT, JOINT_NAMES } from '../../core/index.js';
import {
  calibrateThresholds,
  type CalibrationResult,
  effectiveThresholds,
  MIN_CALIBRATION_FRAMES,
} from '../../pipeline/index.js';
import type { AppStore } from '../app-state.js';
import { fmt, t } from '../i18n/i18n.js';
import { writeOperatorProfile } from './operator-profile.js';
import type { ScoreTrack } from '../../scoring/index.js';

/**
 * Calibration to an operator from a track the app already has (a scored take in the evaluation view, the
 * live view's last minute): the tracked frames in [from, to) that `exclude` does not mark, through
 * src/pipeline/operator-calibration.ts. A lift becomes the settings' thresholds (the thresholdScale stays
 * on top) and the browser's operator profile. Returns the sentence to show.
 */
export function calibrateOperator(
  store: AppStore,
  track: ScoreTrack,
  modelThresholds: ArrayLike<number>,
  range: { from: number; to: number },
  exclude: Uint8Array | null = null,
): { text: string; result: CalibrationResult | null } {
  const rows: Float32Array[] = [];
  for (let f = Math.max(0, range.from); f < Math.min(range.to, track.frameCount); f++) {
    if (track.present[f] && !exclude?.[f]) rows.push(track.scores.subarray(f * JOINT_COUNT, (f + 1) * JOINT_COUNT));
  }
  if (rows.length < MIN_CALIBRATION_FRAMES) {
    return {
      text: t('calibrate.short', { seconds: fmt(rows.length / 30, 1), min: fmt(MIN_CALIBRATION_FRAMES / 30, 0) }),
      result: null,
    };
  }
  const s = store.settings;
  const base = effectiveThresholds(s, modelThresholds);
  const r = calibrateThresholds(rows, base);
  const pct = (v: number): string => `${fmt(v * 100, 1)}%`;
  if (!r.raised.length)
    return { text: t('calibrate.none', { frames: String(r.frames), before: pct(r.before) }), result: r };
  const thresholds = r.thresholds.map((v) => v / s.thresholdScale);
  store.setSettings({ ...s, thresholds });
  // Kept in the browser, so a kiosk that reloads keeps this operator's thresholds.
  writeOperatorProfile({ thresholds, model: Array.from(modelThresholds) });
  const joints = r.raised.map((j) => `${JOINT_NAMES[j]} ×${fmt(r.thresholds[j]! / base[j]!, 2)}`).join(', ');
  return {
    text: t('calibrate.done', { frames: String(r.frames), before: pct(r.before), after: pct(r.after), joints }),
    result: r,
  };
}
