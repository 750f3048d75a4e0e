import { Inflate } from 'fflate';
import { DecorumError } from '../core/index.js';

/**
 * Raw-deflate decompression that stops as soon as the output passes `maxBytes`. A link can carry a zip
 * bomb (deflate expands up to ~1032x), so the input is fed in small pieces and the running total is
 * checked after each: memory stays within maxBytes plus one piece's worth of expansion.
 */
const PIECE = 1024;

export function inflateBounded(data: Uint8Array, maxBytes: number, field = 'd'): Uint8Array {
  const parts: Uint8Array[] = [];
  let total = 0;
  let over = false;
  const inflater = new Inflate((chunk) => {
    total += chunk.length;
    if (total > maxBytes) {
      over = true;
      return;
    }
    parts.push(chunk);
  });
  try {
    for (let i = 0; i < data.length && !over; i += PIECE) {
      const end = Math.min(data.length, i + PIECE);
      inflater.push(data.subarray(i, end), end === data.length);
    }
    if (data.length === 0) inflater.push(new Uint8Array(0), true);
  } catch (e) {
    if (e instanceof DecorumError) throw e;
    throw new DecorumError(`the link is damaged (its compressed data does not unpack: ${(e as Error).message})`, {
      field,
    });
  }
  if (over)
    throw new DecorumError(`the link unpacks to more than ${maxBytes} bytes, more than any replay link holds`, {
      field,
    });
  const out = new Uint8Array(total);
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.length;
  }
  return out;
}
