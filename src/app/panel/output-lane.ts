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
  const at = (u: number): number => Math.min(n, Math.max(0, Math.floor(start + u * span + 0.5)));
  for (let col = 0; col < cols; col++) {
    const f0 = Math.min(n - 1, at(col / cols));
    const f1 = Math.max(f0 + 1, at((col + 1) / cols));
    let best = -1;
    for (let f = f0; f < f1; f++) if (score[f]! > best) best = score[f]!;
    out[col] = best;
  }
  return out;
}
