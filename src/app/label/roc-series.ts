import { EVAL_METHODS, type EvalMethod, type EvalSummary, type RocPoint } from '../../eval/index.js';
import { t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import type { EvalResults } from './eval-measures.js';
import { num } from './eval-text.js';

/**
 * The evaluation view's ROC chart without Chart.js (eval-view.ts draws it): each method's curve, thinned
 * for drawing, and where its operating threshold sits. Unit-tested in Node.
 */
export const MAX_CHART_POINTS = 600;

export interface RocSeries {
  method: EvalMethod;
  /** The curve as drawn (thinned); a point picked on it is one of the real points. */
  curve: RocPoint[];
  /** "Proposed (AUC 0.912)" */
  label: string;
  /** The operating threshold's (false positive rate, recall); null before there are results. */
  operating: { x: number; y: number } | null;
  operatingLabel: string;
}

/** One series per method, in EVAL_METHODS order. */
export function rocSeries(results: EvalResults): RocSeries[] {
  return EVAL_METHODS.map((m) => {
    const r = results[m];
    const name = t(`eval.${m}` as StringKey);
    return {
      method: m,
      curve: r ? thin(r.roc.points) : [],
      label: `${name} (AUC ${num(r?.summary.auc ?? null)})`,
      operating: r ? operatingPoint(r.summary) : null,
      operatingLabel: t('eval.operating', { method: name }),
    };
  });
}

/** Where a confusion matrix sits on the ROC plane; a rate with nothing to divide by is 0. */
export function operatingPoint(s: EvalSummary): { x: number; y: number } {
  return { x: ratio(s.fp, s.fp + s.tn), y: ratio(s.tp, s.tp + s.fn) };
}

function ratio(a: number, b: number): number {
  return b > 0 ? a / b : 0;
}

/**
 * Fewer points for drawing, once a curve has more than MAX_CHART_POINTS: a point is kept when it is at
 * least 1/MAX_CHART_POINTS (in fpr + tpr) from the last kept one, the first and last always. A curve runs
 * fpr + tpr from 0 to 2, so at most about 2 * MAX_CHART_POINTS remain, however long the recording.
 */
export function thin(points: RocPoint[]): RocPoint[] {
  if (points.length <= MAX_CHART_POINTS) return points;
  const out: RocPoint[] = [points[0]!];
  const step = 1 / MAX_CHART_POINTS;
  for (let i = 1; i < points.length - 1; i++) {
    const last = out[out.length - 1]!;
    const p = points[i]!;
    if (Math.abs(p.fpr - last.fpr) + Math.abs(p.tpr - last.tpr) >= step) out.push(p);
  }
  out.push(points[points.length - 1]!);
  return out;
}
