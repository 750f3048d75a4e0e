/// <reference lib="webworker" />
import { DecorumError, FEATURE_SIZE, JOINT_COUNT, type Recording } from '../../core/index.js';
import { readRecording } from '../../io/index.js';
import { CachedReliability, loadModels, modelInfo, type Models, urlModelSource } from '../../models/index.js';
import { FrameChunkBuilder } from '../../pipeline/index.js';
import { scoreRecording } from '../../pipeline/index.js';
import type { Settings } from '../scoring/app-settings.js';
import { OutputRecorder } from '../../eval/index.js';
import { judgeForPage } from '../../scoring/index.js';
import type { FromWorker, ToWorker } from './scoring-protocol.js';
import { scoringWorkerCount, workerScorers } from './worker-scorers.js';

/**
 * The scoring worker: reads recordings (so a 200 MB file never blocks the page), loads the models once,
 * and runs the pipeline over the current recording, streaming per-frame outputs back in chunks. A new
 * job (settings changed, another recording) cancels the running one at its next chunk boundary.
 *
 * A job is one deterministic pass from frame 0 (what the CLI's `score` and a replay link's receiver get,
 * frame for frame). When the playhead is far into the recording, a preview comes first so the panel
 * follows at once: the pipeline run on a slice from WARM frames before the playhead to AHEAD frames
 * after it; those chunks are marked provisional and the full pass overwrites them when it gets there.
 */
declare const self: DedicatedWorkerGlobalScope;

const CHUNK = 48;
const BATCH = 256;
/** Frames before the playhead a preview pipeline runs to fill its window and settle its flags. */
const WARM = 90;
/** Frames from the playhead the preview scores. */
const AHEAD = 150;
/**
 * Playhead frames from which a preview pays: measured in Node with the committed models, a full pass
 * costs ~0.35 ms a frame with the autoencoder to run and ~0.13 ms with its scores cached, a preview
 * ~90 ms; so it helps a fresh recording from ~300 frames in, a re-score from ~900.
 */
const PREVIEW_COLD = 300;
const PREVIEW_WARM = 900;

let models: Promise<Models> | null = null;
/** The models without the score cache (the preview's one-window calls would only crowd it). */
let plainModels: Models | null = null;
let cached: CachedReliability | null = null;
let recording: Recording | null = null;
let activeJob = 0;
/**
 * The job of the newest 'open' or 'score' message received. Reading a file takes a while and two opens can
 * be in flight at once (the default sample, then a link the user opened meanwhile): one that finishes after
 * a newer recording was asked for must not replace it here, nor start its job (that would cancel the
 * newer one's job, whose 'done' the page then never gets).
 */
let newestRecordingJob = 0;
/** The settings of the newest message: a settings change while a file loads applies to it too. */
let newestSettings: Settings | null = null;

const post = (m: FromWorker, transfer: Transferable[] = []): void => self.postMessage(m, transfer);

class Cancelled extends Error {}

/** Posts the frames a builder holds as one chunk of `job` (its buffers transferred). */
function send(job: number, b: FrameChunkBuilder, provisional: boolean): void {
  const { chunk, transfer } = b.take();
  post({ type: 'chunk', job, chunk, provisional }, transfer);
}

// Yield to the event loop between chunks so a 'rescore' message gets in (MessageChannel: no 4 ms clamp).
const channel = new MessageChannel();
const waiting: (() => void)[] = [];
channel.port1.onmessage = () => waiting.shift()?.();
const yieldNow = (): Promise<void> =>
  new Promise((resolve) => {
    waiting.push(resolve);
    channel.port2.postMessage(0);
  });

function messageOf(e: unknown): string {
  if (e instanceof DecorumError) return e.message;
  if (e instanceof Error) return e.message;
  return String(e);
}

function ensureModels(modelsUrl: string): Promise<Models> {
  if (!models) {
    const threads = scoringWorkerCount();
    models = loadModels(urlModelSource(modelsUrl), {
      ...(threads ? { scorers: () => workerScorers(threads) } : {}),
      // Scoring goes on in this worker, only slower; the page needs no error for that.
      onPoolFailed: (reason) => console.warn(`decorum: scoring in one worker (${reason})`),
    }).then((m) => {
      cached = new CachedReliability(m.reliability);
      post({ type: 'models', info: modelInfo(m) });
      plainModels = m;
      return { ...m, reliability: cached };
    });
    models.catch((e: unknown) => post({ type: 'models-error', message: messageOf(e) }));
  }
  return models;
}

