import { DecorumError, emptyRecording, FEATURE_SIZE, JOINT_COUNT, type Recording } from '../core/index.js';
import { ByteReader, ByteWriter } from './bytes.js';
import type { ClipLinkInput } from './link.js';
import { DEFAULT_LINK_CHARS, encodeClipLink } from './link.js';
import { decodeMotionV1, encodeMotionV1 } from './motion-v1.js';

/**
 * Frames [start, end) of a recording exactly as a receiver of its link will see them (quantised, bone
 * lengths fixed for the clip). The sender's view switches to this, so both sides score identical input
 * and the deterministic pipeline gives both the same flags and segments frame by frame.
 */
export function clipForSharing(recording: Recording, start: number, end: number): Recording {
  if (!Number.isInteger(start) || !Number.isInteger(end) || start < 0 || end > recording.frameCount || end <= start) {
    throw new DecorumError(
      `clip [${start}, ${end}) is not a non-empty range of the recording's ${recording.frameCount} frames`,
      { field: 'clip' },
    );
  }
  const w = new ByteWriter();
  encodeMotionV1(w, recording, start, end);
  const r = new ByteReader(w.finish());
  return decodeMotionV1(r, recording.info.source ? { source: recording.info.source } : {});
}

/**
 * The longest clip around `around` (a frame) whose link fits in maxChars (the whole recording when it
 * fits). Links grow about linearly with length, so a short probe gives a guess and a bisection near it
 * settles the exact end; each step encodes for real, so the answer is what "Copy link" will produce.
 */
export function fitClip(
  input: Omit<ClipLinkInput, 'start' | 'end'>,
  around: number,
  maxChars = DEFAULT_LINK_CHARS,
  prefixChars = 0,
): { start: number; end: number; chars: number } | null {
  const n = input.recording.frameCount;
  const centre = Math.min(n - 1, Math.max(0, Math.floor(around)));
  const windowOf = (len: number): [number, number] => {
    const start = Math.min(Math.max(0, centre - Math.floor(len / 2)), n - len);
    return [start, start + len];
  };
  const chars = (len: number): number => {
    const [start, end] = windowOf(len);
    return prefixChars + encodeClipLink({ ...input, start, end }).length;
  };
  const whole = n <= 3000 ? chars(n) : Infinity; // short recordings: try the whole thing first
  if (whole <= maxChars) return { start: 0, end: n, chars: whole };
  if (chars(1) > maxChars) return null;
  // Probe, guess linearly, then widen a bracket [lo fits, hi does not] around the guess in 5% steps.
  const probe = Math.min(n, 300);
  const c = chars(probe);
  let lo = 1;
  let hi = n + 1;
  if (c <= maxChars) lo = probe;
  else hi = probe;
  let guess = Math.floor((probe * maxChars) / c);
  while (hi - lo > 1) {
    guess = Math.max(lo + 1, Math.min(hi - 1, guess));
    if (chars(guess) <= maxChars) {
      lo = guess;
      guess = Math.ceil(guess * 1.05);
    } else {
      hi = guess;
      guess = Math.floor(guess * 0.95);
    }
    if (hi <= Math.ceil(lo * 1.05) + 1) break;
  }
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (chars(mid) <= maxChars) lo = mid;
    else hi = mid;
  }
  const [start, end] = windowOf(lo);
  return { start, end, chars: chars(lo) };
}

/** Frames [start, end) as their own recording, unquantised (a source link's cut of its file). */
export function sliceRecording(rec: Recording, start: number, end: number): Recording {
  if (start === 0 && end === rec.frameCount) return rec;
  const out = emptyRecording(end - start, { ...rec.info, warnings: [...rec.info.warnings] }, rec.fps);
  out.positions.set(rec.positions.subarray(start * FEATURE_SIZE, end * FEATURE_SIZE));
  out.confidence.set(rec.confidence.subarray(start * JOINT_COUNT, end * JOINT_COUNT));
  out.present.set(rec.present.subarray(start, end));
  return out;
}
