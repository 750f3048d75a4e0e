import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { Recording } from '../../../../src/core/recording/recording.js';
import { DecorumError } from '../../../../src/core/errors.js';
import { AppStore, recordingSource, type OpenedRecording } from '../../../../src/app/app-state.js';
import { describeError, splitWhere } from '../../../../src/app/errors/describe.js';
import { setLocale } from '../../../../src/app/i18n/i18n.js';
import { recordingLabel } from '../../../../src/app/open/opener.js';
import { METHOD_COLOURS, ratioRgb, SEGMENT_PALETTE, segmentColour } from '../../../../src/app/panel/colour.js';
import { ScoreTrack } from '../../../../src/scoring/score-track.js';
import { defaultSettings } from '../../../../src/app/scoring/app-settings.js';

/**
 * The words and colours every user reads: each state says what is true of the recording that is open
 * (a file is not "live", the live view is not a "file", and it is never "scoring ahead"), error details in
 * the reader's language where the app owns them, and segment colours that are not the method colours.
 */
const ROOT = new URL('../../../../', import.meta.url).pathname;

function opened(format: string, o: Partial<OpenedRecording> = {}): OpenedRecording {
  const recording = { frameCount: 100, fps: 30, info: { format, warnings: [] } } as unknown as Recording;
  return { recording, name: 'walk.json', sampleId: null, key: 'file:walk.json:100', ...o };
}

describe('what is open, in the top bar', () => {
  it('names each source for what it is', () => {
    setLocale('en');
    const live = opened('live', { name: 'Live camera', key: 'live:camera' });
    expect(recordingSource(live)).toBe('live');
    expect(recordingLabel(live)).toBe('Live camera');
    expect(recordingLabel(opened('azure-json'))).toBe('File: walk.json');
    expect(recordingSource(opened('azure-json'))).toBe('file');
    const sample = opened('azure-json', { sampleId: 'receptionist', key: 'sample:receptionist' });
    expect(recordingSource(sample)).toBe('sample');
    expect(recordingLabel(sample)).toBe('');
    const link = opened('azure-json', { name: 'walk, 1.0–5.0 s (shared)', key: 'link:0badf00d:120' });
    expect(recordingSource(link)).toBe('link');
    expect(recordingLabel(link)).toBe('File: walk, 1.0–5.0 s (shared)');
    // A live take opened as a file afterwards is a file.
    expect(recordingSource(opened('live-take', { key: 'file:decorum-take.json:90' }))).toBe('file');
    setLocale('ja');
    expect(recordingLabel(live)).toBe('ライブカメラ');
    setLocale('en');
  });
});

describe('"Scoring ahead…" only while playback really waits for the worker', () => {
  function store(format: string, scored: number): AppStore {
    const s = new AppStore(defaultSettings());
    const track = new ScoreTrack(100);
    track.currentJob = 1;
    track.job.fill(1, 0, scored);
    s.open(opened(format, format === 'live' ? { key: 'live:camera' } : {}), track, Math.max(0, scored - 1));
    s.play();
    return s;
  }

  it('waits at the newest scored frame of a file, and says so', () => {
    const s = store('azure-json', 50);
    expect(s.tick(1 / 60)).toBe(true);
    expect(s.frame).toBe(49);
  });

  it('plays on through scored frames', () => {
    const s = store('azure-json', 100);
    s.seek(10);
    expect(s.tick(0.5)).toBe(false);
    expect(s.frame).toBe(25);
  });

  it("never says it for the live view: its newest frame is the camera's, not the worker's", () => {
    const s = store('live', 50);
    for (let k = 0; k < 10; k++) expect(s.tick(1 / 60)).toBe(false);
    expect(s.frame).toBe(49);
  });

  it('says nothing while paused', () => {
    const s = store('azure-json', 50);
    s.pause();
    expect(s.tick(1 / 60)).toBe(false);
  });
});

