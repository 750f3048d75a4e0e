/*
 * Loading a long Azure Kinect offline_processor JSON: `npx tsx bench/io-azure.bench.ts` (or via
 * bench/run.ts). Prints numbers, asserts nothing.
 *   1. writes an 18,000-frame (10 min at 30 fps) one-body file to /tmp/decorum-bench/, numbers printed
 *      like nlohmann does (float32 values as doubles), so it is the size of a real one (~13 KB a frame);
 *   2. loads it with readRecordingFile in a fresh `node --expose-gc` process and reports the load time
 *      (wall and CPU: the machine may be shared), throughput and memory: peak RSS (the OS's maxRSS) and
 *      peak heap / array buffers sampled every 10 ms, each above the process's idle baseline, and what
 *      the Recording keeps after a final GC.
 */
import { spawnSync } from 'node:child_process';
import { mkdirSync, statSync } from 'node:fs';
import { decodePose } from '../src/core/features/pose-features.js';
import { emptyRecording } from '../src/core/recording/recording.js';
import { Random } from '../src/core/random.js';
import { FEATURE_SIZE, JOINT_COUNT } from '../src/core/skeleton/joints.js';
import { DEFAULT_BONE_LENGTH } from '../src/core/skeleton/rest.js';
import { writeAzureJson } from '../src/io/azure-json-writer.js';
import { readRecordingFile } from '../src/io/node/read-recording-file.js';
import { writeTextFile } from '../src/io/node/write-text-file.js';
import { recordResult } from './result.js';

const FRAMES = 18_000;
const DIR = '/tmp/decorum-bench';
const FILE = `${DIR}/azure-${FRAMES}.json`;
const MB = 2 ** 20;
const mb = (b: number): string => `${(b / MB).toFixed(1)} MB`;

if (process.argv.includes('--measure')) await measure(process.argv[process.argv.indexOf('--measure') + 1]!);
else await main();

async function main(): Promise<void> {
  mkdirSync(DIR, { recursive: true });
  const t0 = performance.now();
  await writeTextFile(FILE, writeAzureJson(motion(FRAMES), { fullPrecision: true }));
  const size = statSync(FILE).size;
  const perFrame = `${(size / FRAMES / 1024).toFixed(1)} KB a frame`;
  console.log(
    `generated ${FILE}: ${FRAMES} frames, ${mb(size)} (${perFrame}) in ${((performance.now() - t0) / 1000).toFixed(1)} s`,
  );

  // A fresh process so the numbers are the reader's alone (not this process's generation buffers).
  const args = ['--expose-gc', '--import', 'tsx', new URL(import.meta.url).pathname, '--measure', FILE];
  const child = spawnSync(process.execPath, args, { encoding: 'utf8', maxBuffer: 1 << 20 });
  if (child.status !== 0) throw new Error(`measuring process failed: ${child.stderr}`);
  const r = JSON.parse(child.stdout.trim().split('\n').pop()!) as Measured;
  const wall = r.ms / 1000;
  const cpu = r.cpuMs / 1000;
  console.log(
    `readRecordingFile: ${r.frames} frames (${r.present} with a body) in ${wall.toFixed(2)} s wall, ${cpu.toFixed(2)} s CPU`,
  );
  console.log(
    `  ${(size / MB / wall).toFixed(0)} MB/s, ${(r.frames / wall).toFixed(0)} frames/s wall; ` +
      `${(size / MB / cpu).toFixed(0)} MB/s per CPU second`,
  );
  console.log(
    `  peak RSS ${mb(r.maxRss)} (baseline ${mb(r.baseRss)}, so +${mb(r.maxRss - r.baseRss)}) for a ${mb(size)} file`,
  );
  console.log(`  sampled peaks above baseline: heap +${mb(r.peakHeap)}, array buffers +${mb(r.peakBuffers)}`);
  console.log(
    `  kept after GC: +${mb(r.keptHeap + r.keptBuffers)} (the Recording's typed arrays are ${mb(r.recordingBytes)})`,
  );
  recordResult(
    'io-azure',
    {
      fileMb: size / MB,
      frames: r.frames,
      framesWithBody: r.present,
      wallS: wall,
      cpuS: cpu,
      mbPerS: size / MB / wall,
      framesPerS: r.frames / wall,
      peakRssMb: r.maxRss / MB,
      baselineRssMb: r.baseRss / MB,
      peakHeapAboveMb: r.peakHeap / MB,
      peakBuffersAboveMb: r.peakBuffers / MB,
      keptAfterGcMb: (r.keptHeap + r.keptBuffers) / MB,
      recordingMb: r.recordingBytes / MB,
    },
    { frames: FRAMES },
  );
}

