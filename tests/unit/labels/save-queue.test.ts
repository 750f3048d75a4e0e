import { describe, expect, it } from 'vitest';
import type { LabelFile } from '../../../src/labels/label-file.js';
import { SaveQueue, type SaveState } from '../../../src/labels/save-queue.js';

const labels = (n: number): LabelFile => ({
  version: 1,
  frameCount: 100,
  fps: 30,
  segments: [{ start: 0, end: n, label: 'inappropriate' }],
});

/** A store whose writes finish when the test says so, in any order. */
function fakeStore() {
  const written: string[] = [];
  const waiting: { what: string; done: () => void; fail: (e: Error) => void }[] = [];
  return {
    written,
    waiting,
    save(recording: string, annotator: string, file: LabelFile): Promise<void> {
      const what = `${recording}/${annotator}/${file.segments[0]!.end}`;
      return new Promise<void>((done, fail) => waiting.push({ what, done: () => (written.push(what), done()), fail }));
    },
  };
}

const tick = () => new Promise((r) => setTimeout(r, 0));

describe('save queue', () => {
  it('writes one change after another, in order, and says "saved" only after the last', async () => {
    const store = fakeStore();
    const states: SaveState[] = [];
    const q = new SaveQueue(store, (s) => states.push(s));
    q.save('rec', 'kim', labels(1));
    q.save('rec', 'kim', labels(2));
    expect(states).toEqual(['saving', 'saving']);
    expect(q.pending).toBe(2);
    await tick();
    // The second write is not started before the first is done.
    expect(store.waiting.map((w) => w.what)).toEqual(['rec/kim/1']);
    store.waiting[0]!.done();
    await tick();
    expect(states).toEqual(['saving', 'saving']);
    expect(q.pending).toBe(1);
    expect(store.waiting.map((w) => w.what)).toEqual(['rec/kim/1', 'rec/kim/2']);
    store.waiting[1]!.done();
    await q.settled();
    expect(store.written).toEqual(['rec/kim/1', 'rec/kim/2']);
    expect(states).toEqual(['saving', 'saving', 'saved']);
    expect(q.pending).toBe(0);
  });

  it('reports a failed write and goes on with the next', async () => {
    const store = fakeStore();
    const seen: [SaveState, unknown][] = [];
    const q = new SaveQueue(store, (s, e) => seen.push([s, e]));
    q.save('rec', 'kim', labels(1));
    q.save('rec', 'kim', labels(2));
    await tick();
    const boom = new Error('quota');
    store.waiting[0]!.fail(boom);
    await tick();
    expect(seen.slice(2)).toEqual([['failed', boom]]);
    expect(q.pending).toBe(1);
    store.waiting[1]!.done();
    await q.settled();
    expect(store.written).toEqual(['rec/kim/2']);
    expect(seen.map((s) => s[0])).toEqual(['saving', 'saving', 'failed', 'saved']);
    expect(q.pending).toBe(0);
  });
});
