import { spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';
import { readRecordingFile } from '../../../../src/io/node/read-recording-file.js';
import { DEFAULT_SETTINGS } from '../../../../src/pipeline/settings.js';
import { decodeLink, encodeSourceLink } from '../../../../src/share/link.js';
import { recordingFromLink } from '../../../../src/share/node/open-link.js';

/** The real CLI (tsx src/cli/decorum.ts) as a user runs it. */
const root = new URL('../../../..', import.meta.url).pathname;
const SAMPLE = 'public/samples/labanotation/Ges01_wavehand.csv';
function cli(...args: string[]): { code: number; out: string; err: string } {
  const r = spawnSync('npx', ['tsx', 'src/cli/decorum.ts', ...args], {
    cwd: root,
    encoding: 'utf8',
    maxBuffer: 64 * 1024 * 1024,
  });
  return { code: r.status ?? -1, out: r.stdout, err: r.stderr };
}

describe('decorum link', () => {
  it('prints a fragment for the chosen clip that decodes to it, with the settings and playhead', () => {
    const r = cli('link', SAMPLE, '--start', '1', '--end', '4', '--playhead', '2', '--method', 'baseline');
    expect(r.code).toBe(0);
    const fragment = r.out.trim();
    expect(fragment).toMatch(/^#v=1&d=[A-Za-z0-9_-]+$/);
    const link = decodeLink(fragment);
    if (link.kind !== 'clip') throw new Error('expected a clip link');
    expect(link.recording.frameCount).toBe(90);
    expect(link.origin).toMatchObject({ name: 'Ges01_wavehand.csv', start: 30, end: 120 });
    expect(link.view.playhead).toBe(30);
    expect(link.view.settings.method).toBe('baseline');
    expect(r.err).toMatch(/characters, 3\.00 s/);
  });

  it('makes a source link with --src and refuses bad ranges and over-long links with exit 2', () => {
    const src = cli('link', SAMPLE, '--src', 'samples/labanotation/Ges01_wavehand.csv');
    expect(src.code).toBe(0);
    const link = decodeLink(src.out.trim());
    expect(link.kind).toBe('source');
    for (const args of [
      ['--start', '4', '--end', '1'],
      ['--max-chars', '100'],
      ['--end', '999'],
    ]) {
      const bad = cli('link', SAMPLE, ...args);
      expect(bad.code).toBe(2);
      expect(bad.err.split('\n')[0]).toMatch(/^decorum link: /);
    }
  });
});

describe('links in the CLI', () => {
  it("reads a source link's file from the app's public folder and cuts the clip", async () => {
    const whole = await readRecordingFile(SAMPLE);
    const fragment = encodeSourceLink({
      src: 'samples/labanotation/Ges01_wavehand.csv',
      frameCount: whole.frameCount,
      start: 10,
      end: 50,
      settings: DEFAULT_SETTINGS,
      labels: null,
      playhead: 20,
      name: 'Ges01_wavehand.csv',
    });
    const { recording } = await recordingFromLink(fragment, `${root}public`);
    expect(recording.frameCount).toBe(40);
    expect(Array.from(recording.positions)).toEqual(Array.from(whole.positions.subarray(10 * 75, 50 * 75)));
    const remote = encodeSourceLink({
      src: 'https://example.org/a.json',
      frameCount: 10,
      start: 0,
      end: 10,
      settings: DEFAULT_SETTINGS,
      labels: null,
      playhead: 0,
      name: null,
    });
    await expect(recordingFromLink(remote)).rejects.toThrow(/does not download/);
  });
});

describe('decorum score with a link', () => {
  it('refuses a broken link with a one-line message and exit 2', () => {
    const r = cli('score', '#v=1&d=AAAA');
    expect(r.code).toBe(2);
    expect(r.err).toMatch(/^decorum score: .*link is damaged/);
  });

  it('scores the clip the link carries, with its settings (the committed models)', () => {
    const fragment = cli('link', SAMPLE, '--start', '1', '--end', '3', '--method', 'baseline').out.trim();
    const r = cli('score', 'http://127.0.0.1:5173/' + fragment, '--no-pose');
    expect(r.code).toBe(0);
    const out = JSON.parse(r.out) as { method: string; frames: unknown[]; summary: { frames: number } };
    expect(out.method).toBe('baseline');
    expect(out.frames).toHaveLength(60);
  });
});
