import { emptyRecording, FEATURE_SIZE, JOINT_COUNT, type Recording } from '../core/index.js';
import type { Models } from '../models/index.js';
import type { PipelineInput, Stage } from './pipeline-types.js';
import { createPipeline } from './live-pipeline.js';
import { STAGES } from './pipeline-types.js';
import { scoreRecording } from './batch-scoring.js';
import type { PipelineSettings } from './settings.js';

/**
 * Pipeline measurements shared by the Node benchmark (bench/pipeline.bench.ts) and the browser one the
 * app runs in Chromium: no Node imports, the clock is passed in (performance.now in both). Nothing in the
 * pipeline imports this module; timing never reaches the outputs.
 */
export interface LatencyStats {
  median: number;
  p95: number;
  p99: number;
  mean: number;
  max: number;
}

export function stats(ms: ArrayLike<number>): LatencyStats {
  const v = Float64Array.from(ms).sort();
  const q = (p: number): number => v[Math.min(v.length - 1, Math.floor(p * v.length))] ?? NaN;
  let sum = 0;
  for (const x of v) sum += x;
  return { median: q(0.5), p95: q(0.95), p99: q(0.99), mean: sum / Math.max(1, v.length), max: v[v.length - 1] ?? NaN };
}

function inputOf(rec: Recording, i: number): PipelineInput {
  const f = i % rec.frameCount;
  if (!rec.present[f]) return {};
  return {
    positions: rec.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE),
    confidence: rec.confidence.subarray(f * JOINT_COUNT, (f + 1) * JOINT_COUNT),
  };
}

/**
 * Per-frame latency of the live path, whole and per stage, over `frames` frames of the recording
 * (looped), after `warmup` frames that are not counted. `group` 1 steps one frame at a time
 * (createPipeline().step); more steps that many frames together (stepMany, as a pose estimate releases
 * a few ticks at once), each frame's figure being its group's time over its size. `groupMs` is the
 * whole group's time: how long the worker is busy per estimate.
 */
export async function measureLatency(
  models: Models,
  settings: PipelineSettings,
  rec: Recording,
  clock: () => number,
  frames = 3000,
  warmup = 300,
  group = 1,
): Promise<{
  frames: number;
  group: number;
  total: LatencyStats;
  groupMs: LatencyStats;
  stages: Record<Stage, LatencyStats>;
}> {
  const p = createPipeline(models, settings, { fps: rec.fps, clock });
  const g = Math.max(1, Math.floor(group));
  for (let i = 0; i < warmup; i += g) {
    if (g === 1) await p.step(inputOf(rec, i));
    else await p.stepMany(Array.from({ length: g }, (_, k) => inputOf(rec, i + k)));
  }
  const n = Math.ceil(frames / g) * g;
  const total = new Float64Array(n);
  const whole = new Float64Array(n / g);
  const per = STAGES.map(() => new Float64Array(n));
  for (let i = 0; i < n; i += g) {
    const t0 = clock();
    if (g === 1) await p.step(inputOf(rec, warmup + i));
    else {
      const rs = await p.stepMany(Array.from({ length: g }, (_, k) => inputOf(rec, warmup + i + k)));
      for (const r of rs) if (!('output' in r)) throw r.error;
    }
    const ms = clock() - t0;
    whole[i / g] = ms;
    total.fill(ms / g, i, i + g);
    // The stage times of the group's last frame (its shared stages shared out), for each of its frames.
    const s = p.stageMs!;
    for (let k = 0; k < STAGES.length; k++) per[k]!.fill(s[k]!, i, i + g);
  }
  return {
    frames: n,
    group: g,
    total: stats(total),
    groupMs: stats(whole),
    stages: Object.fromEntries(STAGES.map((name, k) => [name, stats(per[k]!)])) as Record<Stage, LatencyStats>,
  };
}

/** Frames per second of scoreRecording (batched autoencoder) over the whole recording. */
export async function measureThroughput(
  models: Models,
  settings: PipelineSettings,
  rec: Recording,
  clock: () => number,
  batch = 256,
): Promise<{ frames: number; ms: number; fps: number }> {
  const t0 = clock();
  await scoreRecording(rec, models, settings, () => undefined, { batch });
  const ms = clock() - t0;
  return { frames: rec.frameCount, ms, fps: (rec.frameCount / ms) * 1000 };
}

/**
 * Live frames for a long while (an hour is 108,000 frames), so the caller can read the heap before and
 * after; `every` frames, onProgress gets the frame count (to sample memory on the way).
 */
export async function simulateLive(
  models: Models,
  settings: PipelineSettings,
  rec: Recording,
  frames: number,
  onProgress?: (frame: number) => void,
  every = 18_000,
): Promise<void> {
  const p = createPipeline(models, settings, { fps: rec.fps });
  for (let i = 0; i < frames; i++) {
    await p.step(inputOf(rec, i));
    if (onProgress && (i + 1) % every === 0) onProgress(i + 1);
  }
}

/**
 * A long recording from short ones: each played forward then backward (so it joins itself smoothly),
 * with a second of nobody between them (people walk off and on), repeated to `frames` frames.
 */
export function tileRecordings(parts: readonly Recording[], frames: number, gap = 30): Recording {
  const rec = emptyRecording(frames, {
    format: 'bench',
    bodiesSeen: ['tiled'],
    bodyChosen: 'tiled',
    sourceFps: 30,
    resampled: false,
    warnings: [],
  });
  let f = 0;
  outer: for (;;) {
    for (const part of parts) {
      const forward = [...Array(part.frameCount).keys()];
      const there = [...forward, ...forward.slice().reverse()];
      for (const src of there) {
        if (f >= frames) break outer;
        if (part.present[src]) {
          rec.positions.set(part.positions.subarray(src * FEATURE_SIZE, (src + 1) * FEATURE_SIZE), f * FEATURE_SIZE);
          rec.confidence.set(part.confidence.subarray(src * JOINT_COUNT, (src + 1) * JOINT_COUNT), f * JOINT_COUNT);
          rec.present[f] = 1;
        }
        f++;
      }
      f += gap;
      if (f >= frames) break outer;
    }
  }
  return rec;
}
