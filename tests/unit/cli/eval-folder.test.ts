import { spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inProcess } from './cli-in-process.js';
import { flaggedShare, summarizeFlaggedShares } from '../../../src/eval/flagged-share.js';
import { readRecordingFile } from '../../../src/io/node/read-recording-file.js';
import { asWebcam } from '../../../src/io/source-views/index.js';
import { loadModels } from '../../../src/models/load.js';
import { fsModelSource, REPO_MODELS_DIR } from '../../../src/models/node/fs-source.js';
import type { Models } from '../../../src/models/model-types.js';
import { scoreRecording } from '../../../src/pipeline/index.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';

const ROOT = new URL('../../../', import.meta.url).pathname;
const SAMPLES = join(ROOT, 'public/samples/labanotation');
const WAVE = join(SAMPLES, 'Ges01_wavehand.csv');
// The committed models are always there: missing ones fail, never skip.

const dir = mkdtempSync(join(tmpdir(), 'decorum-eval-folder-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('decorum convert --as', () => {
  it('writes the webcam view as Azure JSON that inspect reads, the same motion as asWebcam', async () => {
    const out = join(dir, 'wave-webcam.json');
    const r = await inProcess('convert', WAVE, '--as', 'webcam', '-o', out);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stdout).toMatch(/^wrote .*wave-webcam\.json \(Azure Kinect offline_processor JSON, 156 frames\)\n$/);
    const i = await inProcess('inspect', out);
    expect(i.code, i.stderr).toBe(0);
    expect(JSON.parse(i.stdout)).toMatchObject({ format: 'azure-json', frames: 156, fps: 30, frames_without_body: 0 });
    const back = await readRecordingFile(out);
    const want = asWebcam(await readRecordingFile(WAVE));
    let worst = 0;
    for (const j of [4, 5, 6, 12, 13, 14]) {
      for (let f = 0; f < 156; f++)
        for (let k = 0; k < 3; k++)
          worst = Math.max(
            worst,
            Math.abs(back.positions[(f * 25 + j) * 3 + k]! - want.positions[(f * 25 + j) * 3 + k]!),
          );
    }
    expect(worst).toBeLessThan(1e-5);
  });

  it('writes every view with any writer, and the depth noise changes the file', async () => {
    for (const [view, ext] of [
      ['bvh', 'bvh'],
      ['azure', 'csv'],
      ['kinect2', 'json'],
      ['kinect1', 'json'],
    ] as const) {
      const out = join(dir, `wave-${view}.${ext}`);
      const r = await inProcess('convert', WAVE, '--as', view, '-o', out);
      expect(r.code, `${view}: ${r.stderr}`).toBe(0);
      expect((await readRecordingFile(out)).frameCount, view).toBe(156);
    }
    const a = join(dir, 'noisy-a.csv');
    const b = join(dir, 'noisy-b.csv');
    expect((await inProcess('convert', WAVE, '--as', 'webcam', '--depth-noise', '0.03', '-o', a)).code).toBe(0);
    expect((await inProcess('convert', WAVE, '--as', 'webcam', '--depth-noise', '0.03', '-o', b)).code).toBe(0);
    const noisy = await readRecordingFile(a);
    expect(noisy.positions).toEqual((await readRecordingFile(b)).positions);
    expect(noisy.positions).not.toEqual((await readRecordingFile(join(dir, 'wave-webcam.json'))).positions);
  });

  it('exits 2 with one line for bad --as / --depth-noise', async () => {
    const cases: [string[], RegExp][] = [
      [['--as', 'kinect3'], /--as must be one of webcam, azure, kinect2, bvh, kinect1, got "kinect3"/],
      [['--as', 'bvh', '--depth-noise', '0.03'], /--depth-noise is for the webcam view \(--as webcam\)/],
      [['--depth-noise', '0.03'], /--depth-noise is for the webcam view/],
      [['--as', 'webcam', '--depth-noise', '-1'], /--depth-noise must be metres between 0 and 1, got "-1"/],
      [['--as', 'webcam', '--depth-noise', 'lots'], /--depth-noise must be metres between 0 and 1, got "lots"/],
    ];
    for (const [args, re] of cases) {
      const r = await inProcess('convert', WAVE, ...args, '-o', join(dir, 'never.json'));
      expect(r.code, args.join(' ')).toBe(2);
      expect(r.stderr).toMatch(/^decorum convert: [^\n]+\n$/);
      expect(r.stderr).toMatch(re);
      expect(existsSync(join(dir, 'never.json'))).toBe(false);
    }
    const help = await inProcess('convert', '--help');
    expect(help.stdout).toMatch(/--as webcam\|azure\|kinect2\|bvh\|kinect1/);
  });
});

