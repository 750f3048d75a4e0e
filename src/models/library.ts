import { DecorumError, FEATURE_SIZE } from '../core/index.js';
import type { ModelCard } from './card.js';
import type { SegmentLibrary } from './model-types.js';

/** models/library.bin (little-endian float32, frames x 75, segments back to back as the card lists them). */
export function parseLibrary(bytes: Uint8Array, card: ModelCard): SegmentLibrary {
  const { file, frames, segments, channelScale } = card.library;
  if (bytes.byteLength !== frames * FEATURE_SIZE * 4) {
    throw new DecorumError(`${bytes.byteLength} bytes, expected ${frames} frames x ${FEATURE_SIZE} float32`, { file });
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const all = new Float32Array(frames * FEATURE_SIZE);
  for (let i = 0; i < all.length; i++) all[i] = view.getFloat32(i * 4, true);
  for (let i = 0; i < all.length; i++) {
    if (!Number.isFinite(all[i]!))
      throw new DecorumError('non-finite value', { file, frame: Math.floor(i / FEATURE_SIZE) });
  }
  return {
    segments: segments.map((s, index) => ({
      index,
      name: s.name,
      length: s.length,
      idle: s.idle,
      frames: all.subarray(s.offset * FEATURE_SIZE, (s.offset + s.length) * FEATURE_SIZE),
    })),
    channelScale: Float32Array.from(channelScale),
  };
}
