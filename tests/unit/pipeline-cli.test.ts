import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it, vi } from 'vitest';
import { runCli } from '../../src/cli/run.js';
import { readRecordingFile } from '../../src/io/node/read-recording-file.js';
import { REPO_MODELS_DIR } from '../../src/models/node/fs-source.js';

const DIR = process.env.DECORUM_MODELS ?? REPO_MODELS_DIR;
const HAVE_MODELS = existsSync(`${DIR.replace(/\/?$/, '/')}model-card.json`);
const SAMPLE = new URL('../../public/samples/generated/nose-scratch-left.json', import.meta.url).pathname;
const tmp = mkdtempSync(join(tmpdir(), 'decorum-score-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));

/** Runs the CLI, capturing stderr. */
async function cli(argv: string[]): Promise<{ code: number; err: string }> {
  let err = '';
  const spy = vi.spyOn(process.stderr, 'write').mockImplementation((s: string | Uint8Array) => {
    err += String(s);
    return true;
  });
  try {
    return { code: await runCli(argv), err };
  } finally {
    spy.mockRestore();
  }
}

describe('decorum score: usage', () => {
  it('exits 2 with one line for bad usage', async () => {
    const bad = await cli(['score', SAMPLE, '--method', 'magic']);
    expect(bad.code).toBe(2);
    expect(bad.err).toMatch(/^decorum score: --method must be one of proposed, baseline, both/);
    expect((await cli(['score'])).code).toBe(2);
    expect((await cli(['score', SAMPLE, '--colour', 'red'])).code).toBe(2);
    const settings = join(tmp, 'bad-settings.json');
    writeFileSync(settings, '{"minDwellFrames": -3}');
    const s = await cli(['score', SAMPLE, '--settings', settings]);
    expect(s.code).toBe(2);
    expect(s.err).toMatch(/field "minDwellFrames"/);
  });
});

describe.skipIf(!HAVE_MODELS)('decorum score and convert --motion composed (trained models)', () => {
  it('writes the per-frame JSON of the issue, streamed, with a summary', async () => {
    const out = join(tmp, 'scores.json');
    expect((await cli(['score', SAMPLE, '--models', DIR, '--method', 'both', '-o', out])).code).toBe(0);
    const doc = JSON.parse(readFileSync(out, 'utf8'));
    const rec = await readRecordingFile(SAMPLE);
    expect(doc.fps).toBe(30);
    expect(doc.method).toBe('both');
    const card = JSON.parse(readFileSync(join(DIR, 'model-card.json'), 'utf8')) as { thresholds: { lookaheadFrames?: number } };
    expect(doc.lookahead).toBe(card.thresholds.lookaheadFrames ?? 0);
    expect(doc.frames).toHaveLength(rec.frameCount);
    const f = doc.frames.find((x: { present: boolean }) => x.present);
    expect(Object.keys(f)).toEqual(['i', 'present', 'idle', 'scores', 'baselineScores', 'flaggedJoints', 'flaggedParts', 'flaggedBy', 'segment', 'root', 'features']);
    expect(f.scores).toHaveLength(25);
    expect(f.features).toHaveLength(75);
    expect(doc.summary.frames).toBe(rec.frameCount);
    const flagged = doc.frames.filter((x: { flaggedParts: string[] }) => x.flaggedParts.length).length;
    expect(doc.summary.flagged).toBe(flagged);
    // Refuses to overwrite without --force; --no-pose leaves the pose out.
    expect((await cli(['score', SAMPLE, '--models', DIR, '-o', out])).code).toBe(2);
    expect((await cli(['score', SAMPLE, '--models', DIR, '-o', out, '--force', '--no-pose'])).code).toBe(0);
    const lean = JSON.parse(readFileSync(out, 'utf8'));
    expect(lean.frames[0].features).toBeUndefined();
  });

  it('convert --motion composed writes the corrected motion as BVH', async () => {
    const out = join(tmp, 'composed.bvh');
    expect((await cli(['convert', SAMPLE, '--motion', 'composed', '--models', DIR, '-o', out])).code).toBe(0);
    const back = await readRecordingFile(out);
    const rec = await readRecordingFile(SAMPLE);
    expect(back.frameCount).toBe(rec.frameCount);
    // Idle motion fills the frames without a body: the corrected motion has a body in every frame.
    expect(Array.from(back.present).every((p) => p === 1)).toBe(true);
  });
});
