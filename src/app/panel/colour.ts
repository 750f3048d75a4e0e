/**
 * One colour scale for "score against threshold" (ratio = score / threshold), shared by the body map and
 * the heat map so they read the same: calm greens below, amber approaching, red past the threshold, with
 * a visible step at 1 so the threshold itself shows.
 */
const STOPS: readonly (readonly [number, number, number, number])[] = [
  [0.0, 236, 242, 239],
  [0.45, 164, 212, 196],
  [0.8, 96, 170, 150],
  [0.999, 233, 179, 72],
  [1.0, 226, 92, 62],
  [1.5, 196, 48, 43],
  [2.0, 128, 22, 30],
];

export const RATIO_MAX = 2;
const LUT_SIZE = 256;
const LUT = new Uint8Array(LUT_SIZE * 3);
for (let i = 0; i < LUT_SIZE; i++) {
  const r = (i / (LUT_SIZE - 1)) * RATIO_MAX;
  let k = 0;
  while (k < STOPS.length - 2 && r > STOPS[k + 1]![0]) k++;
  const a = STOPS[k]!;
  const b = STOPS[k + 1]!;
  const u = Math.min(1, Math.max(0, (r - a[0]) / (b[0] - a[0])));
  LUT[i * 3] = Math.round(a[1] + (b[1] - a[1]) * u);
  LUT[i * 3 + 1] = Math.round(a[2] + (b[2] - a[2]) * u);
  LUT[i * 3 + 2] = Math.round(a[3] + (b[3] - a[3]) * u);
}

/** Index into the LUT for a ratio (NaN and negatives count as 0). */
export function ratioIndex(ratio: number): number {
  if (!(ratio > 0)) return 0;
  return Math.min(LUT_SIZE - 1, Math.round((ratio / RATIO_MAX) * (LUT_SIZE - 1)));
}

export function ratioRgb(ratio: number): [number, number, number] {
  const i = ratioIndex(ratio) * 3;
  return [LUT[i]!, LUT[i + 1]!, LUT[i + 2]!];
}

export function ratioCss(ratio: number): string {
  const [r, g, b] = ratioRgb(ratio);
  return `rgb(${r} ${g} ${b})`;
}

export function ratioLut(): Uint8Array {
  return LUT;
}

/**
 * What the method colours are (the flag lanes, badges and the strip key: app.css --proposed, --baseline,
 * --both, and --guess for legs replaced for the sensor's guess alone; a test keeps the two in step).
 * Nothing else on the timeline may look like them.
 */
export const METHOD_COLOURS = { proposed: '#6a4fb3', baseline: '#2b7bb9', both: '#3b2a66', guess: '#a21caf' } as const;

/**
 * The replacement segments' own colours: earthy, muted tones (ochre, slate, plum, moss, mauve, brown), far
 * from the method colours (purple, blue) and from the score scale's greens, amber and reds, dark enough for
 * white names, and ordered so neighbouring indices differ most.
 */
export const SEGMENT_PALETTE: readonly string[] = ['#8a6a1f', '#5c6770', '#9a4868', '#4d6b3c', '#7a5f6e', '#7b5836'];

export function segmentColour(index: number): string {
  const n = SEGMENT_PALETTE.length;
  return SEGMENT_PALETTE[((index % n) + n) % n]!;
}
