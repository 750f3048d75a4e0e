/*
 * The lite pose model against the full one (#19: a lighter model for weak PCs), in headless Chromium:
 * `npx tsx bench/pose-models.bench.ts` (or `npm run bench -- pose-models`). Every frame of both
 * fake-camera clips (tests/fixtures/camera/person-video.ts: a real person, 480x360, 15 fps) goes through
 * each bundle the app ships (MediaPipe Tasks, VIDEO mode, CPU delegate, as the live worker runs it),
 * then through the live path with the clip's own clock (bench/browser/pose-models.ts). Prints, per clip:
 * the time a frame takes, how far lite's landmarks are from full's (pixels in the image; centimetres
 * on our 25 joints, which is what the detector reads), the frames each finds a person in, and our
 * flags (frames of the live path with a part replaced, and the frames where the two disagree). The
 * person does nothing impolite, so every flag is a false alarm. Asserts nothing.
 */
import { join } from 'node:path';
import { createServer } from 'vite';
import { openAppAt } from '../tests/e2e/helpers/app.js';
import { ROOT, freePort } from '../tests/e2e/helpers/serve.js';
import { personInOutVideo, personVideo } from '../tests/fixtures/camera/person-video.js';
import type { ClipRun, ModelRun } from './browser/pose-models.js';
import { recordResult, type Json } from './result.js';

const quantile = (xs: number[], p: number): number => {
  const v = xs.filter(Number.isFinite).sort((a, b) => a - b);
  return v.length ? v[Math.min(v.length - 1, Math.floor(p * v.length))]! : Number.NaN;
};
const mean = (xs: number[]): number => xs.reduce((a, b) => a + b, 0) / Math.max(1, xs.length);
const f1 = (x: number): string => (Number.isFinite(x) ? x.toFixed(1) : '-');

/** Per frame both found a person in: the mean distance over the points (2-D pixels, or 3-D m -> cm). */
function pointError(a: (number[] | null)[], b: (number[] | null)[], dim: number, scale: number): number[] {
  const out: number[] = [];
  for (let i = 0; i < Math.min(a.length, b.length); i++) {
    const p = a[i];
    const q = b[i];
    if (!p || !q) continue;
    let sum = 0;
    const n = p.length / dim;
    for (let k = 0; k < n; k++) {
      let d = 0;
      for (let c = 0; c < dim; c++) d += (p[k * dim + c]! - q[k * dim + c]!) ** 2;
      sum += Math.sqrt(d);
    }
    out.push((sum / n) * scale);
  }
  return out;
}

const videos = [personVideo(), personInOutVideo()];
const port = await freePort();
const server = await createServer({
  root: ROOT,
  configFile: join(ROOT, 'vite.config.ts'),
  logLevel: 'warn',
  server: { host: '127.0.0.1', port, strictPort: true, open: false },
});
await server.listen();
const clips = videos.map((v) => `/@fs${v}`).join(',');
const s = await openAppAt(
  `http://127.0.0.1:${port}/`,
  `bench/browser/pose-models.html?clips=${encodeURIComponent(clips)}`,
);
try {
  const r = (await s.page.evaluate('window.__poseBench')) as { userAgent: string; clips: ClipRun[] };
  console.log(`# pose models, full against lite (headless Chromium main thread, MediaPipe Tasks CPU delegate)`);
  console.log(r.userAgent);
  const figures: Record<string, Json> = {};
  for (const c of r.clips) {
    const by = Object.fromEntries(c.runs.map((m) => [m.model, m])) as Record<'full' | 'lite', ModelRun>;
    const { full, lite } = by;
    const px = pointError(lite.image, full.image, 2, 1);
    const cm = pointError(lite.joints, full.joints, 3, 100);
    const found = (m: ModelRun): number => m.joints.filter(Boolean).length;
    const flaggedFrames = (m: ModelRun): number => m.flagged.filter((f) => f && f.length > 0).length;
    const bodyFrames = (m: ModelRun): number => m.flagged.filter((f) => f !== null).length;
    let disagree = 0;
    for (let i = 0; i < Math.min(full.flagged.length, lite.flagged.length); i++) {
      const a = (full.flagged[i] ?? []).join();
      const b = (lite.flagged[i] ?? []).join();
      if (a !== b) disagree++;
    }
    const parts = (m: ModelRun): Record<string, number> => {
      const n: Record<string, number> = {};
      for (const f of m.flagged) for (const p of f ?? []) n[p] = (n[p] ?? 0) + 1;
      return n;
    };
    console.log(`\n${c.clip}: ${c.frames} frames ${c.width}x${c.height} at ${c.fps} fps`);
    // With a person in view the tracker follows him and the detector rests; without one it runs every frame.
    const withPerson = (m: ModelRun): number[] => m.detectMs.filter((_, i) => m.joints[i]);
    const without = (m: ModelRun): number[] => m.detectMs.filter((_, i) => !m.joints[i]);
    for (const m of [full, lite]) {
      console.log(
        `  ${m.model.padEnd(4)}  detect median ${f1(quantile(m.detectMs, 0.5))} ms, p95 ${f1(quantile(m.detectMs, 0.95))} ms` +
          ` (with him in view ${f1(quantile(withPerson(m), 0.5))}, nobody ${f1(quantile(without(m), 0.5))});` +
          ` person in ${found(m)}/${c.frames} frames; flagged ${flaggedFrames(m)}/${bodyFrames(m)} output frames ${JSON.stringify(parts(m))}`,
      );
    }
    console.log(
      `  lite against full: landmarks ${f1(quantile(px, 0.5))} px median, ${f1(quantile(px, 0.95))} p95 (mean over 33 points a frame);` +
        ` our joints ${f1(quantile(cm, 0.5))} cm median, ${f1(quantile(cm, 0.95))} p95; flags differ in ${disagree}/${full.flagged.length} frames`,
    );
    const detect = (m: ModelRun): Json => ({
      medianMs: quantile(m.detectMs, 0.5),
      p95Ms: quantile(m.detectMs, 0.95),
      meanMs: mean(m.detectMs),
      withPersonMedianMs: quantile(withPerson(m), 0.5),
      nobodyMedianMs: quantile(without(m), 0.5),
    });
    figures[c.clip.replace(/\.y4m$/, '')] = {
      frames: c.frames,
      detect: { full: detect(full), lite: detect(lite) },
      personFrames: { full: found(full), lite: found(lite) },
      landmarkPx: { median: quantile(px, 0.5), p95: quantile(px, 0.95), frames: px.length },
      jointCm: { median: quantile(cm, 0.5), p95: quantile(cm, 0.95), frames: cm.length },
      flaggedFrames: { full: flaggedFrames(full), lite: flaggedFrames(lite), outOf: bodyFrames(full) },
      flaggedParts: { full: parts(full), lite: parts(lite) },
      flagsDiffer: disagree,
    };
  }
  if (s.offOrigin.length) console.log(`requests outside the origin (aborted): ${s.offOrigin.join(', ')}`);
  recordResult('pose-models', { userAgent: r.userAgent, clips: figures }, { delegate: 'CPU', thread: 'main' });
} catch (e) {
  console.log(`pose models bench failed: ${(e as Error).message}`);
  if (s.errors.length) console.log(s.errors.join('\n'));
  process.exitCode = 1;
} finally {
  await s.close();
  await server.close();
}
