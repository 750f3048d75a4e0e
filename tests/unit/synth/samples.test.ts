import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { runCli } from '../../../src/cli/run.js';
import { J, JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { readAzureJsonText } from '../../../src/io/azure-json.js';
import { collectText, writeAzureJson } from '../../../src/io/azure-json-writer.js';
import { parseLabelFile } from '../../../src/labels/label-file.js';
import { parseSampleIndex } from '../../../src/app/open/sample-index.js';
import { generate } from '../../../src/synth/generate.js';
import { GENERATED_SAMPLES, LABANOTATION_SAMPLES, sampleFiles } from '../../../src/synth/samples.js';
import { roomToCamera } from '../../../src/synth/sensor.js';

const dir = mkdtempSync(join(tmpdir(), 'decorum-synth-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
const SAMPLES = new URL('../../../public/samples/', import.meta.url);

/** Runs the CLI in-process, capturing stdout. */
async function cli(argv: string[]): Promise<{ code: number; out: string; err: string }> {
  let out = '';
  let err = '';
  const o = process.stdout.write.bind(process.stdout);
  const e = process.stderr.write.bind(process.stderr);
  process.stdout.write = ((s: string) => ((out += s), true)) as typeof process.stdout.write;
  process.stderr.write = ((s: string) => ((err += s), true)) as typeof process.stderr.write;
  try {
    return { code: await runCli(argv), out, err };
  } finally {
    process.stdout.write = o;
    process.stderr.write = e;
  }
}

describe('synth: views and the Azure Kinect file', () => {
  it('the sensor view is the room seen by the camera, and the written file reads back to it within 1 mm', () => {
    const opts = { scenario: 'wave', seconds: 8, seed: 12, noise: false } as const;
    const room = generate(opts);
    const sensor = generate({ ...opts, view: 'sensor' });
    const cam = room.truth.camera;
    for (let f = 0; f < room.recording.frameCount; f += 7) {
      for (let j = 0; j < JOINT_COUNT; j++) {
        const k = (f * JOINT_COUNT + j) * 3;
        const c = roomToCamera(cam, [
          room.recording.positions[k]!,
          room.recording.positions[k + 1]!,
          room.recording.positions[k + 2]!,
        ]);
        for (let a = 0; a < 3; a++) expect(Math.abs(c[a]! - sensor.recording.positions[k + a]!)).toBeLessThan(1e-5);
      }
    }
    // The camera looks at the performer: the body is in front of the lens (camera z < 0 in the
    // reader's world, i.e. Azure z > 0) at the drawn distance.
    const z = -sensor.recording.positions[J.SpineBase * 3 + 2]!;
    expect(Math.abs(z - room.truth.placement.distance)).toBeLessThan(0.5);

    const text = collectText(writeAzureJson(sensor.recording, { pretty: false }));
    const back = readAzureJsonText(text, 'synth.json');
    expect(back.frameCount).toBe(sensor.recording.frameCount);
    let worst = 0;
    for (let k = 0; k < back.positions.length; k++)
      worst = Math.max(worst, Math.abs(back.positions[k]! - sensor.recording.positions[k]!));
    expect(worst).toBeLessThan(1e-3);
    // Azure camera space: +Y down, +Z away from the lens; the head is above (smaller y) the pelvis.
    const frame0 = JSON.parse(text).frames[0].bodies[0].joint_positions as number[][];
    expect(frame0[0]![2]).toBeGreaterThan(1000);
    expect(frame0[26]![1]).toBeLessThan(frame0[0]![1]!);
  });

  it('noise reaches the file: inferred joints as confidence_level 1 and frames with no body', () => {
    const sensor = generate({ scenario: 'arms-crossed', seconds: 60, seed: 3, view: 'sensor' });
    const doc = JSON.parse(collectText(writeAzureJson(sensor.recording, { pretty: false })));
    const levels = doc.frames.flatMap((f: { bodies: { confidence_level?: number[] }[] }) =>
      f.bodies.flatMap((b) => b.confidence_level ?? []),
    );
    expect(levels).toContain(1);
    expect(doc.frames.some((f: { num_bodies: number }) => f.num_bodies === 0)).toBe(true);
  });
});

describe('synth: CLI', () => {
  it('writes the recording and rec.labels.json, deterministic byte for byte', async () => {
    const a = join(dir, 'a.json');
    const b = join(dir, 'b.json');
    const r1 = await cli([
      'synth',
      '--scenario',
      'nose-scratch',
      '--seconds',
      '12',
      '--seed',
      '5',
      '-o',
      a,
      '--compact',
    ]);
    expect(r1.code, r1.err).toBe(0);
    const summary = JSON.parse(r1.out);
    expect(summary.frames).toBe(360);
    expect(summary.labelledFrames).toBeGreaterThan(0);
    expect(
      (await cli(['synth', '--scenario', 'nose-scratch', '--seconds', '12', '--seed', '5', '-o', b, '--compact'])).code,
    ).toBe(0);
    expect(readFileSync(a).equals(readFileSync(b))).toBe(true);
    expect(readFileSync(join(dir, 'a.labels.json'), 'utf8')).toBe(readFileSync(join(dir, 'b.labels.json'), 'utf8'));
    const labels = parseLabelFile(readFileSync(join(dir, 'a.labels.json'), 'utf8'));
    expect(labels.frameCount).toBe(360);
    expect(labels.segments.length).toBeGreaterThan(0);
    const rec = readAzureJsonText(readFileSync(a, 'utf8'), a);
    expect(rec.frameCount).toBe(360);
    // Pretty (offline_processor's own layout) is the default and reads back the same.
    const p = join(dir, 'p.json');
    expect((await cli(['synth', '--scenario', 'nose-scratch', '--seconds', '12', '--seed', '5', '-o', p])).code).toBe(
      0,
    );
    const pretty = readAzureJsonText(readFileSync(p, 'utf8'), p);
    expect(Buffer.from(pretty.positions.buffer).equals(Buffer.from(rec.positions.buffer))).toBe(true);
    expect(readFileSync(p, 'utf8')).toContain('\n        {\n');
  });

  it('lists the scenarios, and refuses bad usage with exit 2 and one line', async () => {
    const list = await cli(['synth', '--list']);
    expect(list.code).toBe(0);
    for (const name of ['idle', 'bow-30', 'nose-scratch', 'cross-legs', 'day', 'receptionist'])
      expect(list.out).toMatch(new RegExp(`^${name} `, 'm'));
    const bad = [
      ['synth', '--scenario', 'nope', '-o', join(dir, 'x.json')],
      ['synth', '--scenario', 'idle', '--seconds', 'ten', '-o', join(dir, 'x.json')],
      ['synth', '--scenario', 'idle'],
      ['synth', '--scenario', 'idle', '-o', join(dir, 'x.txt')],
      ['synth', '--scenario', 'idle', '--hand', 'middle', '-o', join(dir, 'x.json')],
      ['synth', '--scenario', 'nose-scratch', '--seed', '5', '--seconds', '12', '-o', join(dir, 'a.json')],
    ];
    for (const argv of bad) {
      const r = await cli(argv);
      expect(r.code, argv.join(' ')).toBe(2);
      expect(r.err.trim().split('\n')).toHaveLength(1);
    }
  });
});

describe('synth: built-in samples', () => {
  it('index.json lists every generated sample and every real recording, with the licence, and the app reads it', () => {
    const text = readFileSync(new URL('index.json', SAMPLES), 'utf8');
    const entries = parseSampleIndex(text);
    const raw = JSON.parse(text).samples as Record<string, unknown>[];
    expect(entries.filter((e) => e.default).map((e) => e.id)).toEqual(['receptionist']);
    for (const s of GENERATED_SAMPLES) {
      const e = raw.find((x) => x.id === s.id)!;
      expect(readFileSync(new URL(e.file as string, SAMPLES)).length).toBeGreaterThan(0);
      parseLabelFile(readFileSync(new URL(e.labels as string, SAMPLES), 'utf8'));
    }
    const csvs = readdirSync(new URL('labanotation/', SAMPLES))
      .filter((f) => f.endsWith('.csv'))
      .sort();
    expect(LABANOTATION_SAMPLES.map((s) => s.file).sort()).toEqual(csvs);
    for (const f of csvs) {
      const e = raw.find((x) => x.file === `labanotation/${f}`)!;
      expect(e.licence).toBe('MIT');
      expect(readFileSync(new URL(e.licenceFile as string, SAMPLES), 'utf8')).toContain('MIT License');
    }
    for (const e of entries) expect(readFileSync(new URL(e.file, SAMPLES)).length).toBeGreaterThan(0);
  });

  it('the committed files are what the generator makes now (run `decorum synth --samples` after changing it)', () => {
    for (const f of sampleFiles()) {
      const committed = readFileSync(new URL(f.path, SAMPLES), 'utf8');
      expect(committed === f.text, `${f.path} is stale`).toBe(true);
    }
  });

  it('the default sample has the right-hand nose scratch at about 12-16 s between appropriate motion, and stays small', () => {
    const labels = parseLabelFile(readFileSync(new URL('generated/receptionist.labels.json', SAMPLES), 'utf8'));
    const scratch = labels.segments.find((s) => s.note?.startsWith('nose scratching'))!;
    expect(scratch.parts).toEqual(['right_arm']);
    expect(scratch.start / 30).toBeGreaterThan(11.5);
    expect(scratch.end / 30).toBeLessThan(16.5);
    expect(labels.segments.length).toBe(2);
    expect(readFileSync(new URL('generated/receptionist.json', SAMPLES)).length).toBeLessThan(4_000_000);
  });
});
