/*
 * Replay link sizes and speed: `npx tsx bench/share.bench.ts`. Prints numbers, asserts nothing.
 * Motion: (1) the real Kinect v2 clips in public/samples/labanotation played back to back (each forwards,
 * then backwards, so only clip changes jump) until the wanted length; (2) the generator's "day" scenario
 * with its Kinect-like sensor noise and its labels. Goal: 10 s in <= 16,000 characters.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { deflateSync } from 'fflate';
import { encodePose } from '../src/core/features/pose-features.js';
import { angleBetween, fromRotationVector } from '../src/core/math/quat.js';
import type { Recording } from '../src/core/recording/recording.js';
import { emptyRecording } from '../src/core/recording/recording.js';
import { FEATURE_SIZE, JOINT_COUNT } from '../src/core/skeleton/joints.js';
import { readKinectReaderCsvText } from '../src/io/kinectreader-csv.js';
import { DEFAULT_SETTINGS } from '../src/pipeline/settings.js';
import { ByteWriter } from '../src/share/bytes.js';
import { clipForSharing, fitClip } from '../src/share/clip.js';
import { decodeLink, DEFAULT_LINK_CHARS, encodeClipLink } from '../src/share/link.js';
import { encodeMotionV1 } from '../src/share/motion-v1.js';
import { generate } from '../src/synth/generate.js';
import type { LabelFile } from '../src/labels/label-file.js';
import { recordResult, type Json } from './result.js';

const figures: { [k: string]: Json } = {};

const dir = new URL('../public/samples/labanotation/', import.meta.url);
const clips = readdirSync(dir)
  .filter((f) => f.endsWith('.csv'))
  .sort()
  .map((f) => readKinectReaderCsvText(readFileSync(new URL(f, dir), 'utf8'), f));

function realMotion(frames: number): Recording {
  const out = emptyRecording(frames, {
    format: 'bench',
    bodiesSeen: ['0'],
    bodyChosen: '0',
    sourceFps: 30,
    resampled: false,
    warnings: [],
  });
  let f = 0;
  for (let pass = 0; f < frames; pass++) {
    const c = clips[pass % clips.length]!;
    const order = [...Array(c.frameCount).keys()];
    for (const i of [...order, ...order.reverse()]) {
      if (f >= frames) break;
      out.positions.set(c.positions.subarray(i * FEATURE_SIZE, (i + 1) * FEATURE_SIZE), f * FEATURE_SIZE);
      out.confidence.set(c.confidence.subarray(i * JOINT_COUNT, (i + 1) * JOINT_COUNT), f * JOINT_COUNT);
      out.present[f] = c.present[i]!;
      f++;
    }
  }
  return out;
}

function maxRotationError(a: Recording, b: Recording): number {
  const fa = new Float64Array(FEATURE_SIZE);
  const fb = new Float64Array(FEATURE_SIZE);
  let worst = 0;
  for (let i = 0; i < a.frameCount; i++) {
    if (!a.present[i]) continue;
    encodePose(a.positions.subarray(i * FEATURE_SIZE, (i + 1) * FEATURE_SIZE), fa);
    encodePose(b.positions.subarray(i * FEATURE_SIZE, (i + 1) * FEATURE_SIZE), fb);
    for (let j = 0; j < JOINT_COUNT; j++) {
      const e = angleBetween(
        fromRotationVector([fa[j * 3]!, fa[j * 3 + 1]!, fa[j * 3 + 2]!]),
        fromRotationVector([fb[j * 3]!, fb[j * 3 + 1]!, fb[j * 3 + 2]!]),
      );
      worst = Math.max(worst, e);
    }
  }
  return (worst * 180) / Math.PI;
}

const median = (xs: number[]): number => [...xs].sort((a, b) => a - b)[xs.length >> 1]!;
function time(fn: () => void, reps: number): number {
  fn(); // warm-up: let the JIT compile before timing
  const t: number[] = [];
  for (let i = 0; i < reps; i++) {
    const t0 = performance.now();
    fn();
    t.push(performance.now() - t0);
  }
  return median(t);
}

function table(
  key: string,
  title: string,
  make: (seconds: number) => { rec: Recording; labels: LabelFile | null },
): void {
  const rows: Json[] = [];
  figures[key] = rows;
  console.log(`\n${title}`);
  console.log(
    'seconds  frames  raw-bytes  deflated  link-chars  chars/s  fits-16k  encode-ms  decode-ms  max-rot-err-deg',
  );
  for (const seconds of [10, 30, 60]) {
    const { rec, labels } = make(seconds);
    const input = {
      recording: rec,
      start: 0,
      end: rec.frameCount,
      settings: DEFAULT_SETTINGS,
      labels,
      playhead: 0,
      name: 'bench',
    };
    const w = new ByteWriter();
    encodeMotionV1(w, rec, 0, rec.frameCount);
    const raw = w.finish();
    const deflated = deflateSync(raw, { level: 9 }).length;
    let link = '';
    const enc = time(() => (link = encodeClipLink(input)), 5);
    const dec = time(() => decodeLink(link), 5);
    const err = maxRotationError(rec, clipForSharing(rec, 0, rec.frameCount));
    rows.push({
      seconds,
      frames: rec.frameCount,
      rawBytes: raw.length,
      deflatedBytes: deflated,
      linkChars: link.length,
      encodeMs: enc,
      decodeMs: dec,
      maxRotationErrorDeg: err,
    });
    console.log(
      [
        seconds,
        rec.frameCount,
        raw.length,
        deflated,
        link.length,
        Math.round(link.length / seconds),
        link.length <= 16_000 ? 'yes' : 'no',
        enc.toFixed(1),
        dec.toFixed(1),
        err.toFixed(3),
      ]
        .map((v) => String(v).padStart(7))
        .join('  '),
    );
  }
}

table('realKinect', 'Replay link size: real Kinect v2 motion, default settings, no labels', (seconds) => ({
  rec: realMotion(seconds * 30),
  labels: null,
}));
table('generatedDay', 'Replay link size: generated "day" scenario with sensor noise and its labels', (seconds) => {
  const g = generate({ scenario: 'day', seconds, seed: 7 });
  return { rec: g.recording, labels: g.labels };
});
const long = realMotion(120 * 30);
const t0 = performance.now();
const fit = fitClip({ recording: long, settings: DEFAULT_SETTINGS, labels: null, playhead: 0, name: 'bench' }, 1800)!;
console.log(
  `\nfitClip: longest clip within the default ${DEFAULT_LINK_CHARS} characters: ${((fit.end - fit.start) / 30).toFixed(1)} s ` +
    `(${fit.chars} chars), found in ${(performance.now() - t0).toFixed(0)} ms`,
);
figures.fitClip = { seconds: (fit.end - fit.start) / 30, chars: fit.chars, maxChars: DEFAULT_LINK_CHARS };
recordResult('share', figures);
