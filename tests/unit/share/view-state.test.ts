import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseSampleIndex } from '../../../src/app/open/sample-index.js';
import { eafNotes } from '../../../src/labels/eaf-notes.js';
import { eafToLabels } from '../../../src/labels/eaf.js';
import { labelsToEaf } from '../../../src/labels/eaf.js';
import { decodeLink, encodeClipLink } from '../../../src/share/link.js';
import { parseView, serializeView } from '../../../src/share/view-state.js';
import { defaultSettings } from '../../../src/app/scoring/app-settings.js';

const fixture = readFileSync(new URL('../../fixtures/links/v1-wavehand.link', import.meta.url), 'utf8').trim();

describe('the raw-input view in a link', () => {
  it('travels in the view state and comes back', () => {
    const got = decodeLink(fixture);
    const view = { ...got.view, ghost: 'side' as const };
    const again = parseView(serializeView(view, got.origin), got.origin.end - got.origin.start);
    expect(again.view.ghost).toBe('side');
  });

  it('is left out of a view without one, so old links serialize and decode as they did', () => {
    const got = decodeLink(fixture);
    expect(got.view.ghost).toBeUndefined();
    expect(serializeView(got.view, got.origin)).not.toContain('ghost');
  });

  it('is refused when it is anything but off, overlay or side', () => {
    const got = decodeLink(fixture);
    const text = serializeView(got.view, got.origin).replace('"playhead"', '"ghost":"<b>x</b>","playhead"');
    expect(() => parseView(text, got.origin.end - got.origin.start)).toThrow(/ghost/);
  });

  it('goes into a new clip link and out of it', () => {
    const clip = decodeLink(fixture);
    if (clip.kind !== 'clip') throw new Error('expected a clip');
    const link = encodeClipLink({
      recording: clip.recording,
      start: 0,
      end: 30,
      settings: defaultSettings() as never,
      labels: null,
      playhead: 5,
      name: 'x',
      ghost: 'off',
    });
    expect(decodeLink(link).view.ghost).toBe('off');
  });
});

describe("a built-in sample's labels", () => {
  it('are named by the sample index, inside samples/', () => {
    const list = parseSampleIndex(readFileSync(new URL('../../../public/samples/index.json', import.meta.url), 'utf8'));
    expect(list.find((s) => s.id === 'receptionist')?.labels).toBe('generated/receptionist.labels.json');
    expect(() =>
      parseSampleIndex(JSON.stringify([{ id: 'a', title: 'b', file: 'x.json', labels: '../secret.json' }])),
    ).toThrow(/inside samples/);
    expect(() =>
      parseSampleIndex(
        JSON.stringify([{ id: 'a', title: 'b', file: 'x.json', labels: 'https://evil.example/l.json' }]),
      ),
    ).toThrow(/inside samples/);
  });
});

describe('the ELAN export', () => {
  it('names no media and says in a comment how ELAN opens it; it still reads back', () => {
    const labels = {
      version: 1 as const,
      frameCount: 90,
      fps: 30,
      segments: [{ start: 3, end: 30, label: 'inappropriate' as const, annotator: 'kim' }],
    };
    const eaf = eafNotes(labelsToEaf(labels, { date: '2025-01-01T00:00:00Z', author: 'kim' }), 'walk--take.json');
    expect(eaf.startsWith('<?xml version="1.0" encoding="UTF-8"?>\n<!--')).toBe(true);
    expect(eaf).not.toContain('MEDIA_DESCRIPTOR');
    expect(eaf).toContain('walk-take.json');
    expect(eaf).toContain('Linked Files');
    expect(eafToLabels(eaf).labels.segments).toEqual(labels.segments);
  });
});
