// The timeline's output lane: per pixel column, the highest output score (src/eval/output-quality's
// frameScore: 1 at a goal's limit, 2 for a broken yes/no goal) of the frames under it, on the same colour
// scale as the input's scores against their thresholds, so "past 1" reads the same in both (a goal met
// at its limit, though, is not past it: outputLaneRatio).

/**
 * How far past 1 an output score may sit and still be at its goal's limit: a blend held to the operator's
 * own speed limit scores its seam at 1 to within float rounding (1.000005 on the built-in crossing sample,
 * 76 of its frames), and "never above the operator's own 99th percentile" is met there.
 */
export const AT_LIMIT = 1.0005;
/** The last ratio the shared colour scale shows before its red step (colour.ts: amber at 0.999). */
const BELOW_THRESHOLD = 0.999;

/**
 * The ratio the lane colours a frame's output score with: a goal met at its limit (a score up to
 * AT_LIMIT) shows amber, "at the limit", never the red of "past the threshold", which the input's
 * scores take at exactly 1 (a joint at its threshold is flagged).
 */
export const outputLaneRatio = (score: number): number =>
  score <= AT_LIMIT ? Math.min(score, BELOW_THRESHOLD) : score;

/**
 * Per column (cols across the visible window [start, start + span) of n frames), the largest score of the
 * frames it covers; -1 where it covers no frame. Zoomed in, one frame spans several columns.
 */
export function outputLaneColumns(
  score: ArrayLike<number>,
  start: number,
  span: number,
  cols: number,
  n: number,
): Float32Array {
  const out = new Float32Array(cols).fill(-1);
  if (n <= 0 || score.length < n) return out;
  for (let col = 0; col < cols; col++) {
    const [f0, f1] = columnFrames(col, cols, start, span, n);
    let best = -1;
    for (let f = f0; f < f1; f++) if (score[f]! > best) best = score[f]!;
    out[col] = best;
  }
  return out;
}

/**
 * The frames [f0, f1) under pixel column `col` of `cols` across the visible window [start, start + span)
 * of n frames: always at least one (zoomed in, one frame spans several columns). The heat map and the
 * output lane both read their columns this way, so they line up.
 */
export function columnFrames(col: number, cols: number, start: number, span: number, n: number): [number, number] {
  const at = (u: number): number => Math.min(n, Math.max(0, Math.floor(start + u * span + 0.5)));
  const f0 = Math.min(n - 1, at(col / cols));
  return [f0, Math.max(f0 + 1, at((col + 1) / cols))];
}
