import { PART_NAMES } from '../../core/index.js';
import type { Disagreement, EvalSummary } from '../../eval/index.js';
import { frameMask, type LabelFile } from '../../labels/index.js';
import { fmt, fmtRange, t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import type { Agreement } from './eval-measures.js';

/**
 * What the evaluation view says, without its DOM (eval-view.ts builds that): the status line, the rows
 * of its tables and the numbers in them, translated. Unit-tested in Node.
 */

/** A measure for people: three decimals, or "n/a" where it is undefined (no positives, kappa with one class). */
export function num(v: number | null): string {
  return v === null ? t('eval.na') : fmt(v, 3);
}

export interface StatusFacts {
  /** Why the model card could not be read, if it could not. */
  modelError: string | null;
  hasTrack: boolean;
  /** The labels evaluated against (label mode's evalLabels()). */
  against: { labels: LabelFile; name: string; shipped: boolean } | null;
  /** Your annotator name, said when there are no labels yet. */
  annotator: string;
  scoringDone: boolean;
}

/** The line over the results: what is missing, or what the methods are measured against. */
export function statusLine(f: StatusFacts): string {
  const labels = f.against?.labels ?? null;
  const positives = labels ? frameMask(labels).reduce((a, b) => a + b, 0) : 0;
  const name = (f.against ? f.against.name : f.annotator) || t('label.unnamed');
  if (f.modelError) return t('eval.noModels', { message: f.modelError });
  if (!f.hasTrack || !labels) return t('eval.noRecording');
  if (!f.scoringDone) return t('eval.waiting');
  if (!positives) return t('eval.needLabels', { name });
  return t(f.against?.shipped ? 'eval.againstShipped' : 'eval.against', {
    name,
    count: positives,
    total: labels.frameCount,
  });
}

/** A method's measures table: the measure's name (a key) and its value. */
export function metricRows(s: EvalSummary, picked: boolean): [StringKey, string][] {
  return [
    ['eval.recall', num(s.recall)],
    ['eval.precision', num(s.precision)],
    ['eval.accuracy', num(s.accuracy)],
    ['eval.auc', num(s.auc)],
    [picked ? 'eval.thresholdPicked' : 'eval.threshold', fmt(s.threshold, 3)],
    ['eval.frames', String(s.frames)],
  ];
}

/** The confusion matrix's rows: labelled inappropriate, then appropriate; cells flagged, then not (class, count). */
export function confusionRows(s: EvalSummary): { label: StringKey; cells: [string, number][] }[] {
  return [
    {
      label: 'eval.inappropriate',
      cells: [
        ['tp', s.tp],
        ['fn', s.fn],
      ],
    },
    {
      label: 'eval.appropriate',
      cells: [
        ['fp', s.fp],
        ['tn', s.tn],
      ],
    },
  ];
}

/** The agreement table: all frames, then each part; kappa and observed agreement. */
export function kappaRows(a: Agreement): [string, string, string][] {
  return [
    [t('eval.allFrames'), num(a.all.kappa), num(a.all.po)],
    ...PART_NAMES.map((p): [string, string, string] => [
      t(`part.${p}` as StringKey),
      num(a.parts[p].kappa),
      num(a.parts[p].po),
    ]),
  ];
}

/** Under the table: how many ranges (and frames) the two disagree on, or that they agree throughout. */
export function agreementLine(a: Agreement): string {
  return a.ranges.length ? t('eval.disagreeCount', { count: a.ranges.length, frames: a.frames }) : t('eval.agreeAll');
}

/** One disagreement: "0:12.0–0:13.5 · only kim" (`me` marked side 'a'). */
export function disagreementText(r: Disagreement, fps: number, me: string, them: string): string {
  return `${fmtRange(r.start, r.end, fps)} · ${t('eval.onlyBy', { name: r.marked === 'a' ? me : them })}`;
}
