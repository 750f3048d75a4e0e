/*
 * Hostile-link decoding cost: `npx tsx bench/share-fuzz.bench.ts`. Decodes mutated links (text
 * mutations, and payload tampering behind a valid checksum, which reaches the deepest checks) and prints
 * how long the slowest took, so "no hang" is a number. Prints, asserts nothing.
 */
import { readFileSync } from 'node:fs';
import { deflateSync } from 'fflate';
import { DecorumError } from '../src/core/errors.js';
import { Random } from '../src/core/random.js';
import { readKinectReaderCsvText } from '../src/io/kinectreader-csv.js';
import { DEFAULT_SETTINGS } from '../src/pipeline/settings.js';
import { decodeBase64url, encodeBase64url } from '../src/share/base64url.js';
import { inflateBounded } from '../src/share/bounded-inflate.js';
import { crc32 } from '../src/share/crc32.js';
import { decodeLink, encodeClipLink, MAX_INFLATED_BYTES } from '../src/share/link.js';
import { recordResult, type Json } from './result.js';

const figures: { [k: string]: Json } = {};

const csv = new URL('../public/samples/labanotation/KinectReader_sample_joints.csv', import.meta.url);
const rec = readKinectReaderCsvText(readFileSync(csv, 'utf8'), 'KinectReader_sample_joints.csv');
const link = encodeClipLink({
  recording: rec,
  start: 0,
  end: 300,
  settings: DEFAULT_SETTINGS,
  labels: null,
  playhead: 0,
  name: 'bench',
});
const raw = inflateBounded(decodeBase64url(link.slice(7)), MAX_INFLATED_BYTES);
const body = raw.subarray(0, raw.length - 4);
const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';

function run(key: string, label: string, make: (r: Random) => string, n: number): void {
  const r = new Random(99);
  const times: number[] = [];
  let opened = 0;
  for (let i = 0; i < n; i++) {
    const text = make(r);
    const t0 = performance.now();
    try {
      decodeLink(text);
      opened++;
    } catch (e) {
      if (!(e instanceof DecorumError)) throw e;
    }
    times.push(performance.now() - t0);
  }
  times.sort((a, b) => a - b);
  const q = (p: number): string => times[Math.min(times.length - 1, Math.floor(p * times.length))]!.toFixed(2);
  figures[key] = { label, n, opened, medianMs: Number(q(0.5)), p99Ms: Number(q(0.99)), maxMs: Number(q(1)) };
  console.log(`${label.padEnd(34)} n=${n}  opened=${opened}  median ${q(0.5)} ms  p99 ${q(0.99)} ms  max ${q(1)} ms`);
}

const t0 = performance.now();
decodeLink(link);
figures.firstDecodeMs = performance.now() - t0;
console.log(`valid 10 s link (${link.length} chars): first decode ${(performance.now() - t0).toFixed(1)} ms`);
run(
  'textMutations',
  'text mutations (flip/cut/insert)',
  (r) => {
    const at = r.int(7, link.length);
    const k = r.int(0, 3);
    if (k === 0) return link.slice(0, at) + r.pick([...ALPHABET]) + link.slice(at + 1);
    if (k === 1) return link.slice(0, at);
    return link.slice(0, at) + r.pick([...ALPHABET]) + link.slice(at);
  },
  2000,
);
run(
  'payloadTampering',
  'payload tampering, valid checksum',
  (r) => {
    const b = Uint8Array.from(body);
    for (let k = r.int(1, 4); k > 0; k--) {
      const p = r.int(0, b.length);
      b[p] = b[p]! ^ (1 << r.int(0, 8));
    }
    const full = new Uint8Array(b.length + 4);
    full.set(b);
    new DataView(full.buffer).setUint32(b.length, crc32(b));
    return '#v=1&d=' + encodeBase64url(deflateSync(full));
  },
  2000,
);
const bomb = '#v=1&d=' + encodeBase64url(deflateSync(new Uint8Array(64 * 1024 * 1024), { level: 9 }));
run('zipBomb', `zip bomb (64 MiB of zeros, ${bomb.length} chars)`, () => bomb, 20);
recordResult('share-fuzz', figures, { linkChars: link.length });
