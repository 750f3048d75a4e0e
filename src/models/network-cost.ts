/**
 * The multiply-adds one window of the autoencoder needs, read off the model card's architecture line
 * (e.g. "LSTM(81->64) -> LSTM(64->32) -> LSTM(32->64) -> Linear(64->81), per frame"): an LSTM step of
 * n inputs and h units is 4h(n + h), a Linear n x h, each once per frame of the window. What the
 * arithmetic costs, for the benchmarks to set beside the measured rate; null when the line is not of
 * that form (another architecture).
 */
export function multiplyAddsPerWindow(card: { reliability?: unknown }): number | null {
  const rel = (card.reliability ?? {}) as { architecture?: unknown; window?: unknown };
  if (typeof rel.architecture !== 'string' || typeof rel.window !== 'number') return null;
  const found = [...rel.architecture.matchAll(/(LSTM|Linear)\((\d+)->(\d+)\)/g)];
  if (!found.length) return null;
  let perFrame = 0;
  for (const [, kind, n, h] of found) {
    const i = Number(n);
    const o = Number(h);
    perFrame += kind === 'LSTM' ? 4 * o * (i + o) : i * o;
  }
  return perFrame * rel.window;
}
