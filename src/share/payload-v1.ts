import { DecorumError, type Recording } from '../core/index.js';
import { ByteReader, ByteWriter } from './bytes.js';
import { crc32 } from './crc32.js';
import { decodeMotionV1, encodeMotionV1 } from './motion-v1.js';
import type { ClipOrigin, ShareView } from './view-state.js';
import { parseView, serializeView } from './view-state.js';

/**
 * Link format v1, the bytes before deflate:
 *
 *   byte 1 (format version, repeated inside so a payload pasted under the wrong `v=` is caught)
 *   byte kind: 1 = clip (the motion is inside), 2 = source (the motion is the file at `src=`)
 *   uvar view length, view JSON (UTF-8): settings, labels, playhead, origin (see view-state.ts)
 *   kind 1 only: the motion section (motion-v1.ts)
 *   u32 CRC-32 of every byte before it
 *
 * The layout is frozen: a later format gets a new version number and its own module, and this decoder
 * stays so that v1 links keep opening.
 */
export const KIND_CLIP = 1;
export const KIND_SOURCE = 2;
const MAX_VIEW_BYTES = 4 * 1024 * 1024;

export interface PayloadV1 {
  kind: typeof KIND_CLIP | typeof KIND_SOURCE;
  view: ShareView;
  origin: ClipOrigin;
  /** The clip, decoded (kind clip only). */
  recording: Recording | null;
}

export function encodePayloadV1(
  view: ShareView,
  origin: ClipOrigin,
  clip: { recording: Recording; start: number; end: number } | null,
): Uint8Array {
  const w = new ByteWriter();
  w.byte(1);
  w.byte(clip ? KIND_CLIP : KIND_SOURCE);
  const json = new TextEncoder().encode(serializeView(view, origin));
  w.uvar(json.length);
  w.bytes(json);
  if (clip) encodeMotionV1(w, clip.recording, clip.start, clip.end);
  const body = w.finish();
  const out = new ByteWriter();
  out.bytes(body);
  out.u32(crc32(body));
  return out.finish();
}

export function decodePayloadV1(bytes: Uint8Array, opts: { maxFrames?: number } = {}): PayloadV1 {
  if (bytes.length < 6) throw new DecorumError('the link is damaged (too short)', { field: 'd' });
  const body = bytes.subarray(0, bytes.length - 4);
  const t = bytes.subarray(bytes.length - 4);
  const stored = ((t[0]! << 24) | (t[1]! << 16) | (t[2]! << 8) | t[3]!) >>> 0;
  if (crc32(body) !== stored)
    throw new DecorumError('the link is damaged (checksum mismatch: it was cut off or altered)', { field: 'd' });
  const r = new ByteReader(body);
  const version = r.byte('version');
  if (version !== 1)
    throw new DecorumError(`the link's data says format ${version}, its address says 1`, { field: 'version' });
  const kind = r.byte('kind');
  if (kind !== KIND_CLIP && kind !== KIND_SOURCE)
    throw new DecorumError(`the link is damaged (unknown kind ${kind})`, { field: 'kind' });
  const viewLength = r.uvarIn('view', 2, Math.min(MAX_VIEW_BYTES, r.remaining));
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(r.bytes('view', viewLength));
  } catch (e) {
    if (e instanceof DecorumError) throw e;
    throw new DecorumError('the link is damaged (its view state is not UTF-8 text)', { field: 'view' });
  }
  // The view is small and cheap to check, so a bad one fails before the motion is decoded.
  const { view, origin } = parseView(text, null);
  let recording: Recording | null = null;
  if (kind === KIND_CLIP) {
    recording = decodeMotionV1(r, { ...opts, ...(origin.name ? { source: origin.name } : {}) });
    if (recording.frameCount !== origin.end - origin.start) {
      throw new DecorumError(
        `the link is damaged (it holds ${recording.frameCount} frames, its range says ${origin.end - origin.start})`,
        { field: 'frameCount' },
      );
    }
  }
  if (r.remaining !== 0)
    throw new DecorumError(`the link is damaged (${r.remaining} unexpected bytes at the end)`, { field: 'd' });
  return { kind, view, origin, recording };
}
