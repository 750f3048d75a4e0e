import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { inProcess } from '../cli-in-process.js';
import type { Recording } from '../../../../src/core/recording/recording.js';
import { collectText, writeAzureJson } from '../../../../src/io/azure-json-writer.js';
import { readRecordingFile } from '../../../../src/io/node/read-recording-file.js';

const ROOT = new URL('../../../../', import.meta.url).pathname;
const FIXTURES = join(ROOT, 'tests/fixtures');
const SAMPLES = join(ROOT, 'public/samples/labanotation');
const dir = mkdtempSync(join(tmpdir(), 'decorum-cli-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

/** Runs the CLI as users do: npx tsx src/cli/decorum.ts ... */
function cli(...args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  return new Promise((resolve, reject) => {
    const p = spawn('npx', ['tsx', 'src/cli/decorum.ts', ...args], { cwd: ROOT });
    let stdout = '';
    let stderr = '';
    p.stdout.on('data', (d: Buffer) => (stdout += d));
    p.stderr.on('data', (d: Buffer) => (stderr += d));
    p.on('error', reject);
    p.on('close', (code) => resolve({ code: code ?? -1, stdout, stderr }));
  });
}

/** Spawning tsx takes seconds on a loaded machine. */
const SLOW = { timeout: 180_000 };

function maxDifference(a: Recording, b: Recording): number {
  expect(b.frameCount).toBe(a.frameCount);
  let worst = 0;
  for (let f = 0; f < a.frameCount; f++) {
    if (!a.present[f]) continue;
    expect(b.present[f]).toBe(1);
    for (let i = f * 75; i < f * 75 + 75; i++) worst = Math.max(worst, Math.abs(a.positions[i]! - b.positions[i]!));
  }
  return worst;
}

describe('decorum inspect', () => {
  it('prints one JSON object describing the recording', SLOW, async () => {
    const r = await cli('inspect', join(FIXTURES, 'azure-two-bodies.json'));
    expect(r.code).toBe(0);
    expect(r.stdout.trim().split('\n').length).toBe(1);
    expect(JSON.parse(r.stdout)).toEqual({
      file: join(FIXTURES, 'azure-two-bodies.json'),
      format: 'azure-json',
      frames: 4,
      fps: 30,
      duration_s: 0.133,
      source_fps: 30,
      bodies_seen: ['1', '7'],
      body_chosen: '7',
      frames_without_body: 0,
      resampled: false,
      warnings: [
        '2 bodies seen: 1 (4 frames), 7 (4 frames); kept body 7 (the most moving of those tracked at least half as long as the longest); the others are ignored',
      ],
    });
  });

  it('exits 2 with a one-line error for bad input and bad usage', SLOW, async () => {
    const truncated = join(dir, 'truncated.json');
    const text = readFileSync(join(FIXTURES, 'azure-two-bodies.json'), 'utf8');
    writeFileSync(truncated, text.slice(0, text.length >> 1));
    const bad = await cli('inspect', truncated);
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(
      new RegExp(`^decorum inspect: ${truncated}, line \\d+, frame \\d: truncated JSON[^\\n]*\\n$`),
    );
    expect(bad.stdout).toBe('');
    const usage = await cli('inspect');
    expect(usage).toMatchObject({
      code: 2,
      stdout: '',
      stderr: 'decorum inspect: inspect takes exactly one file (see --help)\n',
    });
  });

  it('answers --help and names a missing file', async () => {
    const help = await inProcess('inspect', '--help');
    expect(help.code).toBe(0);
    expect(help.stdout).toMatch(/^decorum inspect <file>/);
    const missing = await inProcess('inspect', join(dir, 'nope.bvh'));
    expect(missing.code).toBe(2);
    expect(missing.stderr).toMatch(/^decorum inspect: .*nope\.bvh: cannot read the file \(ENOENT\)\n$/);
  });
});

describe('decorum convert', () => {
  it('round-trips Azure JSON -> BVH -> Azure JSON within 1 mm', SLOW, async () => {
    const input = join(FIXTURES, 'azure-two-bodies.json');
    const bvh = join(dir, 'two.bvh');
    const back = join(dir, 'two-back.json');
    const a = await cli('convert', input, '-o', bvh);
    expect(a.code, a.stderr).toBe(0);
    expect(a.stdout).toMatch(/^wrote .*two\.bvh \(BVH, 4 frames\)\n$/);
    const b = await cli('convert', bvh, '-o', back);
    expect(b.code, b.stderr).toBe(0);
    const original = await readRecordingFile(input);
    expect((await readRecordingFile(back)).info.format).toBe('azure-json');
    expect(maxDifference(original, await readRecordingFile(bvh))).toBeLessThan(1e-3);
    expect(maxDifference(original, await readRecordingFile(back))).toBeLessThan(1e-3);
  });

  it('round-trips a real recording (bones that stretch) the same way', async () => {
    const real = await readRecordingFile(join(SAMPLES, 'Ges05_demopoint.csv'));
    const azure = join(dir, 'demopoint.json');
    writeFileSync(azure, collectText(writeAzureJson(real)));
    expect((await inProcess('convert', azure, '-o', join(dir, 'demopoint.bvh'))).code).toBe(0);
    expect((await inProcess('convert', join(dir, 'demopoint.bvh'), '-o', join(dir, 'demopoint-back.json'))).code).toBe(
      0,
    );
    const original = await readRecordingFile(azure);
    expect(maxDifference(original, await readRecordingFile(join(dir, 'demopoint-back.json')))).toBeLessThan(1e-3);
  });

  it('writes KinectReader CSV', async () => {
    const out = join(dir, 'two.csv');
    const r = await inProcess('convert', join(FIXTURES, 'azure-two-bodies.json'), '-o', out);
    expect(r.code, r.stderr).toBe(0);
    const rec = await readRecordingFile(out);
    expect(rec.info.format).toBe('kinectreader-csv');
    expect(maxDifference(await readRecordingFile(join(FIXTURES, 'azure-two-bodies.json')), rec)).toBeLessThan(1e-4);
  });

  it('exits 2 for a bad output name (process)', SLOW, async () => {
    const r = await cli('convert', join(FIXTURES, 'bvh-mixamo-cm.bvh'), '-o', join(dir, 'x.txt'));
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(
      /^decorum convert: cannot write .*x\.txt": the extension must be one of \.json, \.bvh, \.csv\n$/,
    );
  });

  it('exits 2 for bad usage and bad input without touching existing files', async () => {
    const keep = join(dir, 'keep.bvh');
    writeFileSync(keep, 'precious');
    const fixture = join(FIXTURES, 'ntu-S001C001P001R001A010.skeleton');
    const truncated = join(dir, 'cut.skeleton');
    writeFileSync(truncated, readFileSync(fixture, 'utf8').slice(0, 2000));
    const noOut = await inProcess('convert', fixture);
    expect(noOut).toMatchObject({ code: 2, stderr: 'decorum convert: convert needs -o <out.json|out.bvh|out.csv>\n' });
    const exists = await inProcess('convert', fixture, '-o', keep);
    expect(exists.code).toBe(2);
    expect(exists.stderr).toMatch(/keep\.bvh" exists \(use --force to replace it\)\n$/);
    expect(readFileSync(keep, 'utf8')).toBe('precious');
    const self = join(dir, 'self.bvh');
    writeFileSync(self, readFileSync(join(FIXTURES, 'bvh-mixamo-cm.bvh')));
    const same = await inProcess('convert', self, '-o', self, '--force');
    expect(same).toMatchObject({ code: 2, stderr: 'decorum convert: the output is the input file\n' });
    const badInput = await inProcess('convert', truncated, '-o', join(dir, 'never.bvh'));
    expect(badInput.code).toBe(2);
    expect(badInput.stderr).toMatch(/^decorum convert: .*cut\.skeleton, line \d+, frame 0: truncated[^\n]*\n$/);
    expect(existsSync(join(dir, 'never.bvh'))).toBe(false);
    const forced = await inProcess('convert', fixture, '-o', keep, '--force');
    expect(forced.code).toBe(0);
    expect(readFileSync(keep, 'utf8')).toMatch(/^HIERARCHY/);
    const help = await inProcess('convert', '--help');
    expect(help.code).toBe(0);
    expect(help.stdout).toMatch(/--force/);
  });
});
