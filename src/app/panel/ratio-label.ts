import { fmtRatio, t } from '../i18n/i18n.js';

/**
 * Past this many times its threshold a score says nothing more: only a contact channel gets there, its
 * threshold at the calibration's floor (the legs contact read "532,020× threshold" while the legs crossed).
 */
export const FAR_RATIO = 1000;

/** "12.2× threshold", or "over 1,000× threshold" past FAR_RATIO (the raw numbers go in a tooltip). */
export function ratioLabel(ratio: number): string {
  return ratio >= FAR_RATIO
    ? t('panel.flags.ratioFar', { ratio: fmtRatio(FAR_RATIO) })
    : t('panel.flags.ratio', { ratio: fmtRatio(ratio) });
}
