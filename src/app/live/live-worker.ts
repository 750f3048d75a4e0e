/// <reference lib="webworker" />
// First: no request may leave the app's origin from this worker (see the module).
import { blocked } from './same-origin-fetch.js';
import { FilesetResolver, PoseLandmarker } from '@mediapipe/tasks-vision';
import { DecorumError, FEATURE_SIZE, JOINT_COUNT } from '../../core/index.js';
import { type MappedPose, mapPoseLandmarks } from '../../io/index.js';
import { loadModels, modelInfo, urlModelSource } from '../../models/index.js';
import { createPipeline, type FrameOutput, LIVE_BLEND, type Pipeline } from '../../pipeline/index.js';
import {
  type EstimateTimes,
  frameToRgba,
  isConvertible,
  LANDMARKER_OPTIONS,
  LiveChunkBuilder,
  LiveFeed,
  type LiveTick,
  NO_ESTIMATE,
  STAMP,
  STAMP_COUNT,
  TickDelay,
} from '../../live/index.js';
import type { Delegate, FromLive, LiveInit, ToLive } from './live-protocol.js';
import { libraryLog, markLibraryWarnings } from './library-log.js';

/**
 * The live worker: camera frame -> MediaPipe Pose Landmarker (VIDEO mode) -> our 25 joints -> 30 fps
 * ticks -> pipeline.step per tick -> outputs back to the page. Pose estimation takes tens of
 * milliseconds on a CPU; here it never blocks the page's render loop. Images are closed as soon as the
 * landmarks are out and never leave this worker.
 */
declare const self: DedicatedWorkerGlobalScope;

const post = (m: FromLive, transfer: Transferable[] = []): void => self.postMessage(m, transfer);
const messageOf = (e: unknown): string => (e instanceof Error ? e.message : String(e));

let landmarker: PoseLandmarker | null = null;
let pipeline: Pipeline | null = null;
/** The ticks the pipeline's lookahead holds back, to pair each output with its own. */
const held = new TickDelay();
/** Resampler behind the presence rule: missed and slow estimates of a person in view are not "nobody". */
const feed = new LiveFeed();
const mapped: MappedPose = { positions: new Float32Array(FEATURE_SIZE), confidence: new Float32Array(JOINT_COUNT) };
let lastTimestamp = -1;
let frameErrors = 0;
/** The first few errors of a kind, then one in a thousand: a kiosk must not pile up messages. */
const reportError = (): boolean => ++frameErrors <= 5 || frameErrors % 1000 === 0;

/** True when this worker's WebGL renders in software (SwiftShader, llvmpipe), or has none. */
function softwareWebGl(): boolean {
  try {
    if (typeof OffscreenCanvas === 'undefined') return true;
    const gl = new OffscreenCanvas(1, 1).getContext('webgl2');
    if (!gl) return true;
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const renderer = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? '');
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return /swiftshader|llvmpipe|softpipe|software/i.test(renderer);
  } catch {
    return false;
  }
}

// This worker runs MediaPipe alone: its own console.warn glog lines are marked as the library's too.
markLibraryWarnings();

async function createLandmarker(init: LiveInit): Promise<void> {
  const fileset = await FilesetResolver.forVisionTasks(init.wasmUrl.replace(/\/$/, ''), true);
  const make = (delegate: Delegate): Promise<PoseLandmarker> => {
    // MediaPipe's WASM prints its own log (TensorFlow Lite's "INFO: Created TensorFlow Lite XNNPACK
    // delegate for CPU.", glog lines) with console.error unless it is given a print and a printErr: its
    // loader passes self.Module to the Emscripten module and clears it after. See library-log.ts.
    (self as unknown as { Module?: object }).Module = libraryLog();
    return PoseLandmarker.createFromOptions(fileset, {
      baseOptions: { modelAssetPath: init.poseModelUrl, delegate },
      ...LANDMARKER_OPTIONS,
      ...(delegate === 'GPU' && typeof OffscreenCanvas !== 'undefined' ? { canvas: new OffscreenCanvas(1, 1) } : {}),
    });
  };
  // WebGL on a software rasterizer (no GPU, or a blocked one) runs the GPU delegate 20x slower than the
  // CPU delegate (bench/live-camera.bench.ts: ~1 s against ~50 ms a frame): use the CPU there.
  let delegate = init.delegate === 'GPU' && softwareWebGl() ? 'CPU' : init.delegate;
  try {
    landmarker = await make(delegate);
  } catch (e) {
    if (delegate !== 'GPU') throw e;
    // No usable WebGL in this worker: the CPU delegate always works.
    delegate = 'CPU';
    landmarker = await make(delegate);
  }
  post({ type: 'pose-ready', delegate });
}

