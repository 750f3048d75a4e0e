import { ratio, type Confusion } from './confusion.js';

/**
 * ROC curve over every distinct score: a frame is flagged when score >= threshold. Tied scores form one
 * step (a diagonal segment), so the trapezoid AUC equals the Mann-Whitney statistic with ties counted half.
 */
export interface RocPoint extends Confusion {
  /** Flag when score >= threshold. The first point's is +Infinity (nothing flagged). */
  threshold: number;
  /** Recall. 0 when there are no positives. */
  tpr: number;
  /** 0 when there are no negatives. */
  fpr: number;
  precision: number | null;
}

export interface Roc {
  /** From (0,0) at threshold +Infinity to (1,1) at the lowest score, thresholds descending. */
  points: RocPoint[];
  positives: number;
  negatives: number;
  /** Trapezoid area; null unless both classes are present. */
  auc: number | null;
}

/** Scores that are NaN (frames the method could not score) are left out. */
export function rocCurve(scores: ArrayLike<number>, truth: ArrayLike<number>): Roc {
  if (scores.length !== truth.length) throw new Error(`rocCurve: ${scores.length} scores but ${truth.length} labels`);
  const idx: number[] = [];
  for (let i = 0; i < scores.length; i++) if (!Number.isNaN(scores[i]!)) idx.push(i);
  idx.sort((a, b) => scores[b]! - scores[a]!);
  let positives = 0;
  for (const i of idx) if (truth[i]) positives++;
  const negatives = idx.length - positives;
  const point = (threshold: number, tp: number, fp: number): RocPoint => ({
    threshold,
    tp,
    fp,
    fn: positives - tp,
    tn: negatives - fp,
    tpr: positives ? tp / positives : 0,
    fpr: negatives ? fp / negatives : 0,
    precision: ratio(tp, tp + fp),
  });
  const points = [point(Infinity, 0, 0)];
  let tp = 0;
  let fp = 0;
  for (let k = 0; k < idx.length; ) {
    const s = scores[idx[k]!]!;
    for (; k < idx.length && scores[idx[k]!] === s; k++) {
      if (truth[idx[k]!]) tp++;
      else fp++;
    }
    points.push(point(s, tp, fp));
  }
  return { points, positives, negatives, auc: positives && negatives ? trapezoidAuc(points) : null };
}

export function trapezoidAuc(points: readonly { tpr: number; fpr: number }[]): number {
  let area = 0;
  for (let k = 1; k < points.length; k++) {
    const a = points[k - 1]!;
    const b = points[k]!;
    area += ((b.fpr - a.fpr) * (a.tpr + b.tpr)) / 2;
  }
  return area;
}

/**
 * AUC as the Mann-Whitney U statistic: P(score of an inappropriate frame > score of an appropriate one),
 * ties counting half. Computed from mid-ranks, independently of the curve, as a check on it.
 */
export function mannWhitneyAuc(scores: ArrayLike<number>, truth: ArrayLike<number>): number | null {
  const idx: number[] = [];
  for (let i = 0; i < scores.length; i++) if (!Number.isNaN(scores[i]!)) idx.push(i);
  idx.sort((a, b) => scores[a]! - scores[b]!);
  let rankSum = 0;
  let positives = 0;
  for (let k = 0; k < idx.length; ) {
    let e = k;
    while (e < idx.length && scores[idx[e]!] === scores[idx[k]!]) e++;
    const midRank = (k + 1 + e) / 2; // ranks k+1 .. e share their mean
    for (let m = k; m < e; m++) {
      if (truth[idx[m]!]) {
        rankSum += midRank;
        positives++;
      }
    }
    k = e;
  }
  const negatives = idx.length - positives;
  if (!positives || !negatives) return null;
  return (rankSum - (positives * (positives + 1)) / 2) / (positives * negatives);
}

export type ThresholdTarget = { recall: number } | { precision: number } | { youden: true };

/**
 * Picks an operating point on the curve:
 * - { recall: r }: the highest threshold whose recall reaches r (fewest false alarms for that recall);
 * - { precision: p }: the most recall with precision still >= p (the highest such threshold on a tie);
 * - { youden: true }: the threshold maximising Youden's J = tpr - fpr (the highest one on a tie).
 * Returns null when no point meets the target. The first point (+Infinity) is never picked.
 */
export function pickThreshold(roc: Roc, target: ThresholdTarget): RocPoint | null {
  const pts = roc.points.slice(1);
  if ('recall' in target) return pts.find((p) => p.tp > 0 && p.tpr >= target.recall) ?? null;
  if ('precision' in target) {
    let best: RocPoint | null = null;
    for (const p of pts)
      if (p.precision !== null && p.precision >= target.precision && (!best || p.tpr > best.tpr)) best = p;
    return best;
  }
  let best: RocPoint | null = null;
  for (const p of pts) if (!best || p.tpr - p.fpr > best.tpr - best.fpr) best = p;
  return best;
}

/** The curve as CSV (threshold,fpr,tpr,precision,tp,fp,tn,fn), for `eval --roc`. */
export function rocToCsv(roc: Roc): string {
  const rows = roc.points.map((p) =>
    [
      p.threshold === Infinity ? 'inf' : String(p.threshold),
      p.fpr,
      p.tpr,
      p.precision ?? '',
      p.tp,
      p.fp,
      p.tn,
      p.fn,
    ].join(','),
  );
  return ['threshold,fpr,tpr,precision,tp,fp,tn,fn', ...rows].join('\n') + '\n';
}
