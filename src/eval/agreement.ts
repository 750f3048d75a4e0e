import { PART_COUNT, PART_NAMES, type PartName } from '../core/index.js';

/** Agreement between two annotators' binary frame masks (1 = inappropriate). */
export interface Kappa {
  frames: number;
  /** table[a][b]: frames annotator A called a and annotator B called b. */
  table: [[number, number], [number, number]];
  /** Observed agreement. */
  po: number | null;
  /** Agreement expected by chance from each annotator's own rates. */
  pe: number | null;
  /**
   * Cohen's kappa = (po - pe) / (1 - pe). null when pe = 1 (both annotators used one and the same class
   * throughout: agreement is total but kappa is undefined).
   */
  kappa: number | null;
}

export function cohensKappa(a: ArrayLike<number>, b: ArrayLike<number>): Kappa {
  if (a.length !== b.length) throw new Error(`cohensKappa: masks of ${a.length} and ${b.length} frames`);
  const table: [[number, number], [number, number]] = [
    [0, 0],
    [0, 0],
  ];
  for (let i = 0; i < a.length; i++) table[a[i] ? 1 : 0][b[i] ? 1 : 0]++;
  const n = a.length;
  if (!n) return { frames: 0, table, po: null, pe: null, kappa: null };
  const po = (table[0][0] + table[1][1]) / n;
  const a1 = (table[1][0] + table[1][1]) / n;
  const b1 = (table[0][1] + table[1][1]) / n;
  const pe = a1 * b1 + (1 - a1) * (1 - b1);
  return { frames: n, table, po, pe, kappa: pe >= 1 ? null : (po - pe) / (1 - pe) };
}

/** Kappa for each body part, from two frameCount * 6 part masks (PART_NAMES order). */
export function partKappas(a: Uint8Array, b: Uint8Array): Record<PartName, Kappa> {
  if (a.length !== b.length || a.length % PART_COUNT)
    throw new Error(`partKappas: part masks of ${a.length} and ${b.length} values`);
  const n = a.length / PART_COUNT;
  const out = {} as Record<PartName, Kappa>;
  PART_NAMES.forEach((name, p) => {
    const pa = new Uint8Array(n);
    const pb = new Uint8Array(n);
    for (let f = 0; f < n; f++) {
      pa[f] = a[f * PART_COUNT + p]!;
      pb[f] = b[f * PART_COUNT + p]!;
    }
    out[name] = cohensKappa(pa, pb);
  });
  return out;
}

export interface Disagreement {
  start: number;
  /** Exclusive. */
  end: number;
  /** Which annotator marked these frames inappropriate. */
  marked: 'a' | 'b';
}

/** Runs of frames where exactly one annotator marked the frame, split where the marking side changes. */
export function disagreements(a: ArrayLike<number>, b: ArrayLike<number>): Disagreement[] {
  if (a.length !== b.length) throw new Error(`disagreements: masks of ${a.length} and ${b.length} frames`);
  const out: Disagreement[] = [];
  let cur: Disagreement | undefined;
  for (let i = 0; i < a.length; i++) {
    const ai = a[i] ? 1 : 0;
    const bi = b[i] ? 1 : 0;
    const marked = ai === bi ? undefined : ai ? 'a' : 'b';
    if (cur && cur.marked === marked && cur.end === i) cur.end = i + 1;
    else if (marked) out.push((cur = { start: i, end: i + 1, marked }));
    else cur = undefined;
  }
  return out;
}