async function init(msg: LiveInit): Promise<void> {
  const models = loadModels(urlModelSource(msg.modelsUrl)).then(
    (m) => {
      post({ type: 'models', info: modelInfo(m) });
      // Webcam estimates jump now and then, and people step in and leave: timed blends (see LIVE_BLEND).
      // The delay asked for, never beyond the model's calibrated lookahead (the kiosk must start regardless).
      const lookahead = Math.min(msg.lookahead ?? Number.POSITIVE_INFINITY, m.thresholds.lookaheadFrames ?? 0);
      pipeline = createPipeline(m, msg.settings, { fps: feed.fps, liveBlend: LIVE_BLEND, lookahead });
      held.clear();
    },
    (e: unknown) => post({ type: 'error', part: 'models', message: messageOf(e) }),
  );
  // The models first (small, and all the idle motion needs: the avatar plays it while nobody is tracked),
  // then pose estimation (30 MB of WASM and model to compile), so the two do not share the CPU at the
  // start and the idle motion comes first.
  await models;
  await createLandmarker(msg).catch((e: unknown) => post({ type: 'error', part: 'pose', message: messageOf(e) }));
}

/** The page's clock: every time this worker posts or receives is on it. */
let originDelta = 0;
const pageNow = (): number => performance.now() + originDelta;
/** Whether the page is visible (idle ticks). */
let visible = true;
const counters = { cameraFrames: 0, droppedFrames: 0 };

/** One frame's stage times as the chunk carries them (frame-stamps.ts); the page adds `received`. */
const stamps = new Float64Array(STAMP_COUNT);

/** Pipeline steps for the ticks an estimate or idle tick released; posts them. */
async function run(ticks: LiveTick[], camera: boolean, detectMs: number, estimate = NO_ESTIMATE): Promise<void> {
  const builder = new LiveChunkBuilder(Math.max(1, ticks.length));
  const t0 = performance.now();
  const stepStart = pageNow();
  const add = (w: { tick: LiveTick; camera: boolean; estimate: EstimateTimes }, out: FrameOutput): void => {
    stamps.fill(Number.NaN);
    stamps[STAMP.estimateStart] = w.estimate.start;
    stamps[STAMP.estimateEnd] = w.estimate.end;
    stamps[STAMP.stepStart] = stepStart;
    builder.add(w.tick, out, w.camera, stamps);
  };
  if (pipeline) {
    // The ticks of one estimate go through as one group: their windows are scored in one batch.
    const results = await pipeline.stepMany(ticks.map((t) => ({ positions: t.positions, confidence: t.confidence })));
    results.forEach((r, k) => {
      const t = ticks[k]!;
      if ('output' in r) {
        held.push(t, camera, estimate);
        if (r.output) add(held.take(), r.output);
        return;
      }
      // A refused frame (malformed, or scores that are not finite numbers) leaves the pipeline's state
      // untouched (see Pipeline.step): report, go on. One it took whose output was lost (the selector
      // failed) still holds its tick, and the lost output's tick goes, so each output keeps its own.
      if (r.taken) {
        held.push(t, camera);
        held.take();
      }
      if (reportError()) post({ type: 'error', part: 'pipeline', message: messageOf(r.error) });
    });
  }
  const stepMs = ticks.length ? (performance.now() - t0) / ticks.length : 0;
  const { chunk, transfer } = builder.take();
  post(
    {
      type: 'frames',
      chunk,
      camera,
      detectMs,
      stepMs,
      person: feed.person,
      delayFrames: pipeline?.delay ?? 0,
      ...counters,
      blocked: blocked.count,
    },
    transfer,
  );
}

