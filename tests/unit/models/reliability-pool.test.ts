import { beforeAll, describe, expect, it } from 'vitest';
import { DecorumError, FEATURE_SIZE } from '../../../src/core/index.js';
import type { ReliabilityModel } from '../../../src/models/model-types.js';
import { ModelOutputError } from '../../../src/models/output-check.js';
import { ReliabilityPool } from '../../../src/models/reliability-pool.js';
import type { FromScorer, ScorerPort, ToScorer } from '../../../src/models/reliability-protocol.js';
import { serveReliability } from '../../../src/models/reliability-service.js';
import { scoreRecording } from '../../../src/pipeline/index.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';
import { generate } from '../../../src/synth/generate.js';
import { loadModels } from '../../../src/models/load.js';
import type { Models } from '../../../src/models/model-types.js';
import { REPO_MODELS_DIR, fsModelSource } from '../../../src/models/node/fs-source.js';

/**
 * The pool and its workers over in-memory ports: the protocol, the dispatch and the failures, with a
 * hand-made model in each "worker" (the real threads and the real model: node/thread-scorers.test.ts).
 */
const W = 30;
const SPEC = { window: W, maxBatch: 512, inputName: 'windows', outputName: 'scores' };

/** Each window's scores: the sum of its first frame, plus the worker's `bias` (to see who answered). */
function fakeModel(bias = 0, fail?: (windows: Float32Array) => Error | null): ReliabilityModel {
  return {
    window: W,
    async score(windows, batch) {
      const e = fail?.(windows);
      if (e) throw e;
      const out = new Float32Array(batch * 25);
      for (let b = 0; b < batch; b++) {
        let s = 0;
        for (let c = 0; c < FEATURE_SIZE; c++) s += windows[b * W * FEATURE_SIZE + c]!;
        out.fill(s + bias, b * 25, (b + 1) * 25);
      }
      return out;
    },
  };
}

interface FakePort extends ScorerPort {
  kill(reason: string): void;
  scored: number;
  closed: boolean;
}

/** A port whose "worker" runs serveReliability in this thread, answering a tick later (as a thread would). */
function fakePort(model: () => Promise<ReliabilityModel>): FakePort {
  let toPool: ((m: FromScorer) => void) | null = null;
  let lost: ((r: string) => void) | null = null;
  let toWorker: ((m: ToScorer) => void) | null = null;
  const port: FakePort = {
    scored: 0,
    closed: false,
    post(m) {
      if (m.type === 'score') port.scored++;
      // A structured clone: the worker never sees the caller's buffers.
      const copy = structuredClone(m);
      setTimeout(() => toWorker?.(copy), 1);
    },
    listen(onMessage, onLost) {
      toPool = onMessage;
      lost = onLost;
    },
    close() {
      port.closed = true;
    },
    kill(reason) {
      lost?.(reason);
    },
  };
  serveReliability(
    {
      post: (m) => setTimeout(() => toPool?.(structuredClone(m)), 1),
      listen: (on) => {
        toWorker = on;
      },
    },
    () => model(),
  );
  return port;
}

const windows = (batch: number, v: number): Float32Array => new Float32Array(batch * W * FEATURE_SIZE).fill(v);
const bytes = new Uint8Array([1, 2, 3]);

// The committed models in onnxruntime-web, for the runs of whole recordings.
let real: Models;
beforeAll(async () => {
  real = await loadModels(fsModelSource(REPO_MODELS_DIR));
});

