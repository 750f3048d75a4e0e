import { describe, expect, it } from 'vitest';
import type { EvalSummary } from '../../../../src/eval/evaluate.js';
import type { MethodEvaluation } from '../../../../src/eval/recording-eval.js';
import type { RocPoint } from '../../../../src/eval/roc.js';
import { MAX_CHART_POINTS, operatingPoint, rocSeries, thin } from '../../../../src/app/label/roc-series.js';
import { t } from '../../../../src/app/i18n/i18n.js';

const point = (fpr: number, tpr: number, threshold = 1): RocPoint => ({
  fpr,
  tpr,
  threshold,
  precision: null,
  tp: 0,
  fp: 0,
  tn: 0,
  fn: 0,
});

/** A staircase ROC of n points from (0,0) to (1,1). */
function curve(n: number): RocPoint[] {
  return Array.from({ length: n }, (_, i) => point(i / (n - 1), Math.min(1, (2 * i) / (n - 1)), n - i));
}

describe("the ROC chart's series", () => {
  it('draws a short curve as it is', () => {
    const c = curve(MAX_CHART_POINTS);
    expect(thin(c)).toBe(c);
  });

  it('thins a long curve: first and last kept, every kept point at least 1/MAX_CHART_POINTS from the one before', () => {
    const c = curve(20_000);
    const out = thin(c);
    expect(out[0]).toBe(c[0]);
    expect(out.at(-1)).toBe(c.at(-1));
    expect(out.length).toBeLessThanOrEqual(2 * MAX_CHART_POINTS + 2);
    expect(out.length).toBeGreaterThan(MAX_CHART_POINTS / 2);
    for (let i = 1; i < out.length - 1; i++) {
      expect(Math.abs(out[i]!.fpr - out[i - 1]!.fpr) + Math.abs(out[i]!.tpr - out[i - 1]!.tpr)).toBeGreaterThanOrEqual(
        1 / MAX_CHART_POINTS,
      );
    }
    expect(out.every((p) => c.includes(p))).toBe(true); // real points: a pick on them is a real threshold
  });

  it('puts the operating point at (false positive rate, recall), 0 where a class is missing', () => {
    const s = { tp: 3, fn: 1, fp: 1, tn: 4 } as EvalSummary;
    expect(operatingPoint(s)).toEqual({ x: 0.2, y: 0.75 });
    expect(operatingPoint({ tp: 0, fn: 0, fp: 0, tn: 0 } as EvalSummary)).toEqual({ x: 0, y: 0 });
  });

  it('gives one series per method, proposed first, labelled with its AUC', () => {
    const proposed = {
      summary: { tp: 1, fn: 1, fp: 0, tn: 2, auc: 0.75 } as EvalSummary,
      roc: { points: curve(5) },
    } as MethodEvaluation;
    const series = rocSeries({ proposed });
    expect(series.map((s) => s.method)).toEqual(['proposed', 'baseline']);
    expect(series[0]!.label).toBe(`${t('eval.proposed')} (AUC 0.750)`);
    expect(series[0]!.curve.length).toBe(5);
    expect(series[0]!.operating).toEqual({ x: 0, y: 0.5 });
    expect(series[0]!.operatingLabel).toBe(t('eval.operating', { method: t('eval.proposed') }));
    expect(series[1]).toMatchObject({
      curve: [],
      operating: null,
      label: `${t('eval.baseline')} (AUC ${t('eval.na')})`,
    });
  });
});
