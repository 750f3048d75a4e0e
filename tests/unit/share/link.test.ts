import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { encodePose } from '../../../src/core/features/pose-features.js';
import { angleBetween, fromRotationVector } from '../../../src/core/math/quat.js';
import type { Recording } from '../../../src/core/recording/recording.js';
import { FEATURE_SIZE, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { readKinectReaderCsvText } from '../../../src/io/kinectreader-csv.js';
import type { LabelFile } from '../../../src/labels/label-file.js';
import { DEFAULT_SETTINGS, type PipelineSettings } from '../../../src/pipeline/settings.js';
import { clipForSharing, fitClip } from '../../../src/share/clip.js';
import { decodeLink, encodeClipLink, encodeSourceLink, looksLikeLink, resolveSource } from '../../../src/share/link.js';
import { ROTATION_STEP } from '../../../src/share/quantise.js';

const SAMPLES = new URL('../../../public/samples/labanotation/', import.meta.url);
const load = (name: string): Recording => readKinectReaderCsvText(readFileSync(new URL(name, SAMPLES), 'utf8'), name);
const BOUND = 0.5 * (Math.PI / 180);

const SETTINGS: PipelineSettings = {
  ...DEFAULT_SETTINGS,
  method: 'both',
  thresholds: Array.from({ length: 25 }, (_, j) => 0.5 + j / 100),
  thresholdScale: 1.25,
  minDwellFrames: 12,
};
const LABELS: LabelFile = {
  version: 1,
  frameCount: 154,
  fps: 30,
  segments: [
    {
      start: 5,
      end: 40,
      label: 'inappropriate',
      parts: ['right_arm'],
      annotator: 'ana',
      note: '<b>waves</b> & "quotes"',
    },
    { start: 60, end: 120, label: 'inappropriate' },
    { start: 130, end: 154, label: 'inappropriate', parts: ['head', 'left_leg'] },
  ],
};

function rotationErrors(a: Recording, b: Recording): { maxAngle: number; maxRoot: number } {
  const fa = new Float64Array(FEATURE_SIZE);
  const fb = new Float64Array(FEATURE_SIZE);
  let maxAngle = 0;
  let maxRoot = 0;
  for (let i = 0; i < a.frameCount; i++) {
    if (!a.present[i]) continue;
    const ra = encodePose(a.positions.subarray(i * FEATURE_SIZE, (i + 1) * FEATURE_SIZE), fa);
    const rb = encodePose(b.positions.subarray(i * FEATURE_SIZE, (i + 1) * FEATURE_SIZE), fb);
    for (let j = 0; j < JOINT_COUNT; j++) {
      const qa = fromRotationVector([fa[j * 3]!, fa[j * 3 + 1]!, fa[j * 3 + 2]!]);
      const qb = fromRotationVector([fb[j * 3]!, fb[j * 3 + 1]!, fb[j * 3 + 2]!]);
      maxAngle = Math.max(maxAngle, angleBetween(qa, qb));
    }
    maxRoot = Math.max(
      maxRoot,
      Math.hypot(ra.position[0] - rb.position[0], ra.position[1] - rb.position[1], ra.position[2] - rb.position[2]),
    );
  }
  return { maxAngle, maxRoot };
}

describe('replay link round trip', () => {
  const rec = load('Ges01_wavehand.csv');

  it('decodes to the settings, labels (cut to the clip) and playhead it was made with', () => {
    const link = encodeClipLink({
      recording: rec,
      start: 20,
      end: 140,
      settings: SETTINGS,
      labels: LABELS,
      playhead: 70,
      name: 'Ges01_wavehand.csv',
    });
    expect(link.startsWith('#v=1&d=')).toBe(true);
    const got = decodeLink(link);
    if (got.kind !== 'clip') throw new Error('expected a clip link');
    expect(got.view.settings).toEqual(SETTINGS);
    expect(got.view.playhead).toBe(50);
    expect(got.origin).toEqual({ name: 'Ges01_wavehand.csv', start: 20, end: 140, frameCount: rec.frameCount });
    expect(got.view.labels).toEqual({
      version: 1,
      frameCount: 120,
      fps: 30,
      segments: [
        {
          start: 0,
          end: 20,
          label: 'inappropriate',
          parts: ['right_arm'],
          annotator: 'ana',
          note: '<b>waves</b> & "quotes"',
        },
        { start: 40, end: 100, label: 'inappropriate' },
        { start: 110, end: 120, label: 'inappropriate', parts: ['head', 'left_leg'] },
      ],
    });
    expect(got.recording.frameCount).toBe(120);
    expect(got.recording.fps).toBe(30);
  });

  it('keeps every rotation, as the receiver re-encodes it, within 0.5 degrees and the root within 1 mm', () => {
    for (const name of [
      'Ges01_wavehand.csv',
      'Ges03_drawlines.csv',
      'Ges05_demopoint.csv',
      'KinectReader_sample_joints.csv',
    ]) {
      const r = load(name);
      const link = encodeClipLink({
        recording: r,
        start: 0,
        end: r.frameCount,
        settings: DEFAULT_SETTINGS,
        labels: null,
        playhead: 0,
        name,
      });
      const got = decodeLink(link);
      if (got.kind !== 'clip') throw new Error('expected a clip link');
      const { maxAngle, maxRoot } = rotationErrors(r, got.recording);
      expect(maxAngle).toBeLessThanOrEqual(BOUND);
      expect(maxAngle).toBeGreaterThan(ROTATION_STEP / 4); // it is quantised, not copied
      expect(maxRoot).toBeLessThanOrEqual(0.001);
    }
  });

  it('decodes bit-identically every time, and clipForSharing gives the same recording as the link', () => {
    const link = encodeClipLink({
      recording: rec,
      start: 10,
      end: 100,
      settings: DEFAULT_SETTINGS,
      labels: null,
      playhead: 10,
      name: null,
    });
    const a = decodeLink(link);
    const b = decodeLink(link);
    const c = clipForSharing(rec, 10, 100);
    if (a.kind !== 'clip' || b.kind !== 'clip') throw new Error('expected clip links');
    expect(Buffer.from(a.recording.positions.buffer).equals(Buffer.from(b.recording.positions.buffer))).toBe(true);
    expect(Buffer.from(a.recording.positions.buffer).equals(Buffer.from(c.positions.buffer))).toBe(true);
    expect(Buffer.from(a.recording.confidence.buffer).equals(Buffer.from(c.confidence.buffer))).toBe(true);
    expect(Array.from(a.recording.present)).toEqual(Array.from(c.present));
  });

  it('is idempotent: sharing the shared clip again gives the same recording', () => {
    const once = clipForSharing(rec, 0, rec.frameCount);
    const twice = clipForSharing(once, 0, once.frameCount);
    const { maxAngle, maxRoot } = rotationErrors(once, twice);
    expect(maxAngle).toBeLessThan(1e-4);
    expect(maxRoot).toBeLessThan(1e-5);
  });

  it('carries frames without a body and the tracking confidence', () => {
    const r = load('Ges02_balancinghands.csv');
    for (let f = 30; f < 45; f++) {
      r.present[f] = 0;
      r.positions.fill(0, f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE);
    }
    r.present[r.frameCount - 1] = 0;
    r.confidence[50 * JOINT_COUNT + 7] = 0.5;
    r.confidence[51 * JOINT_COUNT + 7] = 0;
    const got = decodeLink(
      encodeClipLink({
        recording: r,
        start: 0,
        end: r.frameCount,
        settings: DEFAULT_SETTINGS,
        labels: null,
        playhead: 0,
        name: null,
      }),
    );
    if (got.kind !== 'clip') throw new Error('expected a clip link');
    expect(Array.from(got.recording.present)).toEqual(Array.from(r.present));
    for (let f = 0; f < r.frameCount; f++) {
      for (let j = 0; j < JOINT_COUNT; j++) {
        // Frames without a body carry no confidence: the receiver sees 0 there.
        const want = r.present[f] ? r.confidence[f * JOINT_COUNT + j]! : 0;
        expect(got.recording.confidence[f * JOINT_COUNT + j]).toBeCloseTo(want, 2);
      }
    }
    expect(got.recording.confidence[50 * JOINT_COUNT + 7]).toBe(0.5);
    for (let k = 30 * FEATURE_SIZE; k < 45 * FEATURE_SIZE; k++) expect(got.recording.positions[k]).toBe(0);
  });

  it('fits a 10-second clip in 16,000 characters', () => {
    const r = load('KinectReader_sample_joints.csv');
    const link = encodeClipLink({
      recording: r,
      start: 0,
      end: 300,
      settings: SETTINGS,
      labels: null,
      playhead: 0,
      name: 'KinectReader_sample_joints.csv',
    });
    expect(link.length).toBeLessThanOrEqual(16_000);
  });

  it('fitClip finds the longest clip around the playhead that fits', () => {
    const r = load('KinectReader_sample_joints.csv');
    const input = { recording: r, settings: DEFAULT_SETTINGS, labels: null, playhead: 200, name: null };
    const whole = fitClip(input, 200, 1_000_000);
    expect(whole).toMatchObject({ start: 0, end: r.frameCount });
    const fit = fitClip(input, 200, 4000)!;
    expect(fit.chars).toBeLessThanOrEqual(4000);
    expect(fit.start).toBeLessThanOrEqual(200);
    expect(fit.end).toBeGreaterThan(200);
    // Longest: the window one frame longer, centred the same way, does not fit. (Deflated sizes are not
    // monotone in length, so one frame more on one side alone may happen to fit.)
    const len = fit.end - fit.start + 1;
    const start = Math.min(Math.max(0, 200 - Math.floor(len / 2)), r.frameCount - len);
    expect(encodeClipLink({ ...input, start, end: start + len }).length).toBeGreaterThan(4000);
    expect(fitClip(input, 200, 50)).toBeNull();
  });
});

describe('source links', () => {
  it('carry the view state and a file address instead of the motion', () => {
    const link = encodeSourceLink({
      src: 'samples/walk.json?take=2&part=b',
      frameCount: 18_000,
      start: 600,
      end: 754,
      settings: SETTINGS,
      labels: LABELS,
      playhead: 700,
      name: 'walk long.json',
    });
    expect(link).toMatch(/^#v=1&src=samples%2Fwalk\.json%3Ftake%3D2%26part%3Db&d=/);
    const got = decodeLink('https://example.org/decorum/' + link);
    expect(got.kind).toBe('source');
    if (got.kind !== 'source') return;
    expect(got.src).toBe('samples/walk.json?take=2&part=b');
    expect(got.view.playhead).toBe(100);
    expect(got.view.labels?.frameCount).toBe(154);
    expect(got.origin).toEqual({ name: 'walk long.json', start: 600, end: 754, frameCount: 18_000 });
  });

  it('resolve same-origin files for fetching and mark other hosts as needing confirmation', () => {
    expect(resolveSource('samples/a.json', 'https://shop.example/app/#v=1')).toEqual({
      url: 'https://shop.example/app/samples/a.json',
      sameOrigin: true,
      host: 'shop.example',
    });
    expect(resolveSource('https://evil.example/a.json', 'https://shop.example/app/').sameOrigin).toBe(false);
    expect(resolveSource('//evil.example/a.json', 'https://shop.example/app/').sameOrigin).toBe(false);
    for (const bad of ['javascript:alert(1)', 'data:text/plain,hi', 'file:///etc/passwd', 'a b.json', '']) {
      expect(() =>
        encodeSourceLink({
          src: bad,
          frameCount: 10,
          start: 0,
          end: 10,
          settings: DEFAULT_SETTINGS,
          labels: null,
          playhead: 0,
          name: null,
        }),
      ).toThrow(DecorumError);
    }
  });
});

describe('link recognition', () => {
  it('tells links from file names', () => {
    expect(looksLikeLink('#v=1&d=abc')).toBe(true);
    expect(looksLikeLink('http://127.0.0.1:5173/#v=1&d=abc')).toBe(true);
    expect(looksLikeLink('recordings/take#3.json')).toBe(false);
    expect(looksLikeLink('walk.json')).toBe(false);
  });
});