async function open(msg: Extract<ToWorker, { type: 'open' }>): Promise<void> {
  let rec: Recording;
  try {
    let data: ReadableStream<Uint8Array>;
    if (msg.data instanceof File) data = msg.data.stream();
    else {
      const res = await fetch(msg.data.url);
      if (!res.ok || !res.body) throw new DecorumError(`HTTP ${res.status}`, { file: msg.name });
      data = res.body;
    }
    rec = await readRecording({ name: msg.name, data });
    if (rec.frameCount < 1) throw new DecorumError('the file holds no frames', { file: msg.name });
  } catch (e) {
    // The current recording and its job carry on untouched.
    post({ type: 'open-error', request: msg.request, name: msg.name, message: messageOf(e) });
    return;
  }
  if (msg.job !== newestRecordingJob) {
    // Superseded while it loaded: the newer recording, its cache and its job carry on untouched.
    post({ type: 'open-superseded', request: msg.request });
    return;
  }
  recording = rec;
  cached?.clear();
  post({ type: 'opened', request: msg.request, recording: rec, sampleId: msg.sampleId, name: msg.name });
  await run(msg.job, newestSettings ?? msg.settings, msg.from);
}

async function run(job: number, settings: Settings, from: number): Promise<void> {
  activeJob = job;
  const rec = recording;
  if (!rec || !models) return;
  let m: Models;
  try {
    m = await models;
  } catch {
    return; // models-error was posted already
  }
  if (job !== activeJob) return;
  const chunk = new FrameChunkBuilder(CHUNK);
  try {
    const warm = (cached?.size ?? 0) > 0;
    if (plainModels && from >= (warm ? PREVIEW_WARM : PREVIEW_COLD))
      await preview(job, rec, plainModels, settings, from);
    const shown = new OutputRecorder(rec);
    await scoreRecording(
      rec,
      m,
      settings,
      async (out) => {
        shown.add(out);
        chunk.add(out, out.i);
        if (chunk.full) {
          send(job, chunk, false);
          await yieldNow();
          if (job !== activeJob) throw new Cancelled();
        }
      },
      { batch: BATCH },
    );
    if (chunk.count) send(job, chunk, false);
    post({ type: 'done', job });
    // Then the output, judged (after 'done': the scores never wait for it).
    const view = await judgeForPage(rec, shown, m, settings, async () => {
      await yieldNow();
      if (job !== activeJob) throw new Cancelled();
    });
    post({ type: 'output', job, view }, [view.frameScore.buffer, view.frameMeasure.buffer]);
  } catch (e) {
    if (e instanceof Cancelled) return;
    if (chunk.count) send(job, chunk, false);
    post({ type: 'error', job, message: messageOf(e) });
  }
}

/**
 * The frames around the playhead first (see the top): the pipeline over the slice [from - WARM,
 * from + AHEAD) on its own, batched like the full pass, its outputs from `from` on sent as provisional.
 */
async function preview(job: number, rec: Recording, m: Models, settings: Settings, from: number): Promise<void> {
  const start = Math.max(0, from - WARM);
  const end = Math.min(rec.frameCount, from + AHEAD);
  const slice = {
    fps: rec.fps,
    frameCount: end - start,
    positions: rec.positions.subarray(start * FEATURE_SIZE, end * FEATURE_SIZE),
    confidence: rec.confidence.subarray(start * JOINT_COUNT, end * JOINT_COUNT),
    present: rec.present.subarray(start, end),
  };
  const chunk = new FrameChunkBuilder(CHUNK);
  await scoreRecording(
    slice,
    m,
    settings,
    async (out) => {
      const f = start + out.i;
      if (f < from) return;
      chunk.add(out, f);
      if (chunk.full || f === from) {
        send(job, chunk, true);
        await yieldNow();
        if (job !== activeJob) throw new Cancelled();
      }
    },
    { batch: BATCH },
  );
  if (chunk.count) send(job, chunk, true);
}

self.onmessage = (e: MessageEvent<ToWorker>) => {
  const msg = e.data;
  switch (msg.type) {
    case 'init':
      void ensureModels(msg.modelsUrl);
      break;
    case 'open':
      newestRecordingJob = msg.job;
      newestSettings = msg.settings;
      void open(msg);
      break;
    case 'score':
      newestRecordingJob = msg.job;
      newestSettings = msg.settings;
      recording = msg.recording;
      cached?.clear();
      void run(msg.job, msg.settings, msg.from);
      break;
    case 'rescore':
      newestSettings = msg.settings;
      void run(msg.job, msg.settings, msg.from);
      break;
  }
};
