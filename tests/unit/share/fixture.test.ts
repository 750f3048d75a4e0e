import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { FEATURE_SIZE } from '../../../src/core/skeleton/joints.js';
import { decodeLink } from '../../../src/share/link.js';

/**
 * A link made by format v1 when it shipped (tests/fixtures/links/make-v1-fixture.ts). Links already sent
 * must keep opening to the same replay: every later Decorum decodes this text to bit-identical motion and
 * equal view state. If this fails, the decoder for v1 changed: restore it, and put changes in a new version.
 */
const dir = new URL('../../fixtures/links/', import.meta.url);
const link = readFileSync(new URL('v1-wavehand.link', dir), 'utf8').trim();
const expected = JSON.parse(readFileSync(new URL('v1-wavehand.expected.json', dir), 'utf8')) as {
  frameCount: number;
  fps: number;
  present: string;
  positionsSha256: string;
  confidenceSha256: string;
  firstFramePositions: number[];
  view: unknown;
  origin: unknown;
};
const sha = (a: ArrayBufferView): string =>
  createHash('sha256')
    .update(new Uint8Array(a.buffer, a.byteOffset, a.byteLength))
    .digest('hex');

describe('v1 fixture link', () => {
  it('still opens to the same replay, bit for bit', () => {
    const got = decodeLink(link);
    expect(got.kind).toBe('clip');
    if (got.kind !== 'clip') return;
    expect(got.version).toBe(1);
    expect(got.recording.frameCount).toBe(expected.frameCount);
    expect(got.recording.fps).toBe(expected.fps);
    expect(Array.from(got.recording.present).join('')).toBe(expected.present);
    expect(Array.from(got.recording.positions.subarray(0, FEATURE_SIZE))).toEqual(expected.firstFramePositions);
    expect(sha(got.recording.positions)).toBe(expected.positionsSha256);
    expect(sha(got.recording.confidence)).toBe(expected.confidenceSha256);
    expect(got.view).toEqual(expected.view);
    expect(got.origin).toEqual(expected.origin);
  });

  it('opens from a whole URL too', () => {
    const got = decodeLink('http://127.0.0.1:5173/index.html' + link);
    expect(got.origin).toEqual(expected.origin);
  });
});
