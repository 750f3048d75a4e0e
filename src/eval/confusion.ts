/**
 * Frame-level detection metrics. "Positive" = inappropriate. Ratios whose denominator is zero are null
 * (not NaN) so they survive JSON and are shown as "n/a" rather than as a misleading 0.
 */
export interface Confusion {
  tp: number;
  fp: number;
  tn: number;
  fn: number;
}

export interface Metrics extends Confusion {
  /** tp / (tp + fn): share of inappropriate frames caught. */
  recall: number | null;
  /** tp / (tp + fp): share of flagged frames that were inappropriate. */
  precision: number | null;
  /** (tp + tn) / all. */
  accuracy: number | null;
  /** fp / (fp + tn): share of appropriate frames flagged. */
  falsePositiveRate: number | null;
  f1: number | null;
}

/** Counts predicted vs labelled frames; `include` (1 = counted) leaves out frames with no score. */
export function confusion(
  predicted: ArrayLike<number>,
  truth: ArrayLike<number>,
  include?: ArrayLike<number>,
): Confusion {
  if (predicted.length !== truth.length || (include && include.length !== truth.length)) {
    throw new Error(
      `confusion: ${predicted.length} predictions, ${truth.length} labels${include ? `, ${include.length} include flags` : ''}`,
    );
  }
  const c = { tp: 0, fp: 0, tn: 0, fn: 0 };
  for (let i = 0; i < truth.length; i++) {
    if (include && !include[i]) continue;
    const p = predicted[i] ? 1 : 0;
    const t = truth[i] ? 1 : 0;
    if (p && t) c.tp++;
    else if (p) c.fp++;
    else if (t) c.fn++;
    else c.tn++;
  }
  return c;
}

export function ratio(num: number, den: number): number | null {
  return den > 0 ? num / den : null;
}

export function metrics(c: Confusion): Metrics {
  const recall = ratio(c.tp, c.tp + c.fn);
  const precision = ratio(c.tp, c.tp + c.fp);
  return {
    ...c,
    recall,
    precision,
    accuracy: ratio(c.tp + c.tn, c.tp + c.fp + c.tn + c.fn),
    falsePositiveRate: ratio(c.fp, c.fp + c.tn),
    f1: ratio(2 * c.tp, 2 * c.tp + c.fp + c.fn),
  };
}