describe('decorum eval <folder>: usage', () => {
  it('refuses label flags for a folder and --as for a file', async () => {
    const folder = mkdtempSync(join(dir, 'usage-'));
    const a = await inProcess('eval', folder, '--labels', 'x.json');
    expect(a.code).toBe(2);
    expect(a.stderr).toMatch(/^decorum eval: --labels is for one recording; a folder is evaluated without labels/);
    const b = await inProcess('eval', WAVE, '--as', 'webcam', '--labels', 'x.json');
    expect(b.code).toBe(2);
    expect(b.stderr).toMatch(/^decorum eval: --as is for a folder/);
    const c = await inProcess('eval', folder, '--as', 'webcam,mocap');
    expect(c.code).toBe(2);
    expect(c.stderr).toMatch(/--as must be all or one or more of webcam, azure, kinect2, bvh, kinect1, got "mocap"/);
    const d = await inProcess('eval', folder, '--method', 'rules');
    expect(d.code).toBe(2);
    expect(d.stderr).toMatch(/--method must be one of proposed, baseline, both/);
  });
});

describe('decorum eval <folder>: against the committed models', () => {
  let models: Models;
  const folder = join(dir, 'takes');
  beforeAll(async () => {
    models = await loadModels(fsModelSource(REPO_MODELS_DIR));
    mkdirSync(join(folder, 'day2'), { recursive: true });
    copyFileSync(WAVE, join(folder, 'wave.csv'));
    copyFileSync(join(SAMPLES, 'Ges04_comehere.csv'), join(folder, 'day2', 'comehere.csv'));
    writeFileSync(join(folder, 'broken.json'), '{"frames": [{"timestamp_usec": 0, "bodies": [');
    writeFileSync(join(folder, 'wave.labels.json'), '{"version":1,"frameCount":156,"fps":30,"segments":[]}');
    writeFileSync(
      join(folder, 'day2', 'comehere-labels.csv'),
      'frame,time,label,parts,annotator,note\n0,0,appropriate,,,\n',
    );
    writeFileSync(join(folder, 'notes.txt'), 'recorded on monday\n');
  });

  it('prints one JSON object: every recording as-is, every broken file with its error', async () => {
    const r = await inProcess('eval', folder);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stdout.trim().split('\n')).toHaveLength(1);
    const out = JSON.parse(r.stdout);
    expect(out.views).toEqual(['as-is']);
    expect(out.method).toBe('proposed');
    expect(out.recordings.map((x: { file: string }) => x.file)).toEqual(['day2/comehere.csv', 'wave.csv']);
    expect(out.skipped).toEqual(['day2/comehere-labels.csv', 'wave.labels.json']);
    expect(out.errors.map((e: { file: string }) => e.file)).toEqual(['broken.json', 'notes.txt']);
    expect(out.errors[0].error).toMatch(/broken\.json.*truncated JSON/);
    expect(out.errors[1].error).toMatch(/notes\.txt/);

    // The counts are the pipeline's own: scoreRecording's summary with the default settings.
    for (const [file, frames] of [
      ['wave.csv', 156],
      ['day2/comehere.csv', 177],
    ] as const) {
      const entry = out.recordings.find((x: { file: string }) => x.file === file);
      const { summary } = await scoreRecording(
        await readRecordingFile(join(folder, file)),
        models,
        DEFAULT_SETTINGS,
        () => {},
      );
      expect(entry.format).toBe('kinectreader-csv');
      expect(entry.views['as-is']).toMatchObject({
        frames,
        present: summary.present,
        flagged: summary.flagged,
        parts: summary.parts,
      });
      expect(entry.views['as-is'].share).toBeCloseTo(summary.flagged / summary.present, 12);
      expect(entry.views['as-is'].topJoints.length).toBeLessThanOrEqual(5);
    }
    const shares = out.recordings.map((x: { views: { 'as-is': { share: number } } }) => x.views['as-is'].share);
    expect(out.summary['as-is'].recordings).toBe(2);
    expect(out.summary['as-is'].meanShare).toBeCloseTo((shares[0] + shares[1]) / 2, 12);
    expect(out.summary['as-is'].frames).toBe(333);
  });

  it('with --as, scores each view of each recording, the same numbers as flaggedShare', async () => {
    const r = await inProcess('eval', folder, '--as', 'webcam,bvh', '--depth-noise', '0.02');
    expect(r.code, r.stderr).toBe(0);
    const out = JSON.parse(r.stdout);
    expect(out.views).toEqual(['as-is', 'webcam', 'bvh']);
    expect(Object.keys(out.summary)).toEqual(['as-is', 'webcam', 'bvh']);
    const rec = await readRecordingFile(join(folder, 'wave.csv'));
    const want = await flaggedShare(asWebcam(rec, { depthNoise: 0.02 }), models);
    const got = out.recordings.find((x: { file: string }) => x.file === 'wave.csv').views.webcam;
    expect(got).toEqual({
      frames: want.frames,
      present: want.present,
      flagged: want.flagged,
      share: want.share,
      parts: want.parts,
      topJoints: want.joints.slice(0, 5),
    });
    for (const x of out.recordings)
      for (const v of out.views) expect(x.views[v].frames).toBe(x.file === 'wave.csv' ? 156 : 177);
  });
});

