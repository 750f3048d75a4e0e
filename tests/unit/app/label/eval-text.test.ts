import { describe, expect, it } from 'vitest';
import type { EvalSummary } from '../../../../src/eval/evaluate.js';
import type { LabelFile } from '../../../../src/labels/label-file.js';
import { agreementOf } from '../../../../src/app/label/eval-measures.js';
import {
  agreementLine,
  confusionRows,
  disagreementText,
  kappaRows,
  metricRows,
  num,
  statusLine,
  type StatusFacts,
} from '../../../../src/app/label/eval-text.js';
import { t } from '../../../../src/app/i18n/i18n.js';

const labels = (start: number, end: number): LabelFile => ({
  version: 1,
  frameCount: 100,
  fps: 30,
  segments: end > start ? [{ start, end, label: 'inappropriate' }] : [],
});

const summary: EvalSummary = {
  tp: 8,
  fn: 2,
  fp: 1,
  tn: 89,
  recall: 0.8,
  precision: 0.8888888,
  accuracy: 0.97,
  auc: null,
  threshold: 1.23456,
  frames: 100,
  skipped: 0,
};

describe('what the evaluation view says', () => {
  it('gives measures three decimals, and "n/a" where one is undefined', () => {
    expect(num(0.8888888)).toBe('0.889');
    expect(num(1)).toBe('1.000');
    expect(num(null)).toBe(t('eval.na'));
  });

  it('says first what is missing, then what the methods are measured against', () => {
    const ready: StatusFacts = {
      modelError: null,
      hasTrack: true,
      against: { labels: labels(10, 20), name: 'kim', shipped: false },
      annotator: 'kim',
      scoringDone: true,
    };
    expect(statusLine({ ...ready, modelError: 'HTTP 404' })).toBe(t('eval.noModels', { message: 'HTTP 404' }));
    expect(statusLine({ ...ready, hasTrack: false })).toBe(t('eval.noRecording'));
    expect(statusLine({ ...ready, against: null })).toBe(t('eval.noRecording'));
    expect(statusLine({ ...ready, scoringDone: false })).toBe(t('eval.waiting'));
    // Still scoring: waiting, even before a range is marked.
    expect(
      statusLine({ ...ready, scoringDone: false, against: { labels: labels(0, 0), name: 'kim', shipped: false } }),
    ).toBe(t('eval.waiting'));
    expect(statusLine({ ...ready, against: { labels: labels(0, 0), name: '', shipped: false } })).toBe(
      t('eval.needLabels', { name: t('label.unnamed') }),
    );
    expect(statusLine(ready)).toBe(t('eval.against', { name: 'kim', count: 10, total: 100 }));
    expect(statusLine({ ...ready, against: { labels: labels(0, 30), name: 'generator', shipped: true } })).toBe(
      t('eval.againstShipped', { name: 'generator', count: 30, total: 100 }),
    );
  });

  it("lists a method's measures, the threshold marked when it was picked", () => {
    expect(metricRows(summary, false)).toEqual([
      ['eval.recall', '0.800'],
      ['eval.precision', '0.889'],
      ['eval.accuracy', '0.970'],
      ['eval.auc', t('eval.na')],
      ['eval.threshold', '1.235'],
      ['eval.frames', '100'],
    ]);
    expect(metricRows(summary, true)[4]![0]).toBe('eval.thresholdPicked');
  });

  it('lays the confusion matrix out labelled x flagged', () => {
    expect(confusionRows(summary)).toEqual([
      {
        label: 'eval.inappropriate',
        cells: [
          ['tp', 8],
          ['fn', 2],
        ],
      },
      {
        label: 'eval.appropriate',
        cells: [
          ['fp', 1],
          ['tn', 89],
        ],
      },
    ]);
  });

  it("tells two annotators' agreement: all frames, then each part; where they differ", () => {
    const a = agreementOf(labels(10, 20), labels(15, 25))!;
    const rows = kappaRows(a);
    expect(rows.length).toBe(7);
    expect(rows[0]).toEqual([t('eval.allFrames'), num(a.all.kappa), num(a.all.po)]);
    expect(rows[1]![0]).toBe(t('part.head'));
    expect(agreementLine(a)).toBe(t('eval.disagreeCount', { count: 2, frames: 10 }));
    expect(agreementLine(agreementOf(labels(10, 20), labels(10, 20))!)).toBe(t('eval.agreeAll'));
    expect(disagreementText(a.ranges[1]!, 30, 'kim', 'lee')).toBe(
      `0:00.7–0:00.8 · ${t('eval.onlyBy', { name: 'lee' })}`,
    );
    expect(disagreementText(a.ranges[0]!, 30, 'kim', 'lee')).toMatch(/kim/);
  });
});
