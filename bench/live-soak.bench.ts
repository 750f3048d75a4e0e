/*
 * Soak of the live loop in Node: `npx tsx --expose-gc bench/live-soak.bench.ts`. Prints numbers,
 * asserts nothing. The loop is the live worker's, minus MediaPipe and the camera: generated motion (a
 * day of the receptionist, people coming and going) as MediaPipe world landmarks with jitter, at a
 * 24 fps camera with dropped frames -> mapPoseLandmarks -> LiveResampler (30 fps) -> pipeline.step ->
 * LiveChunkBuilder -> LiveWindow (the page's bounded window), with a take recorded for part of it.
 * Prints heap at the start, every few minutes of live time and at the end; step latency; throughput.
 *   LIVE_SOAK_MINUTES  live minutes to simulate (default 20)
 *   DECORUM_MODELS     model folder (default models/)
 */
import { FEATURE_SIZE } from '../src/core/skeleton/joints.js';
import { Random } from '../src/core/random.js';
import { loadCliModels } from '../src/cli/commands/score-command.js';
import { landmarksFromSkeleton, mapPoseLandmarks } from '../src/io/mediapipe-landmarks.js';
import type { MappedPose } from '../src/io/mediapipe-landmarks.js';
import { LiveChunkBuilder } from '../src/live/live-chunk.js';
import { LiveWindow } from '../src/live/live-window.js';
import { LiveResampler } from '../src/live/resampler.js';
import { TickDelay } from '../src/live/tick-delay.js';
import { TakeRecorder } from '../src/live/take.js';
import type { Models } from '../src/models/model-types.js';
import { createPipeline } from '../src/pipeline/index.js';
import { validateSettings } from '../src/pipeline/settings.js';
import { generate } from '../src/synth/generate.js';
import { recordResult } from './result.js';

const mb = (b: number): string => `${(b / 2 ** 20).toFixed(1)} MB`;
const gc = (globalThis as { gc?: () => void }).gc;
const heap = (): number => {
  gc?.();
  return process.memoryUsage().heapUsed;
};

let models: Models;
try {
  models = await loadCliModels(process.env.DECORUM_MODELS);
} catch (e) {
  console.log(`live soak: skipped (${(e as Error).message})`);
  process.exit(0);
}

const minutes = Number(process.env.LIVE_SOAK_MINUTES ?? 20);
const CAMERA_FPS = 24;
console.log(`# live soak: ${minutes} min of live time, ${CAMERA_FPS} fps camera, 10% of camera frames dropped`);

// Ten minutes of motion, looped; a person leaves for 5 s every minute (idle motion, then a blend back).
const motion = generate({ scenario: 'day', seconds: 600, seed: 11 }).recording;
const rng = new Random(5);
const pipeline = createPipeline(models, validateSettings({}), { fps: 30 });
const held = new TickDelay();
const resampler = new LiveResampler();
const win = new LiveWindow();
const mapped: MappedPose = { positions: new Float32Array(FEATURE_SIZE), confidence: new Float32Array(25) };
let take: TakeRecorder | null = null;

// Allocated before the first heap reading, so the bench's own bookkeeping does not count as growth.
const stepMs = new Float64Array(Math.ceil(minutes * 60 * 30) + 64);
const h0 = heap();
console.log(`heap at the start: ${mb(h0)}`);
let ticks = 0;
let framesIn = 0;
const t0 = performance.now();
const total = Math.round(minutes * 60 * CAMERA_FPS);
let nextReport = 5 * 60 * CAMERA_FPS;
const heapAt: { minute: number; heapMb: number; windowFrames: number }[] = [];
for (let k = 0; k < total; k++) {
  if (rng.next() < 0.1) continue; // dropped while the pose model was busy
  const t = k / CAMERA_FPS;
  const away = t % 60 > 55;
  const src = Math.floor(t * 30) % motion.frameCount;
  let pose: MappedPose | null = null;
  if (!away && motion.present[src]) {
    const lm = landmarksFromSkeleton(motion.positions.subarray(src * FEATURE_SIZE, (src + 1) * FEATURE_SIZE));
    for (const l of lm) {
      // A few millimetres of estimation noise, and visibility that wavers.
      l.x += rng.normal(0, 0.004);
      l.y += rng.normal(0, 0.004);
      l.z += rng.normal(0, 0.008);
      l.visibility = 0.7 + 0.3 * rng.next();
    }
    pose = mapPoseLandmarks(lm, { out: mapped });
  }
  framesIn++;
  const out = resampler.push(t, pose?.positions ?? null, pose?.confidence ?? null);
  const b = new LiveChunkBuilder(Math.max(1, out.length));
  for (const tick of out) {
    const s0 = performance.now();
    const o = await pipeline.step({ positions: tick.positions, confidence: tick.confidence });
    if (ticks < stepMs.length) stepMs[ticks] = performance.now() - s0;
    held.push(tick, true);
    if (o) b.add(held.take().tick, o);
    ticks++;
  }
  const { chunk } = b.take();
  win.append(chunk);
  // Record a 3-minute take in the middle of each 10 minutes, then drop it (as if saved).
  const minute = Math.floor(t / 60) % 10;
  if (minute === 4 && !take) take = new TakeRecorder();
  if (take) take.add(chunk);
  if (minute === 7 && take) take = null;
  if (k >= nextReport) {
    const hb = heap();
    heapAt.push({ minute: t / 60, heapMb: hb / 2 ** 20, windowFrames: win.length });
    console.log(
      `  ${(t / 60).toFixed(0).padStart(3)} min: heap ${mb(hb)}, window ${win.length} frames (${win.dropped} dropped so far)`,
    );
    nextReport += 5 * 60 * CAMERA_FPS;
  }
}
const wall = (performance.now() - t0) / 1000;
take = null;
const h1 = heap();
const sorted = stepMs.subarray(0, Math.min(ticks, stepMs.length)).sort();
const q = (p: number): string => sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))]!.toFixed(3);
console.log(
  `camera frames in ${framesIn}, 30 fps frames through the pipeline ${ticks} in ${wall.toFixed(1)} s (${(ticks / wall).toFixed(0)} frames/s, ${(ticks / wall / 30).toFixed(1)}x real time)`,
);
console.log(`pipeline.step: median ${q(0.5)}  p99 ${q(0.99)}  max ${sorted[sorted.length - 1]!.toFixed(2)} ms`);
recordResult(
  'live-soak',
  {
    cameraFramesIn: framesIn,
    pipelineFrames: ticks,
    wallS: wall,
    framesPerS: ticks / wall,
    realTimeFactor: ticks / wall / 30,
    stepMsMedian: Number(q(0.5)),
    stepMsP99: Number(q(0.99)),
    stepMsMax: sorted[sorted.length - 1]!,
    heapMbStart: h0 / 2 ** 20,
    heapMbEnd: h1 / 2 ** 20,
    heapExact: !!gc,
    heapAt,
  },
  { liveMinutes: minutes, cameraFps: CAMERA_FPS, droppedShare: 0.1 },
);
console.log(
  `heap: ${mb(h0)} at the start, ${mb(h1)} at the end (${h1 >= h0 ? '+' : ''}${mb(h1 - h0)})${gc ? '' : ' (run with --expose-gc for exact numbers)'}`,
);
