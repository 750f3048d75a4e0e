/*
 * The live view end to end in headless Chromium: `npx tsx bench/live-camera.bench.ts` (or
 * `npm run bench -- live-camera`). The built app in kiosk mode with Chromium's fake camera playing the
 * test clip of a real person (tests/fixtures/camera/person-video.ts, 15 fps); for each pose delegate it
 * reads the stats the overlay chip shows (camera fps, pose fps, camera-to-avatar latency, pose
 * estimation and pipeline time per frame, dropped frames) once a second and prints their medians and
 * worst, and the latency per hop (capture, estimate, resample, lookahead, pipeline, playout: they add
 * up to it; draw comes on top), from stage times each frame carries (src/live/frame-stamps.ts). Prints
 * numbers, asserts nothing.
 *
 * The delegate that actually ran is printed: without a usable GPU in the worker (this build machine:
 * SwiftShader, --disable-gpu) a GPU request falls back to the CPU, and its numbers are CPU numbers.
 *   LIVE_BENCH_SECONDS   seconds measured per delegate (default 20)
 *   LIVE_BENCH_LOOKAHEAD the live view's ?lookahead= (default: the model's; 0 shows what the delay costs)
 *   LIVE_BENCH_DELEGATES comma-separated, default "cpu,gpu"
 *   LIVE_BENCH_POSE      pose models, comma-separated, default "full" ("full,lite" runs both in turn; a
 *                        lite run is recorded as `<delegate>-lite`)
 * bench/results/live-camera.json keeps the default run at the top of `figures` and a run with
 * LIVE_BENCH_LOOKAHEAD=n under `figures.lookahead<n>` (with its own settings): each run replaces only
 * its own part, so the default and the lookahead-0 runs are both on record.
 */
import { openLiveApp, waitForPhase } from '../tests/fixtures/camera/chromium.js';
import { personVideo } from '../tests/fixtures/camera/person-video.js';
import { buildIfStale, serveDist } from '../tests/e2e/helpers/serve.js';
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { RESULTS_DIR, recordResult, type Json } from './result.js';
import { HOPS, type HopTimes } from '../src/live/index.js';

interface Sample {
  cameraFps: number;
  poseFps: number;
  latencyMs: number;
  detectMs: number;
  stepMs: number;
  dropped: number;
  frames: number;
  delegate: string | null;
  hops: HopTimes;
  hopsAtMedian: HopTimes;
}

const seconds = Number(process.env.LIVE_BENCH_SECONDS ?? 20);
const delegates = (process.env.LIVE_BENCH_DELEGATES ?? 'cpu,gpu')
  .split(',')
  .map((d) => d.trim())
  .filter(Boolean);
const poses = (process.env.LIVE_BENCH_POSE ?? 'full')
  .split(',')
  .map((p) => p.trim())
  .filter((p) => p === 'full' || p === 'lite');
const runs = delegates.flatMap((d) => poses.map((pose) => ({ d, pose, key: pose === 'full' ? d : `${d}-${pose}` })));
const quantile = (xs: number[], p: number): number => {
  const v = xs.filter(Number.isFinite).sort((a, b) => a - b);
  return v.length ? v[Math.min(v.length - 1, Math.floor(p * v.length))]! : Number.NaN;
};
const f1 = (x: number): string => (Number.isFinite(x) ? x.toFixed(1) : '-');

