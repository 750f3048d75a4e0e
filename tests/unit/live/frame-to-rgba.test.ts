/* A camera frame copied in its own format (I420, NV12, RGBA/BGRA) becomes the RGBA pose estimation reads. */
import { describe, expect, it } from 'vitest';
import { downscaleStep, frameToRgba, isConvertible } from '../../../src/live/frame-to-rgba.js';

/** A w x h I420 frame of one colour (Y, U, V), planes padded to a stride of w + 3. */
function i420(
  w: number,
  h: number,
  y: number,
  u: number,
  v: number,
): { data: Uint8Array; planes: { offset: number; stride: number }[] } {
  const sy = w + 3;
  const sc = (w >> 1) + 3;
  const ySize = sy * h;
  const cSize = sc * (h >> 1);
  const data = new Uint8Array(ySize + 2 * cSize);
  data.fill(y, 0, ySize);
  data.fill(u, ySize, ySize + cSize);
  data.fill(v, ySize + cSize);
  return {
    data,
    planes: [
      { offset: 0, stride: sy },
      { offset: ySize, stride: sc },
      { offset: ySize + cSize, stride: sc },
    ],
  };
}

const pixel = (px: Uint8ClampedArray, w: number, x: number, y: number): number[] =>
  Array.from(px.subarray((y * w + x) * 4, (y * w + x) * 4 + 4));

describe('frameToRgba', () => {
  it('turns video-range BT.601 I420 into RGB: black, white and a saturated red', () => {
    for (const [yuv, rgb] of [
      [
        [16, 128, 128],
        [0, 0, 0],
      ],
      [
        [235, 128, 128],
        [255, 255, 255],
      ],
      [
        [81, 90, 240],
        [255, 0, 0],
      ],
    ] as const) {
      const f = i420(4, 2, yuv[0], yuv[1], yuv[2]);
      const img = frameToRgba({ format: 'I420', ...f, width: 4, height: 2 });
      expect(img.width).toBe(4);
      const got = pixel(img.pixels, 4, 3, 1);
      for (let c = 0; c < 3; c++) expect(Math.abs(got[c]! - rgb[c]!), `${yuv} -> ${rgb}`).toBeLessThanOrEqual(2);
      expect(got[3]).toBe(255);
    }
  });

  it('reads each pixel its own luma and the chroma of its 2x2 block, through the strides', () => {
    const f = i420(4, 4, 16, 128, 128);
    // Luma of pixel (3, 2) bright; chroma of the block holding (0..1, 2..3) red-shifted.
    f.data[2 * f.planes[0]!.stride + 3] = 235;
    f.data[f.planes[2]!.offset + 1 * f.planes[2]!.stride + 0] = 240;
    const img = frameToRgba({ format: 'I420', ...f, width: 4, height: 4 });
    expect(pixel(img.pixels, 4, 3, 2).slice(0, 3)).toEqual([255, 255, 255]);
    expect(pixel(img.pixels, 4, 2, 2).slice(0, 3)).toEqual([0, 0, 0]);
    expect(pixel(img.pixels, 4, 0, 3)[0]).toBeGreaterThan(150); // red from V
    expect(pixel(img.pixels, 4, 0, 1)[0]).toBe(0); // the block above: neutral
  });

  it('reads NV12 (interleaved chroma) like I420, and full range and BT.709 by their own matrices', () => {
    const w = 2;
    const h = 2;
    const data = new Uint8Array(w * h + w);
    data.fill(81, 0, 4);
    data[4] = 90; // U
    data[5] = 240; // V
    const planes = [
      { offset: 0, stride: w },
      { offset: w * h, stride: w },
    ];
    const nv12 = frameToRgba({ format: 'NV12', data, planes, width: w, height: h });
    expect(pixel(nv12.pixels, w, 1, 1)[0]).toBeGreaterThanOrEqual(253);
    expect(pixel(nv12.pixels, w, 1, 1)[1]).toBeLessThanOrEqual(2);
    // Two 2x2 blocks side by side: the right one's U V pair is the second pair, not bytes 1 and 2.
    const wide = new Uint8Array(4 * 2 + 4);
    wide.fill(81, 0, 8);
    wide.set([128, 128, 90, 240], 8);
    const two = frameToRgba({
      format: 'NV12',
      data: wide,
      planes: [
        { offset: 0, stride: 4 },
        { offset: 8, stride: 4 },
      ],
      width: 4,
      height: 2,
    });
    expect(pixel(two.pixels, 4, 0, 0).slice(0, 3)).toEqual([76, 76, 76]);
    expect(pixel(two.pixels, 4, 3, 1)[0]).toBeGreaterThanOrEqual(253);
    expect(pixel(two.pixels, 4, 3, 1)[2]).toBeLessThanOrEqual(2); // U 90 takes the blue out
    // Full-range grey 128 is mid grey (video range would read it a little brighter).
    const grey = i420(2, 2, 128, 128, 128);
    expect(
      pixel(frameToRgba({ format: 'I420', ...grey, width: 2, height: 2, fullRange: true }).pixels, 2, 0, 0)[0],
    ).toBe(128);
    expect(pixel(frameToRgba({ format: 'I420', ...grey, width: 2, height: 2 }).pixels, 2, 0, 0)[0]).toBe(130);
    // BT.709 turns the same V into less red-green difference than BT.601 does for green.
    const red = i420(2, 2, 81, 90, 240);
    const g601 = pixel(frameToRgba({ format: 'I420', ...red, width: 2, height: 2 }).pixels, 2, 0, 0)[1]!;
    const g709 = pixel(
      frameToRgba({ format: 'I420', ...red, width: 2, height: 2, matrix: 'bt709' }).pixels,
      2,
      0,
      0,
    )[1]!;
    expect(g709).toBeGreaterThan(g601);
  });

  it('copies RGBA and swaps BGRA, alpha opaque', () => {
    const data = new Uint8Array([10, 20, 30, 0, 40, 50, 60, 7]);
    const planes = [{ offset: 0, stride: 8 }];
    expect(Array.from(frameToRgba({ format: 'RGBX', data, planes, width: 2, height: 1 }).pixels)).toEqual([
      10, 20, 30, 255, 40, 50, 60, 255,
    ]);
    expect(Array.from(frameToRgba({ format: 'BGRA', data, planes, width: 2, height: 1 }).pixels)).toEqual([
      30, 20, 10, 255, 60, 50, 40, 255,
    ]);
  });

  it('samples frames over the edge limit down by a whole factor, and reuses a buffer of the right size', () => {
    expect(downscaleStep(480, 360, 640)).toBe(1);
    expect(downscaleStep(1280, 720, 640)).toBe(2);
    expect(downscaleStep(1920, 1080, 640)).toBe(3);
    const f = i420(8, 4, 16, 128, 128);
    f.data[2 * f.planes[0]!.stride + 6] = 235; // pixel (6, 2): (3, 1) at half size
    const img = frameToRgba({ format: 'I420', ...f, width: 8, height: 4 }, 4);
    expect([img.width, img.height]).toEqual([4, 2]);
    expect(pixel(img.pixels, 4, 3, 1)[0]).toBe(255);
    expect(pixel(img.pixels, 4, 2, 1)[0]).toBe(0);
    const again = frameToRgba({ format: 'I420', ...f, width: 8, height: 4 }, 4, img.pixels);
    expect(again.pixels).toBe(img.pixels);
  });

  it('knows which formats it converts', () => {
    expect(isConvertible('I420')).toBe(true);
    expect(isConvertible('NV12')).toBe(true);
    expect(isConvertible('I444')).toBe(false);
    expect(isConvertible(null)).toBe(false);
  });
});
