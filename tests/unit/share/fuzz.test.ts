import { readFileSync } from 'node:fs';
import { deflateSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { Random } from '../../../src/core/random.js';
import type { Recording } from '../../../src/core/recording/recording.js';
import { readKinectReaderCsvText } from '../../../src/io/kinectreader-csv.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';
import { decodeBase64url, encodeBase64url } from '../../../src/share/base64url.js';
import { inflateBounded } from '../../../src/share/bounded-inflate.js';
import { crc32 } from '../../../src/share/crc32.js';
import {
  decodeLink,
  encodeClipLink,
  encodeSourceLink,
  MAX_INFLATED_BYTES,
  MAX_LINK_CHARS,
} from '../../../src/share/link.js';
import { MAX_FRAMES } from '../../../src/share/motion-v1.js';

/**
 * The decoder against hostile input: every mutated link either opens as a valid replay or fails with a
 * DecorumError; anything else (TypeError, RangeError, an out-of-memory, a hang past the test timeout)
 * fails the test. Seeds are fixed, so a failure reproduces.
 */
const SAMPLES = new URL('../../../public/samples/labanotation/', import.meta.url);
const rec: Recording = readKinectReaderCsvText(
  readFileSync(new URL('Ges04_comehere.csv', SAMPLES), 'utf8'),
  'Ges04_comehere.csv',
);
const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const JUNK = ALPHABET + '=&#%+/ .\u00e9\u0000\ud83d\ude00<>"\'';

const labels = {
  version: 1 as const,
  frameCount: rec.frameCount,
  fps: 30,
  segments: [{ start: 3, end: 20, label: 'inappropriate' as const, parts: ['head' as const], note: 'x' }],
};
const LINKS = [
  encodeClipLink({
    recording: rec,
    start: 40,
    end: 70,
    settings: DEFAULT_SETTINGS,
    labels,
    playhead: 50,
    name: 'a.csv',
  }),
  encodeClipLink({
    recording: rec,
    start: 0,
    end: 12,
    settings: { ...DEFAULT_SETTINGS, method: 'baseline' },
    labels: null,
    playhead: 0,
    name: null,
  }),
  encodeSourceLink({
    src: 'samples/x.json',
    frameCount: 900,
    start: 10,
    end: 400,
    settings: DEFAULT_SETTINGS,
    labels: null,
    playhead: 20,
    name: 'x',
  }),
];

let refused = 0;
/** Decodes, and checks that whatever comes back is sane; rethrows anything that is not a DecorumError. */
function attempt(text: string): void {
  try {
    const got = decodeLink(text);
    expect(got.view.playhead).toBeGreaterThanOrEqual(0);
    if (got.kind === 'clip') {
      const r = got.recording;
      expect(r.frameCount).toBeLessThanOrEqual(MAX_FRAMES);
      expect(r.positions.length).toBe(r.frameCount * 75);
      expect(got.view.playhead).toBeLessThan(r.frameCount);
      for (const v of r.positions) if (!Number.isFinite(v)) throw new Error('non-finite position decoded');
      for (const v of r.confidence) if (!(v >= 0 && v <= 1)) throw new Error('confidence out of [0, 1] decoded');
    }
  } catch (e) {
    if (!(e instanceof DecorumError)) throw e;
    expect(e.message.length).toBeGreaterThan(10);
    refused++;
  }
}

function mutateText(r: Random, s: string): string {
  const at = r.int(0, s.length);
  switch (r.int(0, 7)) {
    case 0: // flip one character to another of the alphabet
      return s.slice(0, at) + r.pick([...ALPHABET]) + s.slice(at + 1);
    case 1: // cut off
      return s.slice(0, at);
    case 2: // insert junk
      return s.slice(0, at) + Array.from({ length: r.int(1, 8) }, () => r.pick([...JUNK])).join('') + s.slice(at);
    case 3: // delete a run
      return s.slice(0, at) + s.slice(at + r.int(1, 50));
    case 4: // change the version
      return s.replace(/v=1/, `v=${r.pick(['0', '2', '99', '', '1.0', '-1', '01', '1&v=1', 'x'])}`);
    case 5: // several flips
      return [...s].map((c, i) => (i > 7 && r.chance(0.01) ? r.pick([...ALPHABET]) : c)).join('');
    default: // swap two halves of the data
      return s.slice(0, 7) + s.slice(at) + s.slice(7, at);
  }
}

/** Raw payload of a link (inflated, checksum stripped) and a way back with a fresh, valid checksum. */
const payloadOf = (link: string): Uint8Array => {
  const d = link.slice(link.indexOf('d=') + 2);
  const bytes = inflateBounded(decodeBase64url(d), MAX_INFLATED_BYTES);
  return bytes.subarray(0, bytes.length - 4);
};
const linkOf = (body: Uint8Array, prefix = '#v=1&d='): string => {
  const full = new Uint8Array(body.length + 4);
  full.set(body);
  new DataView(full.buffer).setUint32(body.length, crc32(body));
  return prefix + encodeBase64url(deflateSync(full));
};

describe('replay link decoder under fuzzing', () => {
  it('survives 3000 mutated link texts', () => {
    const r = new Random(20240501);
    for (let i = 0; i < 3000; i++) {
      let s = r.pick(LINKS);
      const rounds = r.int(1, 4);
      for (let k = 0; k < rounds; k++) s = mutateText(r, s);
      attempt(s);
    }
    expect(refused).toBeGreaterThan(2500);
  });

  it('survives 3000 payloads tampered with behind a valid checksum (bit flips, big varints, insertions, cuts)', () => {
    const r = new Random(777);
    const bodies = LINKS.map((l) => ({ body: payloadOf(l), prefix: l.slice(0, l.indexOf('d=') + 2) }));
    const before = refused;
    for (let i = 0; i < 3000; i++) {
      const { body, prefix } = r.pick(bodies);
      const b = Array.from(body);
      const at = r.int(0, b.length);
      switch (r.int(0, 6)) {
        case 0:
          for (let k = r.int(1, 4); k > 0; k--) {
            const p = r.int(0, b.length);
            b[p] = b[p]! ^ (1 << r.int(0, 8));
          }
          break;
        case 1: // a huge varint where a length or count may sit
          b.splice(at, r.int(0, 3), 0xff, 0xff, 0xff, 0xff, r.pick([0x0f, 0x7f, 0xff]));
          break;
        case 2:
          b.splice(at, 0, ...Array.from({ length: r.int(1, 20) }, () => r.int(0, 256)));
          break;
        case 3:
          b.length = at;
          break;
        case 4: // corrupt the view JSON's text
          {
            const p = r.int(3, Math.min(b.length, 300));
            b[p] = r.pick([0x7b, 0x7d, 0x22, 0x5b, 0x30, 0x2d, 0x65, 0xc3, 0x00]);
          }
          break;
        default: // random bytes over the motion section
          for (let p = Math.max(0, b.length - r.int(1, 400)); p < b.length; p++)
            if (r.chance(0.2)) b[p] = r.int(0, 256);
      }
      attempt(linkOf(Uint8Array.from(b), prefix));
    }
    expect(refused - before).toBeGreaterThan(1000);
  });

  it('refuses zip bombs and oversized links before using memory for them', () => {
    const bomb = new Uint8Array(MAX_INFLATED_BYTES + 4096); // all zeros: deflates ~1000:1
    const packed = deflateSync(bomb, { level: 9 });
    expect(packed.length).toBeLessThan(40_000);
    expect(() => decodeLink('#v=1&d=' + encodeBase64url(packed))).toThrow(/unpacks to more than/);
    expect(() => inflateBounded(packed, 1000)).toThrow(DecorumError);
    expect(() => decodeLink('#v=1&d=' + 'A'.repeat(MAX_LINK_CHARS))).toThrow(/at most/);
  });

  it('refuses hand-made payloads with impossible counts, behind a valid checksum', () => {
    const view = new TextEncoder().encode(
      JSON.stringify({
        settings: DEFAULT_SETTINGS,
        labels: null,
        playhead: 0,
        origin: { name: null, start: 0, end: 1, frameCount: 1 },
      }),
    );
    const header = [1, 1, ...varint(view.length), ...view];
    const cases: [number[], RegExp][] = [
      [[...header, ...varint(0xffffffff)], /frameCount/],
      [[...header, ...varint(1), ...varint(30_000), ...varint(0xffffffff)], /presentRuns/],
      [[...header, ...varint(1), ...varint(30_000), ...varint(1), ...varint(1)], /ends early/],
      [[...header, ...varint(1), ...varint(0)], /fps/],
      [[1, 1, ...varint(0xfffffff0), ...view], /view/],
      [[1, 3, ...varint(view.length), ...view], /kind/],
      [[2, 1, ...varint(view.length), ...view], /format 2/],
    ];
    for (const [bytes, message] of cases) {
      expect(() => decodeLink(linkOf(Uint8Array.from(bytes)))).toThrow(message);
    }
  });

  it('never treats link text as markup: names and notes come back as the same plain strings', () => {
    const name = '<img src=x onerror=alert(1)>';
    const got = decodeLink(
      encodeClipLink({ recording: rec, start: 0, end: 5, settings: DEFAULT_SETTINGS, labels: null, playhead: 0, name }),
    );
    expect(got.origin.name).toBe(name);
  });
});

function varint(v: number): number[] {
  const out: number[] = [];
  while (v >= 0x80) {
    out.push((v & 0x7f) | 0x80);
    v = Math.floor(v / 128);
  }
  out.push(v);
  return out;
}