const figures: { [delegate: string]: Json } = {};
buildIfStale();
const server = await serveDist();
try {
  for (const { d, pose, key } of runs) {
    // A small screen keeps the software renderer from starving pose estimation (as in the e2e tests).
    const la = process.env.LIVE_BENCH_LOOKAHEAD;
    const s = await openLiveApp(
      server.url,
      `?kiosk=1&stats=1&delegate=${d}&pose=${pose}${la ? `&lookahead=${la}` : ''}`,
      {
        video: personVideo(),
        viewport: { width: 800, height: 500 },
      },
    );
    try {
      await waitForPhase(s.page, 'running', 180_000);
      await s.page.waitForFunction(
        'window.decorumLive.stats().poseFps > 0 && window.decorumLive.stats().latencyMs > 0',
        null,
        { timeout: 180_000, polling: 500 },
      );
      const samples: Sample[] = [];
      for (let k = 0; k < seconds; k++) {
        await s.page.waitForTimeout(1000);
        samples.push((await s.page.evaluate('window.decorumLive.stats()')) as Sample);
      }
      const col = (key: keyof Sample): number[] => samples.map((x) => x[key] as number);
      const last = samples[samples.length - 1]!;
      const first = samples[0]!;
      console.log(
        `delegate ${d} (ran on ${last.delegate ?? '?'}), pose model ${pose}, ${seconds} s${la ? `, lookahead ${la}` : ''}:`,
      );
      console.log(
        `  camera ${f1(quantile(col('cameraFps'), 0.5))} fps, pose ${f1(quantile(col('poseFps'), 0.5))} fps (worst ${f1(quantile(col('poseFps'), 0))}), avatar frames ${((last.frames - first.frames) / Math.max(1, seconds - 1)).toFixed(1)}/s`,
      );
      console.log(
        `  camera to avatar: median ${f1(quantile(col('latencyMs'), 0.5))} ms, worst ${f1(quantile(col('latencyMs'), 1))} ms`,
      );
      console.log(
        `  pose estimation ${f1(quantile(col('detectMs'), 0.5))} ms a frame, pipeline ${quantile(col('stepMs'), 0.5).toFixed(2)} ms a 30 fps frame, ${last.dropped - first.dropped} camera frames dropped`,
      );
      // Each second's stats, then the median over the run: per-hop medians, and the breakdown of the
      // frames around the median latency (which adds up to it).
      const perHop = (pick: (x: Sample) => HopTimes): { [k: string]: number } =>
        Object.fromEntries(
          HOPS.map((h) => [
            `${h}Ms`,
            quantile(
              samples.map((x) => pick(x)[h]),
              0.5,
            ),
          ]),
        );
      const line = (v: { [k: string]: number }): string => {
        const sum = HOPS.filter((h) => h !== 'draw').reduce((a, h) => a + v[`${h}Ms`]!, 0);
        return `${HOPS.map((h) => `${h} ${f1(v[`${h}Ms`]!)}`).join(', ')}; sum without draw ${f1(sum)}`;
      };
      const hops = perHop((x) => x.hops);
      const hopsAtMedian = perHop((x) => x.hopsAtMedian);
      console.log(`  per hop, medians (ms): ${line(hops)}`);
      console.log(`  per hop, frames at the median latency (ms): ${line(hopsAtMedian)}`);
      figures[key] = {
        ranOn: last.delegate ?? null,
        poseModel: pose,
        cameraFps: quantile(col('cameraFps'), 0.5),
        poseFps: quantile(col('poseFps'), 0.5),
        poseFpsWorst: quantile(col('poseFps'), 0),
        avatarFramesPerS: (last.frames - first.frames) / Math.max(1, seconds - 1),
        latencyMsMedian: quantile(col('latencyMs'), 0.5),
        latencyMsWorst: quantile(col('latencyMs'), 1),
        detectMs: quantile(col('detectMs'), 0.5),
        stepMs: quantile(col('stepMs'), 0.5),
        droppedFrames: last.dropped - first.dropped,
        hops,
        hopsAtMedian,
      };
    } finally {
      await s.close();
    }
  }
} finally {
  await server.close();
}
const settings: { [k: string]: Json } = {
  seconds,
  delegates: delegates.join(','),
  poseModels: poses.join(','),
  lookahead: process.env.LIVE_BENCH_LOOKAHEAD ?? null,
  viewport: '800x500',
  clip: 'personVideo 480x360 15 fps',
};
// The other runs already on record stay: a lookahead run goes under its own key, the default on top.
const dir = process.env.DECORUM_BENCH_RESULTS ?? RESULTS_DIR;
const file = join(dir, 'live-camera.json');
const before =
  dir !== 'off' && existsSync(file)
    ? (JSON.parse(readFileSync(file, 'utf8')) as { figures: { [k: string]: Json }; settings: { [k: string]: Json } })
    : null;
const la = process.env.LIVE_BENCH_LOOKAHEAD;
if (la) {
  recordResult(
    'live-camera',
    { ...(before?.figures ?? {}), [`lookahead${la}`]: { settings, ...figures } },
    before?.settings ?? {},
  );
} else {
  const kept = Object.fromEntries(Object.entries(before?.figures ?? {}).filter(([k]) => k.startsWith('lookahead')));
  recordResult('live-camera', { ...figures, ...kept }, settings);
}
