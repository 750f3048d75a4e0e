/*
 * The runtime pipeline's speed and memory in Node: `npx tsx --expose-gc bench/pipeline.bench.ts`.
 * Prints numbers, asserts nothing. Uses the committed models (models/) in onnxruntime-web (wasm, 1 thread).
 *   1. per-frame latency of the live path (createPipeline().step), whole and per stage: median/p95/p99
 *   2. score throughput on a 10-minute generated recording (batched autoencoder), in one thread and on the
 *      CLI's worker threads; goal >= 3,000 frames/s; beside it the bare network's rate in the same runtime
 *      and the multiply-adds a window needs
 *   3. heap at the start and end of a simulated hour of live frames (PIPELINE_BENCH_LIVE_FRAMES to change)
 *   4. eq. 2 with and without the velocity term: how far apart the joined poses are and how long blends run
 *      (the largest step of a blending joint beyond its source's own was 1.05-1.54 rad: a real jump, the
 *      blend's speed limit borrowing a sensor hand tip's one-frame flip; glitches no longer set it)
 *   5. the corrected motion judged (src/eval/output-quality): decorum score's summary.output per recording
 * The Chromium numbers come from the app's browser bench, which calls the same src/pipeline/bench.ts.
 */
import { encodePose } from '../src/core/features/pose-features.js';
import { angleBetween, fromRotationVector } from '../src/core/math/quat.js';
import type { Recording } from '../src/core/recording/recording.js';
import { JOINT_COUNT, JOINT_PART } from '../src/core/skeleton/joints.js';
import { loadCliModels } from '../src/cli/commands/score-command.js';
import { createSession, floatTensor } from '../src/models/ort.js';
import { multiplyAddsPerWindow } from '../src/models/network-cost.js';
import { defaultScoreThreads } from '../src/models/node/thread-scorers.js';
import { REPO_MODELS_DIR } from '../src/models/node/fs-source.js';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Models } from '../src/models/model-types.js';
import type { LatencyStats } from '../src/pipeline/bench.js';
import { recordResult, type Json } from './result.js';
import { measureLatency, measureThroughput, simulateLive } from '../src/pipeline/bench.js';
import { type FrameOutput, scoreRecording } from '../src/pipeline/index.js';
import { OutputRecorder, inputTrack, judgeOutput } from '../src/eval/output-quality/index.js';
import { validateSettings } from '../src/pipeline/settings.js';
import { generate } from '../src/synth/generate.js';

const clock = (): number => performance.now();
const fmt = (s: LatencyStats): string =>
  `median ${s.median.toFixed(3)}  p95 ${s.p95.toFixed(3)}  p99 ${s.p99.toFixed(3)}  max ${s.max.toFixed(2)} ms`;
const mb = (b: number): string => `${(b / 2 ** 20).toFixed(1)} MB`;
const gc = (globalThis as { gc?: () => void }).gc;
const heap = (): number => {
  gc?.();
  return process.memoryUsage().heapUsed;
};

let loaded: Models | null = null;
try {
  // One thread: the live step's figures and the one-thread throughput; section 2 adds the threads.
  loaded = await loadCliModels(process.env.DECORUM_MODELS, 1);
} catch (e) {
  // Not an exit: bench/run.ts goes on with the other benchmarks.
  console.log(`pipeline bench: skipped (${(e as Error).message})`);
}
if (loaded) await run(loaded);

