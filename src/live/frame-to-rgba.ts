/**
 * A camera frame's pixels, as VideoFrame.copyTo gives them in the frame's own format, turned into the
 * RGBA that pose estimation reads. Chromium's copyTo can convert to RGBA itself, but that conversion
 * waits on the GPU process: on a software renderer it stalled for 0.6-1 s whenever the page's WebGL
 * frame was being drawn (bench/live-camera.bench.ts, capture hop), while a copy in the frame's own
 * format is a plain memory copy. Frames larger than `maxEdge` are sampled down by a whole factor on
 * the way (the pose model sees 256 px anyway). Pure: no DOM types, buffers in and out.
 */
export const CONVERTIBLE = ['I420', 'I420A', 'NV12', 'RGBA', 'RGBX', 'BGRA', 'BGRX'] as const;
export type ConvertibleFormat = (typeof CONVERTIBLE)[number];

/** One plane of the copy: where it starts in the buffer and its bytes per row (copyTo's PlaneLayout). */
export interface Plane {
  offset: number;
  stride: number;
}

export interface FramePixels {
  format: ConvertibleFormat;
  /** The copy, planes laid out as `planes` says. */
  data: Uint8Array;
  planes: readonly Plane[];
  width: number;
  height: number;
  /** The YUV matrix: 'bt709', else BT.601 (what webcams send). */
  matrix?: string | null;
  /** Full-range YUV (0-255) rather than video range (16-235). */
  fullRange?: boolean | null;
}

export interface RgbaImage {
  pixels: Uint8ClampedArray<ArrayBuffer>;
  width: number;
  height: number;
}

/** The whole factor a frame is sampled down by so that its long edge is at most maxEdge. */
export function downscaleStep(width: number, height: number, maxEdge: number): number {
  return Math.max(1, Math.ceil(Math.max(width, height) / maxEdge));
}

export function isConvertible(format: string | null | undefined): format is ConvertibleFormat {
  return (CONVERTIBLE as readonly string[]).includes(format ?? '');
}

/**
 * The frame as RGBA (alpha 255), sampled down so its long edge is at most maxEdge; written into `out`
 * when it has the right size (no allocation per frame), else into a new buffer.
 */
export function frameToRgba(f: FramePixels, maxEdge = 640, out?: Uint8ClampedArray<ArrayBuffer>): RgbaImage {
  const s = downscaleStep(f.width, f.height, maxEdge);
  const width = Math.floor(f.width / s);
  const height = Math.floor(f.height / s);
  const pixels = out && out.length === width * height * 4 ? out : new Uint8ClampedArray(width * height * 4);
  const src = f.data;
  const p0 = f.planes[0]!;
  if (f.format === 'RGBA' || f.format === 'RGBX' || f.format === 'BGRA' || f.format === 'BGRX') {
    const bgr = f.format[0] === 'B';
    for (let y = 0; y < height; y++) {
      let i = p0.offset + y * s * p0.stride;
      let o = y * width * 4;
      for (let x = 0; x < width; x++, i += 4 * s, o += 4) {
        pixels[o] = src[bgr ? i + 2 : i]!;
        pixels[o + 1] = src[i + 1]!;
        pixels[o + 2] = src[bgr ? i : i + 2]!;
        pixels[o + 3] = 255;
      }
    }
    return { pixels, width, height };
  }
  // YUV -> RGB in 8.8 fixed point: video range scales Y by 255/219 (298/256) and chroma by 255/224.
  const full = f.fullRange === true;
  const bt709 = f.matrix === 'bt709';
  const ky = full ? 256 : 298;
  const y0 = full ? 0 : 16;
  const [rv, gu, gv, bu] = bt709
    ? full
      ? [403, 48, 120, 475]
      : [459, 55, 136, 541]
    : full
      ? [359, 88, 183, 454]
      : [409, 100, 208, 516];
  const nv12 = f.format === 'NV12';
  const pu = f.planes[1]!;
  const pv = nv12 ? pu : f.planes[2]!;
  for (let y = 0; y < height; y++) {
    const sy = y * s;
    const rowY = p0.offset + sy * p0.stride;
    const rowU = pu.offset + (sy >> 1) * pu.stride;
    const rowV = pv.offset + (sy >> 1) * pv.stride;
    let o = y * width * 4;
    for (let x = 0; x < width; x++, o += 4) {
      const sx = x * s;
      const c = ky * (src[rowY + sx]! - y0);
      const cx = sx >> 1;
      const d = (nv12 ? src[rowU + 2 * cx] : src[rowU + cx])! - 128;
      const e = (nv12 ? src[rowV + 2 * cx + 1] : src[rowV + cx])! - 128;
      // Uint8ClampedArray clamps to 0..255.
      pixels[o] = (c + rv * e + 128) >> 8;
      pixels[o + 1] = (c - gu * d - gv * e + 128) >> 8;
      pixels[o + 2] = (c + bu * d + 128) >> 8;
      pixels[o + 3] = 255;
    }
  }
  return { pixels, width, height };
}
