// The timeline's output lane: per pixel column, the highest output score (src/eval/output-quality's
// frameScore: 1 at a goal's limit, 2 for a broken yes/no goal) of the frames under it, on the same colour
// scale as the input's scores against their thresholds, so "past 1" reads the same in both.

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