async function run(models: Models): Promise<void> {
  const settings = validateSettings({});

  console.log('# pipeline (Node, onnxruntime-web wasm, 1 thread)');
  // What bench/results/pipeline.json keeps (the README quotes it).
  const figures: { [k: string]: Json } = {};
  const stats = (x: LatencyStats): Json => ({ medianMs: x.median, p95Ms: x.p95, p99Ms: x.p99, maxMs: x.max });
  // A minute of the scripted receptionist demo (bow, wave, nose scratch, face touch) with sensor noise.
  const demo = generate({ scenario: 'receptionist', seconds: 60, seed: 7 }).recording;

  // 1. Latency.
  const lat = await measureLatency(models, settings, demo, clock, 3000, 300);
  console.log(`live step, ${lat.frames} frames:  ${fmt(lat.total)}`);
  for (const [stage, s] of Object.entries(lat.stages)) console.log(`  ${stage.padEnd(12)} ${fmt(s)}`);
  // Three frames together, as one pose estimate at 10 fps releases them (stepMany: one autoencoder batch).
  const grouped = await measureLatency(models, settings, demo, clock, 3000, 300, 3);
  console.log(`live step a frame, 3 together:  ${fmt(grouped.total)}  (the group: ${fmt(grouped.groupMs)})`);
  const both = await measureLatency(models, validateSettings({ method: 'both' }), demo, clock, 1500, 150);
  console.log(`live step, method both:  ${fmt(both.total)}`);
  figures.liveStep = stats(lat.total);
  figures.liveStepStages = Object.fromEntries(Object.entries(lat.stages).map(([k, v]) => [k, stats(v)]));
  figures.liveStepBoth = stats(both.total);
  figures.liveStepGrouped3 = stats(grouped.total);
  figures.liveStepGroup3Ms = stats(grouped.groupMs);
  figures.scoreFramesPerSecond = {};

  // 2. Throughput on 10 minutes: in one thread, then on the CLI's worker threads (same bits).
  const t0 = clock();
  const day = generate({ scenario: 'day', seconds: 600, seed: 11 }).recording;
  console.log(`generated a 10-minute day (${day.frameCount} frames) in ${((clock() - t0) / 1000).toFixed(1)} s`);
  const fpsLine = (what: string, tp: { fps: number; ms: number }): string =>
    `score, ${what}: ${tp.fps.toFixed(0)} frames/s (${(tp.ms / 1000).toFixed(2)} s, ${(tp.fps / 30).toFixed(0)}x real time; goal 3,000 = 100x)`;
  for (const batch of [64, 256, 512]) {
    const tp = await measureThroughput(models, settings, day, clock, batch);
    console.log(fpsLine(`one thread, batch ${String(batch).padStart(3)}`, tp));
    (figures.scoreFramesPerSecond as { [k: string]: Json })[`batch${batch}`] = Math.round(tp.fps);
  }
  const threads = defaultScoreThreads();
  if (threads > 1) {
    const pooled = await loadCliModels(process.env.DECORUM_MODELS, threads);
    if ((pooled.reliability.parallelism ?? 1) > 1) {
      // Three runs, the median printed: each thread's code warms up on its own.
      const runs: { fps: number; ms: number }[] = [];
      for (let k = 0; k < 3; k++) runs.push(await measureThroughput(pooled, settings, day, clock, 256));
      runs.sort((a, b) => a.fps - b.fps);
      const tp = runs[1]!;
      console.log(
        fpsLine(`${threads} worker threads (the CLI's default here), batch 256, median of 3`, tp) +
          ` [runs ${runs.map((r) => r.fps.toFixed(0)).join(', ')}]`,
      );
      (figures.scoreFramesPerSecond as { [k: string]: Json })[`threads${threads}`] = Math.round(tp.fps);
      (pooled.reliability as { close?: () => void }).close?.();
    } else console.log(`score, worker threads: could not start (see above); scored in one thread`);
  }
  // The references: the bare network in the same runtime, and the arithmetic a window needs.
  const plain = await plainRuntimeRate(models);
  // The raw card: the parsed one keeps only what the runtime reads (no architecture line).
  const rawCard = JSON.parse(
    readFileSync(join(process.env.DECORUM_MODELS ?? REPO_MODELS_DIR, 'model-card.json'), 'utf8'),
  ) as { reliability?: unknown };
  const macs = multiplyAddsPerWindow(rawCard);
  const oneThread = (figures.scoreFramesPerSecond as { batch256: number }).batch256;
  console.log(
    `reference, the network alone in onnxruntime-web (batch 256, zero contact channels, no checks): ${plain.toFixed(0)} windows/s in one thread`,
  );
  if (macs) {
    console.log(
      `reference, arithmetic: ${(macs / 1e6).toFixed(2)} M multiply-adds a window (one window a frame): ` +
        `${((macs * plain) / 1e9).toFixed(2)} G/s in the bare runtime, ${((macs * oneThread) / 1e9).toFixed(2)} G/s in the whole score, one thread`,
    );
  }
  figures.scoreReference = { plainRuntimeWindowsPerS: Math.round(plain), multiplyAddsPerWindow: macs, realTimeFps: 30 };

  // 3. Memory over a simulated hour of live frames.
  const liveFrames = Number(process.env.PIPELINE_BENCH_LIVE_FRAMES ?? 108_000);
  const h0 = heap();
  const l0 = clock();
  const samples: string[] = [];
  await simulateLive(models, settings, day, liveFrames, (f) =>
    samples.push(`${(f / 1800).toFixed(0)} min ${mb(heap())}`),
  );
  console.log(
    `live, ${liveFrames} frames (${(liveFrames / 108_000).toFixed(2)} h) in ${((clock() - l0) / 1000).toFixed(0)} s:` +
      ` heap ${mb(h0)} at the start, ${mb(heap())} at the end${gc ? '' : ' (run with --expose-gc for exact numbers)'}`,
  );
  console.log(`  on the way: ${samples.join(', ')}`);
  figures.liveHour = {
    frames: liveFrames,
    heapStartMB: +(h0 / 2 ** 20).toFixed(1),
    heapEndMB: +(heap() / 2 ** 20).toFixed(1),
    exactHeap: !!gc,
  };

  // 4. Eq. 2's velocity term.
  console.log('eq. 2 velocity weight (nose scratches, 6 recordings; per replacement edge into the library):');
  const recs: Recording[] = [1, 2, 3].flatMap((seed) => [
    generate({ scenario: 'nose-scratch', seconds: 40, seed }).recording,
    generate({ scenario: 'receptionist', seconds: 40, seed }).recording,
  ]);
  for (const w of [0, 0.5, 1, 2]) {
    const s = validateSettings({ velocityWeight: w });
    let edges = 0;
    let offset = 0;
    let blend = 0;
    let worst = 0;
    for (const rec of recs) {
      const { frames } = await scoreRecording(rec, models, s);
      const e = connections(models, frames, inputFeatures(rec));
      edges += e.count;
      offset += e.offset;
      blend += e.blendFrames;
      worst = Math.max(worst, e.worstStep);
    }
    console.log(
      `  w=${w}: ${edges} connections, mean joined-pose gap ${(offset / Math.max(1, edges)).toFixed(3)} rad/joint,` +
        ` mean blend ${(blend / Math.max(1, edges)).toFixed(1)} frames, largest step of a blending joint beyond its source's own ${worst.toFixed(3)} rad`,
    );
    if (w === 0) figures.blendStepBeyondSourceRad = +worst.toFixed(3);
  }

  // 5. The output judged, default settings.
  console.log("corrected motion judged (summary.output; seam ratio = largest seam step / that joint's own input p99):");
  const names = [1, 2, 3].flatMap((seed) => [`nose-scratch ${seed}`, `receptionist ${seed}`]);
  for (const [k, rec] of recs.entries()) {
    const shown = new OutputRecorder(rec);
    await scoreRecording(rec, models, settings, (f) => shown.add(f));
    const r = await judgeOutput(inputTrack(rec), shown.finish(), models, settings);
    const w = r.worstSeam;
    console.log(
      `  ${names[k]!.padEnd(15)} ${JSON.stringify(r.summary)}${w ? ` worst seam ${w.joint} at ${(w.frame / 30).toFixed(1)} s, ${w.step.toFixed(3)} rad vs ${w.allowed.toFixed(3)} (its p99 ${w.inputP99.toFixed(3)}, or its source's own step when larger)` : ''}`,
    );
    figures.output ??= {} as { [k: string]: Json };
    (figures.output as { [k: string]: Json })[names[k]!] = r.summary as unknown as Json;
  }
  recordResult('pipeline', figures, { demo: 'receptionist 60 s seed 7', day: 'day 600 s seed 11', liveFrames });
}

function inputFeatures(rec: Recording): Float32Array {
  const out = new Float32Array(rec.frameCount * 75);
  const tmp = new Float64Array(75);
  for (let i = 0; i < rec.frameCount; i++) {
    encodePose(rec.positions.subarray(i * 75, (i + 1) * 75), tmp);
    out.set(tmp, i * 75);
  }
  return out;
}

/**
 * Connections into the library: gap between the shown pose and the connected frame, blend length, and
 * how much faster a blending joint turned than its source did that frame (the source's own motion, e.g.
 * a flicking thumb, is not the blend's doing).
 */
function connections(
  models: Models,
  frames: FrameOutput[],
  input: Float32Array,
): { count: number; offset: number; blendFrames: number; worstStep: number } {
  let count = 0;
  let offset = 0;
  let blendFrames = 0;
  let worstStep = 0;
  const q = (f: Float32Array, j: number) => fromRotationVector([f[j * 3]!, f[j * 3 + 1]!, f[j * 3 + 2]!]);
  const qAt = (f: Float32Array, o: number, j: number) =>
    fromRotationVector([f[o + j * 3]!, f[o + j * 3 + 1]!, f[o + j * 3 + 2]!]);
  for (let t = 1; t < frames.length; t++) {
    const a = frames[t - 1]!;
    const b = frames[t]!;
    if (!b.segment) continue;
    const fresh = !a.segment || a.segment.index !== b.segment.index || b.segment.tau !== a.segment.tau + 1;
    if (!fresh) continue;
    count++;
    const seg = models.library.segments[b.segment.index]!;
    const o = Math.max(b.segment.tau - 1, 0) * 75;
    let gap = 0;
    let n = 0;
    for (let j = 0; j < JOINT_COUNT; j++) {
      if (!b.idle && !b.partFlags[JOINT_PART[j]!]) continue;
      gap += angleBetween(
        q(a.features, j),
        fromRotationVector([seg.frames[o + j * 3]!, seg.frames[o + j * 3 + 1]!, seg.frames[o + j * 3 + 2]!]),
      );
      n++;
    }
    offset += n ? gap / n : 0;
    let k = t;
    while (k < frames.length && frames[k]!.blending) {
      const f = frames[k]!;
      const g = frames[k - 1]!;
      for (let j = 0; j < JOINT_COUNT; j++) {
        if (f.offsets[j] === 0) continue;
        const onSeg = f.segment !== null && (f.idle || f.partFlags[JOINT_PART[j]!] !== 0);
        let src = 0;
        if (onSeg && f.segment!.tau > 0) {
          const sf = models.library.segments[f.segment!.index]!.frames;
          src = angleBetween(qAt(sf, f.segment!.tau * 75, j), qAt(sf, (f.segment!.tau - 1) * 75, j));
        } else if (!onSeg && f.present && g.present)
          src = angleBetween(qAt(input, k * 75, j), qAt(input, (k - 1) * 75, j));
        worstStep = Math.max(worstStep, angleBetween(q(f.features, j), q(g.features, j)) - src);
      }
      k++;
    }
    blendFrames += k - t;
  }
  return { count, offset, blendFrames, worstStep };
}

/** Windows a second through the bare reliability network: one session, batches of 256, 30 runs. */
async function plainRuntimeRate(models: Models): Promise<number> {
  const card = models.card as {
    reliability: { file: string; window: number; inputs: { name: string; shape: unknown[] }[] };
  };
  const dir = process.env.DECORUM_MODELS ?? REPO_MODELS_DIR;
  const session = await createSession(new Uint8Array(readFileSync(join(dir, card.reliability.file))));
  const B = 256;
  const W = card.reliability.window;
  const feeds = Object.fromEntries(
    card.reliability.inputs.map((inp) => {
      const c = Number(inp.shape[2]);
      // Small varied values: all-zero inputs could take a shortcut somewhere.
      const data = new Float32Array(B * W * c).map((_, i) => Math.sin(i) * 0.1);
      return [inp.name, floatTensor(data, [B, W, c])];
    }),
  );
  for (let i = 0; i < 3; i++) await session.run(feeds);
  const t0 = clock();
  const runs = 30;
  for (let i = 0; i < runs; i++) await session.run(feeds);
  return (runs * B * 1000) / (clock() - t0);
}
