import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it, vi } from 'vitest';
import { availableParallelism } from 'node:os';
import { threadsFor } from '../../../../src/cli/commands/score-command.js';
import { runCli } from '../../../../src/cli/run.js';
import { readRecordingFile } from '../../../../src/io/node/read-recording-file.js';
import { FEATURE_SIZE, J, PART_JOINTS, PART_NAMES } from '../../../../src/core/skeleton/joints.js';
import { loadModels } from '../../../../src/models/load.js';
import { REPO_MODELS_DIR, fsModelSource } from '../../../../src/models/node/fs-source.js';
import { type FrameOutput, scoreRecording } from '../../../../src/pipeline/index.js';
import { validateSettings } from '../../../../src/pipeline/settings.js';
import { featuresOf, jointStep } from '../../pipeline/pipeline-fixtures.js';

const DIR = process.env.DECORUM_MODELS ?? REPO_MODELS_DIR;
const SAMPLE = new URL('../../../../public/samples/generated/nose-scratch-left.json', import.meta.url).pathname;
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
    // Worker threads pay from about 5 minutes of recording on: shorter ones score in this thread.
    expect(threadsFor(600)).toBe(1);
    expect(threadsFor(9000)).toBe(availableParallelism());
    for (const n of ['0', '1.5', '65', 'many']) {
      const t = await cli(['score', SAMPLE, '--threads', n]);
      expect(t.code).toBe(2);
      expect(t.err).toMatch(/--threads must be a (whole )?number/);
    }
  });
});

// The committed models are always there: missing ones fail, never skip.
describe('decorum score and convert --motion composed (trained models)', () => {
  it('writes the per-frame JSON of the issue, streamed, with a summary', async () => {
    const out = join(tmp, 'scores.json');
    expect((await cli(['score', SAMPLE, '--models', DIR, '--method', 'both', '-o', out])).code).toBe(0);
    const doc = JSON.parse(readFileSync(out, 'utf8'));
    const rec = await readRecordingFile(SAMPLE);
    expect(doc.fps).toBe(30);
    expect(doc.method).toBe('both');
    const card = JSON.parse(readFileSync(join(DIR, 'model-card.json'), 'utf8')) as {
      thresholds: { lookaheadFrames?: number };
    };
    expect(doc.lookahead).toBe(card.thresholds.lookaheadFrames ?? 0);
    expect(doc.frames).toHaveLength(rec.frameCount);
    const f = doc.frames.find((x: { present: boolean }) => x.present);
    expect(Object.keys(f)).toEqual([
      'i',
      'present',
      'idle',
      'scores',
      'baselineScores',
      'flaggedJoints',
      'flaggedParts',
      'flaggedBy',
      'segment',
      'root',
      'features',
    ]);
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

  it('writes the same bytes on worker threads as in one thread', async () => {
    const runs: Buffer[] = [];
    for (const threads of ['1', '2', '3']) {
      const out = join(tmp, `threads-${threads}.json`);
      const r = await cli(['score', SAMPLE, '--models', DIR, '--method', 'both', '--threads', threads, '-o', out]);
      // No word of falling back to one thread: the workers ran.
      expect(r).toEqual({ code: 0, err: `wrote ${out} (600 frames)\n` });
      runs.push(readFileSync(out));
    }
    expect(runs[0]!.length).toBeGreaterThan(100_000);
    expect(runs[1]!.equals(runs[0]!)).toBe(true);
    expect(runs[2]!.equals(runs[0]!)).toBe(true);
  });

  it('convert --motion composed writes the corrected motion as BVH', async () => {
    const out = join(tmp, 'composed.bvh');
    expect((await cli(['convert', SAMPLE, '--motion', 'composed', '--models', DIR, '-o', out])).code).toBe(0);
    const back = await readRecordingFile(out);
    const rec = await readRecordingFile(SAMPLE);
    expect(back.frameCount).toBe(rec.frameCount);
    // Idle motion fills the frames without a body: the corrected motion has a body in every frame.
    expect(Array.from(back.present).every((p) => p === 1)).toBe(true);

    // Where the scratching left arm is flagged, its rotations in the file are the library segment's (the
    // frame the pipeline showed), not the input's; elsewhere every arm is the input's. The same run in
    // process gives the flags and segment frames; the joints compared have settled (no blend offset).
    const m = await loadModels(fsModelSource(DIR));
    const { frames } = await scoreRecording(rec, m, validateSettings({ method: 'proposed' }));
    const input = featuresOf(rec);
    const file = featuresOf(back);
    const LEFT = PART_NAMES.indexOf('left_arm');
    const upper = [J.ElbowLeft, J.WristLeft]; // the upper arm and forearm bones
    const settled = (f: FrameOutput, js: readonly number[]): boolean => js.every((j) => f.offsets[j]! < 0.01);
    const toSegment: number[] = [];
    const toInput: number[] = [];
    const live: number[] = [];
    for (const f of frames) {
      const o = f.i * FEATURE_SIZE;
      if (f.present && f.partFlags[LEFT] && settled(f, upper)) {
        const seg = m.library.segments[f.segment!.index]!;
        for (const j of upper) {
          toSegment.push(jointStep(file, seg.frames, j, o, f.segment!.tau * FEATURE_SIZE));
          toInput.push(jointStep(file, input, j, o, o));
        }
      } else if (
        f.present &&
        !f.idle &&
        f.flaggedParts.length === 0 &&
        settled(f, PART_JOINTS.left_arm.concat(PART_JOINTS.right_arm))
      ) {
        for (const j of [...PART_JOINTS.left_arm, ...PART_JOINTS.right_arm]) live.push(jointStep(file, input, j, o, o));
      }
    }
    // Both scratches (frames 70-206 and 489-570) are flagged and settled for most of their length (the
    // first one's blend in goes at the library's own pace: it is in the first 10 s, joint-sources.ts).
    expect(toSegment.length / upper.length).toBeGreaterThan((137 + 82) / 2);
    expect(live.length).toBeGreaterThan(200);
    const median = (xs: number[]): number => [...xs].sort((a, b) => a - b)[xs.length >> 1]!;
    // The BVH round trip (FK, Euler angles, the reader's joint definition) keeps a rotation within ~0.03 rad.
    expect(Math.max(...toSegment)).toBeLessThan(0.05);
    expect(median(toInput)).toBeGreaterThan(0.5);
    expect(Math.max(...live)).toBeLessThan(0.05);
  });
});
