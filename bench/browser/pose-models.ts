/*
 * Browser half of bench/pose-models.bench.ts: every frame of the fake-camera clips (y4m, decoded here
 * with the live worker's own I420 conversion) through each pose bundle the app ships (MediaPipe Tasks,
 * VIDEO mode, CPU delegate, as the live worker runs it), then each model's estimates through the live
 * path (LiveFeed's presence rule and 30 fps resampler, the trained models, stepMany) with the clip's
 * own times, so both models' flags come from the same frames and clock.
 */
import { FilesetResolver, type NormalizedLandmark, PoseLandmarker } from '@mediapipe/tasks-vision';
import { JOINT_COUNT, PART_NAMES } from '../../src/core/index.js';
import { mapPoseLandmarks } from '../../src/io/index.js';
import {
  frameToRgba,
  LANDMARKER_OPTIONS,
  LiveFeed,
  POSE_MODEL_NAMES,
  POSE_MODELS,
  type PoseModelName,
} from '../../src/live/index.js';
import { loadModels, urlModelSource } from '../../src/models/index.js';
import { createPipeline, LIVE_BLEND } from '../../src/pipeline/index.js';
import { validateSettings } from '../../src/pipeline/settings.js';

export interface ModelRun {
  model: PoseModelName;
  /** Per frame: detect ms, the 33 image landmarks (x, y in pixels) or null, our 25 joints (m) or null. */
  detectMs: number[];
  image: (number[] | null)[];
  joints: (number[] | null)[];
  /** Per 30 fps output frame of the live path: the flagged parts (names), or null without a body. */
  flagged: (string[] | null)[];
}

export interface ClipRun {
  clip: string;
  width: number;
  height: number;
  fps: number;
  frames: number;
  runs: ModelRun[];
}

interface Y4m {
  width: number;
  height: number;
  fps: number;
  frames: Uint8Array[];
}

function parseY4m(bytes: Uint8Array): Y4m {
  const headerEnd = bytes.indexOf(0x0a);
  const header = new TextDecoder().decode(bytes.subarray(0, headerEnd)).split(' ');
  if (header[0] !== 'YUV4MPEG2') throw new Error('not a y4m file');
  const field = (c: string): string | undefined => header.find((h) => h.startsWith(c))?.slice(1);
  const width = Number(field('W'));
  const height = Number(field('H'));
  const [num, den] = (field('F') ?? '15:1').split(':').map(Number);
  const colour = field('C') ?? '420';
  if (!colour.startsWith('420')) throw new Error(`y4m colour space ${colour}: only 4:2:0 is read`);
  const size = width * height * 1.5;
  const frames: Uint8Array[] = [];
  let at = headerEnd + 1;
  while (at < bytes.length) {
    const eol = bytes.indexOf(0x0a, at);
    if (eol < 0) break;
    at = eol + 1;
    if (at + size > bytes.length) break;
    frames.push(bytes.subarray(at, at + size));
    at += size;
  }
  return { width, height, fps: num! / den!, frames };
}

/** Each landmarker's clock (ms): VIDEO mode needs it to go on rising from one clip to the next. */
const clockOf: Record<string, number> = {};

async function runClip(url: string, landmarkers: Record<PoseModelName, PoseLandmarker>): Promise<ClipRun> {
  const clip = parseY4m(new Uint8Array(await (await fetch(url)).arrayBuffer()));
  const { width, height, fps } = clip;
  const planes = [
    { offset: 0, stride: width },
    { offset: width * height, stride: width / 2 },
    { offset: width * height * 1.25, stride: width / 2 },
  ];
  const models = await loadModels(urlModelSource(new URL('/models/', location.href).href));
  const runs: ModelRun[] = [];
  for (const model of POSE_MODEL_NAMES) {
    const lm = landmarkers[model];
    const run: ModelRun = { model, detectMs: [], image: [], joints: [], flagged: [] };
    const feed = new LiveFeed();
    const start = (clockOf[model] ?? 0) + 5000;
    const pipeline = createPipeline(models, validateSettings({}), { fps: feed.fps, liveBlend: LIVE_BLEND });
    // Twice through the clip, the first time to warm up (MediaPipe's tracker, the pipeline): counted the second.
    for (let pass = 0; pass < 2; pass++) {
      for (let i = 0; i < clip.frames.length; i++) {
        const time = start + (pass * clip.frames.length + i) * (1000 / fps);
        clockOf[model] = time;
        const rgba = frameToRgba({ format: 'I420', data: clip.frames[i]!, planes, width, height }, 640);
        const image = new ImageData(rgba.pixels, rgba.width, rgba.height);
        const t0 = performance.now();
        const result = lm.detectForVideo(image, Math.round(time));
        const ms = performance.now() - t0;
        const world = result.worldLandmarks[0];
        const pose = world ? mapPoseLandmarks(world) : null;
        const ticks = feed.estimate(time, pose, time);
        const outputs = await pipeline.stepMany(ticks);
        if (pass === 0) continue;
        run.detectMs.push(ms);
        const points: NormalizedLandmark[] | undefined = result.landmarks[0];
        run.image.push(points ? points.flatMap((p) => [p.x * width, p.y * height]) : null);
        run.joints.push(pose ? Array.from(pose.positions) : null);
        for (const o of outputs) {
          if (!('output' in o)) throw o.error;
          if (o.output) run.flagged.push(o.output.present ? o.output.flaggedParts.slice() : null);
        }
      }
    }
    runs.push(run);
  }
  return { clip: url.split('/').pop()!, width, height, fps, frames: clip.frames.length, runs };
}

async function run(): Promise<{ userAgent: string; clips: ClipRun[]; parts: readonly string[]; joints: number }> {
  const params = new URLSearchParams(location.search);
  const clips = (params.get('clips') ?? '').split(',').filter(Boolean);
  const fileset = await FilesetResolver.forVisionTasks(new URL('/vendor/mediapipe/wasm', location.href).href);
  const landmarkers = {} as Record<PoseModelName, PoseLandmarker>;
  for (const model of POSE_MODEL_NAMES) {
    landmarkers[model] = await PoseLandmarker.createFromOptions(fileset, {
      baseOptions: { modelAssetPath: `/vendor/mediapipe/${POSE_MODELS[model].file}`, delegate: 'CPU' },
      ...LANDMARKER_OPTIONS,
    });
  }
  const out: ClipRun[] = [];
  for (const c of clips) out.push(await runClip(c, landmarkers));
  return { userAgent: navigator.userAgent, clips: out, parts: PART_NAMES, joints: JOINT_COUNT };
}

(window as unknown as { __poseBench: Promise<unknown> }).__poseBench = run();
