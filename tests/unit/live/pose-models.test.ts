/*
 * The pose bundles the live view runs, as installed by scripts/fetch-assets.ts (public/vendor/mediapipe,
 * `npm ci`): each is there with its pinned sha256, and the lite one is what assembleLiteBundle makes of
 * the full bundle and Google's lite landmark network. Reading and adding TFLite metadata is checked on
 * the real models: everything but the added entry stays byte for byte.
 */
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { unzipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { isPoseModelName, POSE_MODELS } from '../../../src/live/pose-models.js';
import {
  TfliteFormatError,
  tfliteBuffers,
  tfliteMetadata,
  tfliteMetadataNames,
  withTfliteMetadata,
} from '../../../src/live/tflite-metadata.js';

const DIR = join(new URL('../../..', import.meta.url).pathname, 'public/vendor/mediapipe');
const bundle = (name: keyof typeof POSE_MODELS): Uint8Array => readFileSync(join(DIR, POSE_MODELS[name].file));
const sha256 = (b: Uint8Array): string => createHash('sha256').update(b).digest('hex');
const text = (b: Uint8Array | null): string => new TextDecoder('latin1').decode(b ?? new Uint8Array(0));
const equal = (a: Uint8Array, b: Uint8Array): boolean => a.length === b.length && a.every((v, i) => v === b[i]);

describe('the installed pose bundles', () => {
  it('are there with their pinned sha256', () => {
    for (const name of ['full', 'lite'] as const) expect(sha256(bundle(name)), name).toBe(POSE_MODELS[name].sha256);
  });

  it("lite: the full bundle's detector, and a smaller landmark network carrying the full one's metadata", () => {
    const full = unzipSync(bundle('full'));
    const lite = unzipSync(bundle('lite'));
    expect(Object.keys(lite)).toEqual(['pose_detector.tflite', 'pose_landmarks_detector.tflite']);
    expect(equal(lite['pose_detector.tflite']!, full['pose_detector.tflite']!)).toBe(true);
    const fullLm = full['pose_landmarks_detector.tflite']!;
    const liteLm = lite['pose_landmarks_detector.tflite']!;
    const metadata = tfliteMetadata(liteLm);
    expect(metadata).not.toBeNull();
    expect(equal(metadata!, tfliteMetadata(fullLm)!)).toBe(true);
    // The input normalization and output names MediaPipe Tasks reads are in it.
    expect(text(metadata)).toContain('Pose Landmark');
    expect(text(metadata)).toContain('world_landmarks');
    expect(liteLm.length).toBeLessThan(fullLm.length / 2);
  });

  it('lite: both files stored, each starting 16-byte aligned in the zip (MediaPipe reads them in place)', () => {
    const zip = bundle('lite');
    const view = new DataView(zip.buffer, zip.byteOffset, zip.byteLength);
    const starts: number[] = [];
    // Walk the local headers (signature PK\3\4): method, sizes, name and extra lengths.
    for (let at = 0; view.getUint32(at, true) === 0x04034b50; ) {
      expect(view.getUint16(at + 8, true), 'stored').toBe(0);
      const size = view.getUint32(at + 18, true);
      const data = at + 30 + view.getUint16(at + 26, true) + view.getUint16(at + 28, true);
      starts.push(data);
      at = data + size;
    }
    expect(starts).toHaveLength(2);
    for (const s of starts) expect(s % 16).toBe(0);
  });
});

describe('a pose model name from a URL, a stored preference or a select', () => {
  it('is one of the shipped models, exactly, or nothing', () => {
    for (const ok of ['full', 'lite']) expect(isPoseModelName(ok)).toBe(true);
    for (const bad of ['LITE', 'heavy', ' lite', '', null, undefined, 1, {}, ['lite']])
      expect(isPoseModelName(bad)).toBe(false);
  });
});

describe('TFLite metadata', () => {
  const model = unzipSync(bundle('full'))['pose_landmarks_detector.tflite']!;

  it('reads the named metadata buffers of a real model', () => {
    const names = tfliteMetadataNames(model);
    expect([...names.keys()]).toContain('TFLITE_METADATA');
    expect(text(tfliteMetadata(model))).toContain('Pose Landmark');
    expect(tfliteMetadata(model, 'no such entry')).toBeNull();
  });

  it('adds an entry and keeps every buffer and every other entry byte for byte', () => {
    const data = new TextEncoder().encode('hello, metadata');
    const out = withTfliteMetadata(model, 'decorum.test', data);
    expect(equal(tfliteMetadata(out, 'decorum.test')!, data)).toBe(true);
    const before = tfliteBuffers(model);
    const after = tfliteBuffers(out);
    expect(after).toHaveLength(before.length + 1);
    before.forEach((b, i) => expect(equal(after[i]!, b), `buffer ${i}`).toBe(true));
    // The weights keep the 16-byte alignment TFLite's builder gives them.
    const at16 = (b: Uint8Array, of: Uint8Array): number => (b.byteOffset - of.byteOffset) % 16;
    before.forEach((b, i) => expect(at16(after[i]!, out), `buffer ${i}`).toBe(at16(b, model)));
    expect(at16(after[before.length]!, out)).toBe(0);
    for (const [name, index] of tfliteMetadataNames(model)) {
      expect(tfliteMetadataNames(out).get(name), name).toBe(index);
      expect(equal(tfliteMetadata(out, name)!, before[index]!), name).toBe(true);
    }
  });

  it('replaces an entry of the same name, and the result reads as the input did otherwise', () => {
    const data = new Uint8Array([1, 2, 3]);
    const out = withTfliteMetadata(model, 'TFLITE_METADATA', data);
    expect(equal(tfliteMetadata(out)!, data)).toBe(true);
    expect(tfliteMetadataNames(out).size).toBe(tfliteMetadataNames(model).size);
    // Twice over: a model made by it is a model it reads.
    const again = withTfliteMetadata(out, 'TFLITE_METADATA', tfliteMetadata(model)!);
    expect(equal(tfliteMetadata(again)!, tfliteMetadata(model)!)).toBe(true);
  });

  it('refuses what is not a TFLite model', () => {
    expect(() => tfliteMetadata(new TextEncoder().encode('PK\u0003\u0004 a zip, not a model'))).toThrow(
      TfliteFormatError,
    );
    expect(() => withTfliteMetadata(new Uint8Array(4), 'x', new Uint8Array(1))).toThrow(/not a TFLite model/);
    // A root offset past the end.
    const bad = model.slice(0, 64);
    new DataView(bad.buffer).setUint32(0, 1 << 20, true);
    expect(() => tfliteBuffers(bad)).toThrow(/outside the model/);
  });
});