/** One camera image (ImageBitmap or VideoFrame) taken at page time `time`: pose, then the pipeline. */
async function onFrame(image: ImageBitmap | ImageData, time: number): Promise<void> {
  let pose: MappedPose | null = null;
  let detectMs = 0;
  counters.cameraFrames++;
  const start = pageNow();
  feed.cameraFrame(start);
  try {
    if (landmarker) {
      // VIDEO mode needs strictly increasing timestamps (ms).
      const ts = Math.max(lastTimestamp + 1, Math.round(time));
      lastTimestamp = ts;
      const t0 = performance.now();
      const result = landmarker.detectForVideo(image, ts);
      detectMs = performance.now() - t0;
      const world = result.worldLandmarks[0];
      // Hips at the origin: the avatar keeps its mark on the stage (the sideways estimate from the image,
      // mapPoseLandmarks' `image` option, would walk it about and apart from its ghost).
      if (world) pose = mapPoseLandmarks(world, { out: mapped });
    }
  } catch (e) {
    pose = null;
    if (reportError())
      post({ type: 'error', part: 'frame', message: e instanceof DecorumError ? e.message : messageOf(e) });
  } finally {
    if ('close' in image) image.close();
  }
  // The estimate's end counts as camera activity too: a slow estimate is never a pause in the camera.
  const end = pageNow();
  await run(feed.estimate(time, pose, end), true, detectMs, { start, end });
}

/**
 * A camera VideoFrame as RGBA pixels for MediaPipe, which reads RGBA far faster than a YUV frame
 * (measured ~10x on a software GL). The frame is copied in its own format (a memory copy) and converted
 * here (src/live/frame-to-rgba.ts): copyTo's own RGBA conversion waits on the GPU process, and on a
 * software renderer it stalled 0.6-1 s whenever the page's WebGL frame was being drawn. Other formats
 * take copyTo's conversion, and createImageBitmap is the last fallback (it was twice as slow when the
 * page's WebGL kept a software GPU busy).
 */
const MAX_EDGE = 640;
let planeBuffer: Uint8Array<ArrayBuffer> | null = null;
let rgbaBuffer: Uint8ClampedArray<ArrayBuffer> | null = null;
async function rgbaOf(frame: VideoFrame): Promise<ImageData | ImageBitmap> {
  const format = frame.format;
  const rect = frame.visibleRect;
  if (isConvertible(format) && rect) {
    try {
      const r = { x: rect.x, y: rect.y, width: rect.width, height: rect.height };
      const size = frame.allocationSize({ rect: r });
      if (!planeBuffer || planeBuffer.length < size) planeBuffer = new Uint8Array(size);
      const planes = await frame.copyTo(planeBuffer, { rect: r });
      const img = frameToRgba(
        {
          format,
          data: planeBuffer,
          planes,
          width: r.width,
          height: r.height,
          matrix: frame.colorSpace?.matrix ?? null,
          fullRange: frame.colorSpace?.fullRange ?? null,
        },
        MAX_EDGE,
        rgbaBuffer ?? undefined,
      );
      rgbaBuffer = img.pixels;
      return new ImageData(img.pixels, img.width, img.height);
    } catch {
      // Not copyable in its own format here: the browser converts.
    }
  }
  const w = frame.displayWidth;
  const h = frame.displayHeight;
  try {
    // A fresh buffer each frame only when the size changes; ImageData wraps it without copying.
    if (!rgbaBuffer || rgbaBuffer.length !== w * h * 4) rgbaBuffer = new Uint8ClampedArray(w * h * 4);
    await frame.copyTo(rgbaBuffer, { format: 'RGBA', rect: { x: 0, y: 0, width: w, height: h } });
    return new ImageData(rgbaBuffer, w, h);
  } catch {
    const s = Math.min(1, MAX_EDGE / Math.max(w, h));
    return createImageBitmap(frame, s < 1 ? { resizeWidth: Math.round(w * s), resizeHeight: Math.round(h * s) } : {});
  }
}

/**
 * Reads a camera track's frames. The processor keeps one frame, so after each estimate the next read
 * gets the newest: frames that came meanwhile were dropped (counted from the timestamps' gaps).
 *
 * Every frame read is closed here, on every path (a frame left to the garbage collector holds a camera
 * buffer until then, and Chromium warns). A stream that is replaced or ended is drained rather than
 * dropped: the page stops its track, the stream then closes after the frames it still holds, and each
 * is closed as it comes; one that has not closed within DRAIN_MS is cancelled. A frame that cannot be
 * converted is skipped, and reading goes on.
 */