interface Measured {
  frames: number;
  present: number;
  ms: number;
  cpuMs: number;
  baseRss: number;
  maxRss: number;
  peakHeap: number;
  peakBuffers: number;
  keptHeap: number;
  keptBuffers: number;
  recordingBytes: number;
}

/** A 10-minute performance: smooth random joint rotations, a slow walk around, default bone lengths. */
function motion(frames: number) {
  const rnd = new Random(7);
  const phase = Float64Array.from({ length: FEATURE_SIZE }, () => rnd.uniform(0, 2 * Math.PI));
  const amp = Float64Array.from({ length: FEATURE_SIZE }, () => rnd.uniform(0.05, 0.4));
  const info = {
    format: 'bench',
    source: 'bench.mkv',
    bodiesSeen: ['1'],
    bodyChosen: '1',
    sourceFps: 30,
    resampled: false,
    warnings: [],
  };
  const rec = emptyRecording(frames, info);
  const f = new Float64Array(FEATURE_SIZE);
  for (let i = 0; i < frames; i++) {
    const t = i / 30;
    for (let k = 0; k < FEATURE_SIZE; k++) f[k] = amp[k]! * Math.sin(t * 0.9 + phase[k]!);
    const position: [number, number, number] = [Math.sin(t / 20), 0.95, -2.5 + 0.5 * Math.cos(t / 27)];
    const root = { position, heading: 0.4 * Math.sin(t / 15) };
    rec.positions.set(decodePose(f, root, DEFAULT_BONE_LENGTH) as Float64Array, i * JOINT_COUNT * 3);
    rec.present[i] = 1;
    for (let j = 0; j < JOINT_COUNT; j++) rec.confidence[i * JOINT_COUNT + j] = rnd.next() < 0.05 ? 0.5 : 1;
  }
  return rec;
}

async function measure(file: string): Promise<void> {
  const gc = (globalThis as { gc?: () => void }).gc;
  if (!gc) throw new Error('run with --expose-gc');
  gc();
  const base = process.memoryUsage();
  let peakHeap = 0;
  let peakBuffers = 0;
  const sample = (): void => {
    const m = process.memoryUsage();
    peakHeap = Math.max(peakHeap, m.heapUsed - base.heapUsed);
    peakBuffers = Math.max(peakBuffers, m.arrayBuffers - base.arrayBuffers);
  };
  const timer = setInterval(sample, 10);
  const t0 = performance.now();
  const cpu0 = process.cpuUsage();
  const rec = await readRecordingFile(file);
  const ms = performance.now() - t0;
  const cpu = process.cpuUsage(cpu0);
  clearInterval(timer);
  sample();
  gc();
  const after = process.memoryUsage();
  const present = rec.present.reduce((a, b) => a + b, 0);
  const recordingBytes = [rec.positions, rec.confidence, rec.present, rec.timestamps].reduce(
    (n, a) => n + a.byteLength,
    0,
  );
  const out: Measured = {
    frames: rec.frameCount,
    present,
    ms,
    cpuMs: (cpu.user + cpu.system) / 1000,
    baseRss: base.rss,
    maxRss: process.resourceUsage().maxRSS * 1024,
    peakHeap,
    peakBuffers,
    keptHeap: after.heapUsed - base.heapUsed,
    keptBuffers: after.arrayBuffers - base.arrayBuffers,
    recordingBytes,
  };
  console.log(JSON.stringify(out));
}
