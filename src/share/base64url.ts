import { DecorumError } from '../core/index.js';

/**
 * base64url without padding (RFC 4648 section 5), strict both ways: a link is untrusted text, so any
 * character outside the alphabet or an impossible length is an error rather than silently skipped.
 */
const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const LOOKUP = (() => {
  const t = new Int16Array(128).fill(-1);
  for (let i = 0; i < ALPHABET.length; i++) t[ALPHABET.charCodeAt(i)] = i;
  return t;
})();

export function encodeBase64url(bytes: Uint8Array): string {
  let out = '';
  const n = bytes.length;
  let i = 0;
  const chunk: string[] = [];
  for (; i + 2 < n; i += 3) {
    const v = (bytes[i]! << 16) | (bytes[i + 1]! << 8) | bytes[i + 2]!;
    chunk.push(ALPHABET[v >> 18]!, ALPHABET[(v >> 12) & 63]!, ALPHABET[(v >> 6) & 63]!, ALPHABET[v & 63]!);
    if (chunk.length >= 4096) {
      out += chunk.join('');
      chunk.length = 0;
    }
  }
  if (n - i === 1) {
    const v = bytes[i]! << 16;
    chunk.push(ALPHABET[v >> 18]!, ALPHABET[(v >> 12) & 63]!);
  } else if (n - i === 2) {
    const v = (bytes[i]! << 16) | (bytes[i + 1]! << 8);
    chunk.push(ALPHABET[v >> 18]!, ALPHABET[(v >> 12) & 63]!, ALPHABET[(v >> 6) & 63]!);
  }
  return out + chunk.join('');
}

export function decodeBase64url(text: string, field = 'd'): Uint8Array {
  const n = text.length;
  if (n % 4 === 1) throw new DecorumError('the link is cut off or damaged (impossible length)', { field });
  const out = new Uint8Array(Math.floor((n * 3) / 4));
  let o = 0;
  let acc = 0;
  let bits = 0;
  for (let i = 0; i < n; i++) {
    const c = text.charCodeAt(i);
    const v = c < 128 ? LOOKUP[c]! : -1;
    if (v < 0) throw new DecorumError(`the link is damaged (unexpected character at position ${i})`, { field });
    acc = ((acc << 6) | v) & 0xffffff;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out[o++] = (acc >> bits) & 0xff;
    }
  }
  // Canonical form only: the leftover bits of the last character must be zero.
  if (bits > 0 && (acc & ((1 << bits) - 1)) !== 0) {
    throw new DecorumError('the link is damaged (bad final character)', { field });
  }
  return out;
}