let streamSession = 0;
let streamReader: ReadableStreamDefaultReader<VideoFrame> | null = null;
const DRAIN_MS = 3000;
function retire(reader: ReadableStreamDefaultReader<VideoFrame> | null): void {
  if (!reader) return;
  setTimeout(() => void reader.cancel().catch(() => undefined), DRAIN_MS);
}
async function readStream(readable: ReadableStream<VideoFrame>, session: number, fps: number): Promise<void> {
  retire(streamReader);
  streamSession = session;
  const reader = readable.getReader();
  streamReader = reader;
  let minOffset = Number.POSITIVE_INFINITY;
  let prevTs = Number.NaN;
  try {
    for (;;) {
      const { value: frame, done } = await reader.read();
      if (done) break;
      if (session !== streamSession || !landmarker) {
        // Retired (draining) or the pose model still loading.
        frame.close();
        continue;
      }
      // VideoFrame timestamps (us) run on the capture clock: its offset to ours is the smallest gap
      // seen between a frame's timestamp and its arrival.
      const tsMs = frame.timestamp / 1000;
      minOffset = Math.min(minOffset, performance.now() - tsMs);
      if (Number.isFinite(prevTs) && fps > 0)
        counters.droppedFrames += Math.max(0, Math.round(((tsMs - prevTs) * fps) / 1000) - 1);
      prevTs = tsMs;
      const time = tsMs + minOffset + originDelta;
      let image: ImageData | ImageBitmap | null = null;
      try {
        image = await rgbaOf(frame);
      } catch (e) {
        if (reportError()) post({ type: 'error', part: 'frame', message: messageOf(e) });
      } finally {
        frame.close();
      }
      if (image) {
        const img = image;
        await enqueue(() => onFrame(img, time));
      }
    }
  } catch {
    // The track ended or the reader was cancelled: the page reopens the camera and sends a new stream.
  } finally {
    if (streamReader === reader) streamReader = null;
  }
}

// One job at a time, in order: a frame's pipeline steps finish before the next one starts.
let queue: Promise<void> = Promise.resolve();
let pending = 0;
function enqueue(job: () => Promise<void>): Promise<void> {
  pending++;
  const next = queue
    .then(job)
    .catch((err: unknown) => post({ type: 'error', part: 'pipeline', message: messageOf(err) }))
    .finally(() => {
      pending--;
    });
  queue = next;
  return next;
}

// Nobody in view when no camera frame comes (no camera, camera lost, pose still loading): keep the
// pipeline ticking so the avatar plays its idle motion. Only after a clear pause in camera frames (an
// idle tick between two camera frames would make the resampler drop the later one; see LiveFeed.idle:
// a slow estimate is no pause), once a person seen has left (the presence rule), and never while a job
// runs (no pile-up).
setInterval(() => {
  if (!visible || pending > 0 || !pipeline) return;
  const ticks = feed.idle(pageNow());
  if (ticks) void enqueue(() => run(ticks, false, 0));
}, 100);

self.onmessage = (e: MessageEvent<ToLive>) => {
  const msg = e.data;
  switch (msg.type) {
    case 'init':
      originDelta = performance.timeOrigin - msg.pageTimeOrigin;
      // Loading takes seconds; nothing waits behind it.
      void init(msg);
      break;
    case 'frame':
      void enqueue(async () => {
        if (!landmarker) {
          msg.image.close();
          await run(feed.estimate(msg.time, null, pageNow()), true, 0);
        } else await onFrame(msg.image, msg.time);
      });
      break;
    case 'stream':
      void readStream(msg.readable, msg.session, msg.fps);
      break;
    case 'stream-end':
      if (msg.session === streamSession) {
        streamSession = -1;
        retire(streamReader);
        streamReader = null;
      }
      break;
    case 'visible':
      visible = msg.visible;
      break;
    case 'settings':
      pipeline?.setSettings(msg.settings);
      break;
    case 'reset':
      void enqueue(async () => {
        feed.reset();
        pipeline?.reset();
        held.clear();
        lastTimestamp = -1;
      });
      break;
  }
};