describe("error details in the reader's language", () => {
  it('splits a DecorumError message into where and what', () => {
    const e = new DecorumError('the file is truncated (it ends inside a frame)', {
      file: 'broken-take.json',
      frame: 3,
      field: 'bodies',
    });
    expect(splitWhere(e.message)).toEqual({
      where: { file: 'broken-take.json', frame: 3, field: 'bodies' },
      detail: 'the file is truncated (it ends inside a frame)',
    });
    expect(splitWhere(new DecorumError('not well-formed XML', { file: 'cut, final.eaf', line: 2 }).message)).toEqual({
      where: { file: 'cut, final.eaf', line: 2 },
      detail: 'not well-formed XML',
    });
    expect(splitWhere(new DecorumError('bad', { field: 'd' }).message)).toEqual({
      where: { field: 'd' },
      detail: 'bad',
    });
    // Not a location: a message with a colon in it stays whole.
    expect(splitWhere('Unexpected token: x')).toEqual({ where: null, detail: 'Unexpected token: x' });
    expect(splitWhere('plain words')).toEqual({ where: null, detail: 'plain words' });
  });

  it('reads exactly as the message in English', () => {
    setLocale('en');
    for (const m of [
      new DecorumError('the file is truncated', { file: 'broken-take.json', frame: 3 }).message,
      new DecorumError('not well-formed XML', { file: 'cut.eaf', line: 2 }).message,
      new DecorumError('must be a whole frame number', { file: 'broken.json', field: 'segments[0].end' }).message,
      'Unexpected token: x',
      'HTTP 404',
    ]) {
      const d = describeError(m);
      expect(d.where + d.sep + d.detail).toBe(m);
      expect(d.untranslatedLabel).toBe('');
    }
  });

  it("translates the where and the app's own words in Japanese, and labels a reader's English", () => {
    setLocale('ja');
    const d = describeError(
      new DecorumError('the file is truncated (it ends inside a frame)', {
        file: 'broken-take.json',
        frame: 3,
        field: 'bodies',
      }).message,
    );
    expect(d.where).toBe('broken-take.json、フレーム 3、項目「bodies」');
    expect(d.detail).toBe('the file is truncated (it ends inside a frame)');
    expect(d.untranslatedLabel).toBe('詳細（英語のまま）:');
    expect(describeError(new DecorumError('not well-formed XML', { file: 'cut.eaf', line: 2 }).message).where).toBe(
      'cut.eaf、2 行目',
    );
    const own = describeError(new DecorumError('the file holds no frames', { file: 'empty.json' }).message);
    expect(own).toEqual({
      where: 'empty.json',
      sep: ': ',
      detail: 'フレームがひとつもありません',
      untranslatedLabel: '',
    });
    expect(describeError(new DecorumError('HTTP 404', { file: 'gone.json' }).message).detail).toBe(
      'サーバーが HTTP 404 を返しました',
    );
    expect(describeError('the scoring worker failed to start').detail).toBe('評価ワーカーを起動できませんでした');
    // A message the app translated before throwing it (label.tooBig) is not called English.
    expect(describeError('big.json はラベルファイルとしては大きすぎます。').untranslatedLabel).toBe('');
    setLocale('en');
  });
});

describe('segment colours', () => {
  const lin = (c: number): number => (c / 255 <= 0.04045 ? c / 255 / 12.92 : ((c / 255 + 0.055) / 1.055) ** 2.4);
  const rgb = (hex: string): [number, number, number] =>
    [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)) as [number, number, number];
  function lab([r8, g8, b8]: [number, number, number]): [number, number, number] {
    const [r, g, b] = [lin(r8), lin(g8), lin(b8)];
    const f = (v: number): number => (v > 0.008856 ? Math.cbrt(v) : 7.787 * v + 16 / 116);
    const x = f((r * 0.4124 + g * 0.3576 + b * 0.1805) / 0.95047);
    const y = f(r * 0.2126 + g * 0.7152 + b * 0.0722);
    const z = f((r * 0.0193 + g * 0.1192 + b * 0.9505) / 1.08883);
    return [116 * y - 16, 500 * (x - y), 200 * (y - z)];
  }
  /** CIE76 colour difference: about 2 is just noticeable, over 25 reads as another colour. */
  const dE = (a: [number, number, number], b: [number, number, number]): number => {
    const [p, q] = [lab(a), lab(b)];
    return Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
  };
  const luminance = (c: [number, number, number]): number =>
    0.2126 * lin(c[0]) + 0.7152 * lin(c[1]) + 0.0722 * lin(c[2]);

  it("the method colours are the stylesheet's", () => {
    const css = readFileSync(`${ROOT}src/app/styles/app.css`, 'utf8');
    for (const [name, hex] of Object.entries(METHOD_COLOURS)) expect(css).toContain(`--${name}: ${hex};`);
  });

  it('are their own: far from the Proposed / Baseline / Both legend and from the score scale', () => {
    const scale = [0.2, 0.6, 0.97, 1.0, 1.3, 1.8].map((r) => ratioRgb(r));
    for (let i = 0; i < 12; i++) {
      const c = rgb(segmentColour(i));
      for (const [name, hex] of Object.entries(METHOD_COLOURS))
        expect(dE(c, rgb(hex)), `segment ${i} vs ${name}`).toBeGreaterThan(25);
      for (const s of scale) expect(dE(c, s), `segment ${i} vs score colour ${s.join(',')}`).toBeGreaterThan(20);
      // White names on them stay readable (WCAG AA for small text).
      expect(1.05 / (luminance(c) + 0.05), `segment ${i} contrast with white`).toBeGreaterThanOrEqual(4.5);
    }
  });

  it('tell neighbouring segments apart', () => {
    const n = SEGMENT_PALETTE.length;
    for (let i = 0; i < n; i++) {
      for (let j = i + 1; j < n; j++)
        expect(dE(rgb(SEGMENT_PALETTE[i]!), rgb(SEGMENT_PALETTE[j]!))).toBeGreaterThan(15);
      expect(dE(rgb(segmentColour(i)), rgb(segmentColour(i + 1)))).toBeGreaterThan(20);
    }
    expect(segmentColour(-1)).toBe(SEGMENT_PALETTE[n - 1]);
  });
});