describe('ReliabilityPool', () => {
  it('answers each call with its own scores and sends it to the least busy worker', async () => {
    const ports = [0, 100].map((bias) => fakePort(async () => fakeModel(bias)));
    const pool = await ReliabilityPool.start(ports, bytes, SPEC);
    expect(pool.parallelism).toBe(2);
    expect(pool.window).toBe(W);
    const calls = [1, 2, 3, 4].map((k) => pool.score(windows(2, k / 75), 2));
    const scores = await Promise.all(calls);
    // Alternating workers while both are busy; each call's first score is its own input's sum.
    expect(scores.map((s) => Math.round(s[0]!))).toEqual([1, 102, 3, 104]);
    expect(ports.map((p) => p.scored)).toEqual([2, 2]);
    // Idle again: the next call goes to the first.
    expect(Math.round((await pool.score(windows(1, 5 / 75), 1))[0]!)).toBe(5);
  });

  it('rebuilds a ModelOutputError, so batch scoring still names the frame of the bad window', async () => {
    const bad = (w: Float32Array): Error | null =>
      w.length > W * FEATURE_SIZE && w[W * FEATURE_SIZE] === 7
        ? new ModelOutputError('a NaN score', 'scores', 1)
        : null;
    const pool = await ReliabilityPool.start([fakePort(async () => fakeModel(0, bad))], bytes, SPEC);
    const w = windows(2, 0);
    w.fill(7, W * FEATURE_SIZE);
    const e = await pool.score(w, 2).catch((x: unknown) => x);
    expect(e).toBeInstanceOf(ModelOutputError);
    expect((e as ModelOutputError).window).toBe(1);
    expect((e as ModelOutputError).output).toBe('scores');
    // Any other failure comes back as an error with the worker's message.
    const plain = await ReliabilityPool.start(
      [fakePort(async () => fakeModel(0, () => new RangeError('3 values are not 1 windows')))],
      bytes,
      SPEC,
    );
    await expect(plain.score(windows(1, 0), 1)).rejects.toThrow('3 values are not 1 windows');
  });

  it('fails to start, closing every worker, when one cannot build its model', async () => {
    const ports = [fakePort(async () => fakeModel()), fakePort(() => Promise.reject(new Error('no wasm here')))];
    await expect(ReliabilityPool.start(ports, bytes, SPEC)).rejects.toThrow('no wasm here');
    expect(ports.map((p) => p.closed)).toEqual([true, true]);
    await expect(ReliabilityPool.start([], bytes, SPEC)).rejects.toThrow(RangeError);
  });

  it('fails the calls of a worker that died and goes on with the others; none left: every call fails', async () => {
    const port = fakePort(async () => fakeModel());
    const pool = await ReliabilityPool.start([port], bytes, SPEC);
    const pending = pool.score(windows(1, 1 / 75), 1);
    port.kill('the thread exited (code 1)');
    await expect(pending).rejects.toThrow('reliability worker lost: the thread exited (code 1)');
    await expect(pool.score(windows(1, 0), 1)).rejects.toThrow('workers lost: the thread exited (code 1)');

    const ports = [fakePort(async () => fakeModel(0)), fakePort(async () => fakeModel(100))];
    const two = await ReliabilityPool.start(ports, bytes, SPEC);
    const a = two.score(windows(1, 0), 1);
    const b = expect(two.score(windows(1, 0), 1)).rejects.toThrow('crashed');
    ports[1]!.kill('crashed');
    expect((await a)[0]).toBe(0);
    await b;
    // The survivor takes every call from now on.
    expect((await Promise.all([1, 2].map(() => two.score(windows(1, 0), 1)))).map((s) => s[0])).toEqual([0, 0]);
    expect(ports[0]!.scored).toBe(3);
  });

  it('gives scoreRecording the same outputs as one thread, however the calls overlap', async () => {
    const rec = generate({ scenario: 'nose-scratch', seconds: 20, seed: 3 }).recording;
    const base = real;
    // Workers answering after uneven delays: batches come back out of order.
    let calls = 0;
    const slow = (m: ReliabilityModel): ReliabilityModel => ({
      window: m.window,
      parallelism: 3,
      async score(w, batch, measured) {
        const delay = [9, 1, 5][calls++ % 3]!;
        const copy = w.slice();
        const flags = measured?.slice();
        await new Promise((r) => setTimeout(r, delay));
        return m.score(copy, batch, flags);
      },
    });
    const run = async (m: Models): Promise<string[]> => {
      const out: string[] = [];
      await scoreRecording(
        rec,
        m,
        DEFAULT_SETTINGS,
        (f) => {
          out.push(JSON.stringify([Array.from(f.scores), Array.from(f.jointFlags), f.segment, Array.from(f.features)]));
        },
        { batch: 32 },
      );
      return out;
    };
    const one = await run(base);
    const overlapped = await run({ ...base, reliability: slow(base.reliability) });
    expect(calls).toBeGreaterThan(10);
    expect(overlapped).toEqual(one);
  });

  it('stops a recording at the first failing batch, in frame order, naming its frame', async () => {
    const rec = generate({ scenario: 'receptionist', seconds: 30, seed: 2 }).recording;
    const base = real;
    const emitted: number[] = [];
    let call = 0;
    const failing: ReliabilityModel = {
      window: base.reliability.window,
      parallelism: 2,
      async score(w, batch, measured) {
        const k = call++;
        const copy = w.slice();
        const flags = measured?.slice();
        // The third batch fails at once, before the two ahead of it have answered.
        if (k === 2) throw new ModelOutputError('an infinite score', 'scores', 0);
        await new Promise((r) => setTimeout(r, 5));
        return base.reliability.score(copy, batch, flags);
      },
    };
    const e = await scoreRecording(
      rec,
      { ...base, reliability: failing },
      DEFAULT_SETTINGS,
      (f) => {
        emitted.push(f.i);
      },
      { batch: 50, lookahead: 0 },
    ).catch((x: unknown) => x);
    expect(e).toBeInstanceOf(DecorumError);
    expect((e as DecorumError).where.frame).toBe(100);
    // The frames of the two batches before it came out, in order, and none after.
    expect(emitted.length).toBeGreaterThan(90);
    expect(emitted.every((f, k) => f === k && f < 100)).toBe(true);
  });
});