describe('flaggedShare', () => {
  it('counts replaced frames, parts and joints frame by frame', async () => {
    const models = await loadModels(fsModelSource(REPO_MODELS_DIR));
    const rec = await readRecordingFile(join(SAMPLES, 'Ges04_comehere.csv'));
    const { frames } = await scoreRecording(rec, models, DEFAULT_SETTINGS);
    const s = await flaggedShare(rec, models);
    expect(s.frames).toBe(177);
    expect(s.present).toBe(frames.filter((f) => f.present).length);
    expect(s.flagged).toBe(frames.filter((f) => f.flaggedParts.length > 0).length);
    expect(s.parts.left_arm).toBe(frames.filter((f) => f.flaggedParts.includes('left_arm')).length);
    const counts = new Map<string, number>();
    for (const f of frames) for (const j of f.flaggedJoints) counts.set(String(j), (counts.get(String(j)) ?? 0) + 1);
    expect(s.joints.reduce((a, c) => a + c.frames, 0)).toBe([...counts.values()].reduce((a, c) => a + c, 0));
    for (let k = 1; k < s.joints.length; k++)
      expect(s.joints[k - 1]!.frames).toBeGreaterThanOrEqual(s.joints[k]!.frames);
    const sum = summarizeFlaggedShares([s, { ...s, present: 0, flagged: 0, share: null }]);
    expect(sum).toMatchObject({
      recordings: 1,
      meanShare: s.share,
      frames: 354,
      present: s.present,
      flagged: s.flagged,
      pooledShare: s.share,
    });
  });
});

describe('decorum eval <folder> (the real CLI process)', () => {
  it('runs from npx tsx as users do', () => {
    const folder = mkdtempSync(join(dir, 'proc-'));
    copyFileSync(WAVE, join(folder, 'wave.csv'));
    writeFileSync(join(folder, 'half.bvh'), 'HIERARCHY\nROOT Hips\n{\n');
    const r = spawnSync('npx', ['tsx', 'src/cli/decorum.ts', 'eval', folder, '--as', 'kinect2'], {
      cwd: ROOT,
      encoding: 'utf8',
    });
    expect(r.status, r.stderr).toBe(0);
    const out = JSON.parse(r.stdout);
    expect(out.recordings).toHaveLength(1);
    expect(out.recordings[0].views.kinect2.frames).toBe(156);
    expect(out.errors).toEqual([{ file: 'half.bvh', error: expect.stringMatching(/half\.bvh.*truncated/) }]);
  }, 180_000);
});
