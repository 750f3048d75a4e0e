/**
 * Calibrating the thresholds to an operator (what calibrate-operator.ts reports).
 * English and Japanese; src/app/i18n/strings.ts merges them into the app's one dictionary.
 */
export const scoringEn = {
  'calibrate.short':
    'Only {seconds} s of tracked motion (frames labelled inappropriate left out); calibration needs at least {min} s.',
  'calibrate.done': 'Calibrated on {frames} frames: {before} were flagged, {after} now. Raised: {joints}.',
  'calibrate.none': 'Calibrated on {frames} frames: {before} flagged, nothing needed raising.',
} as const;

/** Exactly the English keys: a missing or extra one does not compile. */
export const scoringJa: { readonly [K in keyof typeof scoringEn]: string } = {
  'calibrate.short':
    '追跡できた動きが {seconds} 秒しかありません（不適切とラベルされたフレームは除きます）。少なくとも {min} 秒必要です。',
  'calibrate.done':
    '{frames} フレームで調整しました: 検出は {before} から {after} になりました。上げた関節: {joints}。',
  'calibrate.none': '{frames} フレームで調整しました: 検出は {before} で、上げる必要はありませんでした。',
};
