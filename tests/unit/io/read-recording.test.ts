import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { detectFormat } from '../../../src/io/detect-format.js';
import { readRecordingFile } from '../../../src/io/node/read-recording-file.js';
import { readRecording } from '../../../src/io/read-recording.js';

const FIXTURES = new URL('../../fixtures/', import.meta.url);
const SAMPLES = new URL('../../../public/samples/labanotation/', import.meta.url);
const FILES: [URL, string][] = [
  [new URL('azure-two-bodies.json', FIXTURES), 'azure-json'],
  [new URL('ntu-S001C001P001R001A010.skeleton', FIXTURES), 'ntu-skeleton'],
  [new URL('ntu-crlf.skeleton', FIXTURES), 'ntu-skeleton'],
  [new URL('bvh-mixamo-cm.bvh', FIXTURES), 'bvh'],
  [new URL('Ges01_wavehand.csv', SAMPLES), 'kinectreader-csv'],
];

async function rejection(p: Promise<unknown>): Promise<DecorumError> {
  try {
    await p;
  } catch (e) {
    if (e instanceof DecorumError) return e;
    throw e;
  }
  throw new Error('expected a DecorumError');
}

describe('readRecording', () => {
  it('detects every format from the content, whatever the file is called', async () => {
    for (const [url, format] of FILES) {
      const rec = await readRecording({ name: 'upload.txt', data: readFileSync(url) });
      expect(rec.info.format).toBe(format);
      expect(rec.info.source).toBe('upload.txt');
    }
  });

  it('gives the same recording from a string, bytes, a ReadableStream and an async iterable', async () => {
    for (const [url] of FILES) {
      const bytes = new Uint8Array(readFileSync(url));
      const text = new TextDecoder().decode(bytes);
      const stream = new ReadableStream<Uint8Array>({
        start(c) {
          for (let i = 0; i < bytes.length; i += 4093) c.enqueue(bytes.slice(i, i + 4093));
          c.close();
        },
      });
      async function* pieces(): AsyncGenerator<Uint8Array> {
        for (let i = 0; i < bytes.length; i += 777) yield bytes.subarray(i, i + 777);
      }
      const base = await readRecording({ name: 'a', data: text });
      for (const data of [bytes, stream, pieces()]) {
        const rec = await readRecording({ name: 'a', data });
        expect(rec.positions).toEqual(base.positions);
        expect(rec.present).toEqual(base.present);
        expect(rec.info).toEqual(base.info);
      }
    }
  });

  it('decodes UTF-8 split between chunks and ignores a byte-order mark', async () => {
    const json = readFileSync(new URL('azure-two-bodies.json', FIXTURES), 'utf8').replace(
      '"fixture.mkv"',
      '"café—ünïcode.mkv"',
    );
    const bytes = new TextEncoder().encode('\uFEFF' + json);
    async function* oneByte(): AsyncGenerator<Uint8Array> {
      for (let i = 0; i < bytes.length; i += 1) yield bytes.subarray(i, i + 1);
    }
    const rec = await readRecording({ name: 'bom.json', data: oneByte() });
    expect(rec.info.format).toBe('azure-json');
    expect(rec.frameCount).toBe(4);
  });

  it('names the file when the format is unknown', async () => {
    const cases: [string | Uint8Array, RegExp][] = [
      ['', /^x: the file is empty$/],
      [
        new Uint8Array([0x1a, 0x45, 0xdf, 0xa3, 0x9f, 0x42, 0x86, 0x81, 0x01]),
        /^x: unknown format: the file is binary/,
      ],
      ['{"labels": []}', /^x: unknown format: JSON, but not Azure Kinect offline_processor output/],
      [
        'hello, world\n',
        /^x: unknown format: expected Azure Kinect offline_processor JSON, KinectReader CSV, NTU RGB\+D \.skeleton, BVH$/,
      ],
    ];
    for (const [data, message] of cases)
      expect((await rejection(readRecording({ name: 'x', data }))).message).toMatch(message);
  });

  it('releases a browser stream when it stops early on a bad file', async () => {
    const good = readFileSync(new URL('azure-two-bodies.json', FIXTURES), 'utf8');
    for (const text of ['not a recording', good.slice(0, 5000) + ']]]' + good.slice(5000)]) {
      const bytes = new TextEncoder().encode(text);
      let at = 0;
      const stream = new ReadableStream<Uint8Array>({
        // The text, then spaces forever: the stream never closes, only the reader letting go ends it.
        pull(c) {
          c.enqueue(at < bytes.length ? bytes.slice(at, (at += 1000)) : new Uint8Array(1000).fill(32));
        },
      });
      await rejection(readRecording({ name: 's', data: stream }));
      expect(stream.locked).toBe(false);
    }
  });

  it('detectFormat looks only at the start of the content', () => {
    expect(detectFormat('  \n{\n    "bone_list": [')).toBe('azure-json');
    expect(detectFormat('HIERARCHY\r\nROOT Hips')).toBe('bvh');
    expect(detectFormat('12\r\n0\r\n')).toBe('ntu-skeleton');
    expect(detectFormat('0\n')).toBe('ntu-skeleton');
    expect(detectFormat('1234,0.1,0.2,0.3,2,')).toBe('kinectreader-csv');
    expect(detectFormat('{"type": "FeatureCollection"}')).toBeNull();
  });
});

describe('readRecordingFile', () => {
  it('streams a file from disk', async () => {
    const rec = await readRecordingFile(new URL('Ges02_balancinghands.csv', SAMPLES).pathname);
    expect(rec.info.format).toBe('kinectreader-csv');
    expect(rec.frameCount).toBeGreaterThan(150);
  });

  it('fails with the path for a missing file or a directory', async () => {
    expect((await rejection(readRecordingFile('/no/such/file.json'))).message).toBe(
      '/no/such/file.json: cannot read the file (ENOENT)',
    );
    expect((await rejection(readRecordingFile(new URL('.', FIXTURES).pathname))).message).toMatch(/is a directory/);
  });
});

describe('browser safety', () => {
  it('imports node: modules only under src/io/node', () => {
    const dir = new URL('../../../src/io/', import.meta.url);
    const files = readdirSync(dir).filter((f) => f.endsWith('.ts'));
    expect(files.length).toBeGreaterThan(10);
    for (const f of files) expect(readFileSync(new URL(f, dir), 'utf8'), f).not.toMatch(/from ['"]node:|require\(/);
  });
});
