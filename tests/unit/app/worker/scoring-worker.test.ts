import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import type { FromWorker, ToWorker } from '../../../../src/app/worker/scoring-protocol.js';
import { readRecording } from '../../../../src/io/read-recording.js';
import { DEFAULT_SETTINGS } from '../../../../src/pipeline/settings.js';

/**
 * The scoring worker's message handling, run in Node with a stand-in for the worker's global scope and
 * for fetch (no 'init', so no models: a job starts and stops at once, only the messages matter).
 * Reading a file takes a while, so two opens can be in flight at once; the one that finishes after a
 * newer recording was asked for must not take the worker over (it used to replace the recording and
 * cancel the newer job, so the page never got that job's 'done').
 */
const ROOT = new URL('../../../../', import.meta.url).pathname;
const CSV = readFileSync(`${ROOT}public/samples/labanotation/Ges02_balancinghands.csv`);

const posted: FromWorker[] = [];
const held = new Map<string, () => void>();
let onmessage: ((e: { data: ToWorker }) => void) | null = null;

beforeAll(async () => {
  vi.stubGlobal('self', {
    postMessage: (m: FromWorker) => posted.push(m),
    set onmessage(fn: (e: { data: ToWorker }) => void) {
      onmessage = fn;
    },
  });
  // A file's response waits until the test releases it.
  vi.stubGlobal(
    'fetch',
    (url: string) =>
      new Promise<Response>((resolve) => {
        held.set(url, () => resolve(new Response(CSV)));
      }),
  );
  await import('../../../../src/app/worker/scoring-worker.js');
});
afterAll(() => {
  vi.unstubAllGlobals();
});

const send = (m: ToWorker): void => onmessage!({ data: m });
const open = (request: number, job: number, url: string): void =>
  send({ type: 'open', request, name: url, data: { url }, sampleId: null, settings: DEFAULT_SETTINGS, job, from: 0 });
const release = (url: string): void => {
  held.get(url)!();
  held.delete(url);
};
/** The opened / superseded / error answer to a request, once the worker has read the file. */
async function answerTo(request: number): Promise<FromWorker['type']> {
  await vi.waitFor(() => {
    if (!posted.some((m) => 'request' in m && m.request === request))
      throw new Error(`no answer to request ${request} yet`);
  });
  return posted.find((m) => 'request' in m && m.request === request)!.type;
}
async function fetched(url: string): Promise<void> {
  await vi.waitFor(() => {
    if (!held.has(url)) throw new Error(`${url} not fetched yet`);
  });
}

describe('scoring worker: opens in flight', () => {
  it('opens a file that nothing newer replaced', async () => {
    open(1, 1, 'a.csv');
    await fetched('a.csv');
    release('a.csv');
    expect(await answerTo(1)).toBe('opened');
  });

  it('an open that finishes after a recording the page already holds was sent is dropped', async () => {
    // The default sample loads after a declined link; meanwhile the page sends the next link's clip.
    open(2, 2, 'default.csv');
    await fetched('default.csv');
    const clip = await readRecording({ name: 'clip.csv', data: new Response(CSV).body! });
    send({ type: 'score', recording: clip, settings: DEFAULT_SETTINGS, job: 3, from: 0 });
    release('default.csv');
    expect(await answerTo(2)).toBe('open-superseded');
  });

  it('of two opens, the older one finishing last is dropped and the newer one stays', async () => {
    open(3, 4, 'first.csv');
    await fetched('first.csv');
    open(4, 5, 'second.csv');
    await fetched('second.csv');
    release('second.csv');
    expect(await answerTo(4)).toBe('opened');
    release('first.csv');
    expect(await answerTo(3)).toBe('open-superseded');
  });

  it('a settings change while a file loads does not make it stale', async () => {
    open(5, 6, 'slow.csv');
    await fetched('slow.csv');
    send({ type: 'rescore', settings: { ...DEFAULT_SETTINGS, method: 'baseline' }, job: 7, from: 0 });
    release('slow.csv');
    expect(await answerTo(5)).toBe('opened');
  });
});
