import { JOINT_COUNT, type Recording } from '../../core/index.js';
import { effectiveThresholds } from '../../pipeline/index.js';
import type { AppStore, OpenedRecording } from '../app-state.js';
import type { FromWorker, ModelInfo, ToWorker } from '../worker/scoring-protocol.js';
import { ScoreTrack } from '../../scoring/index.js';
import type { Settings } from './app-settings.js';

/**
 * The page's side of the scoring worker. It turns worker messages into store state: an opened
 * recording becomes current with a fresh ScoreTrack, chunks land in the track, and a settings change
 * starts a new job. Scores are shown against the thresholds of the current settings (the model's scores
 * do not depend on the settings; only flags and segments wait for the new job).
 */
export interface OpenOptions {
  /** Frame to start at. */
  at?: number;
  /** Start playing once opened. */
  autoplay?: boolean;
}

export class OpenFailed extends Error {
  constructor(
    readonly fileName: string,
    message: string,
  ) {
    super(message);
  }
}

export class ScoringClient {
  private readonly worker: Worker;
  private nextJob = 1;
  private nextRequest = 1;
  private readonly pending = new Map<
    number,
    { job: number; opts: OpenOptions; resolve: (accepted: boolean) => void; reject: (e: OpenFailed) => void }
  >();
  private modelInfo: ModelInfo | null = null;
  private fresh = 0;
  /** The job of the newest open or openRecording: an older open that finishes later must not replace it. */
  private latestJob = 0;
  modelsReady = false;

  constructor(
    private readonly store: AppStore,
    modelsUrl: string,
  ) {
    this.worker = new Worker(new URL('../worker/scoring-worker.ts', import.meta.url), {
      type: 'module',
      name: 'decorum-scoring',
    });
    this.worker.onmessage = (e: MessageEvent<FromWorker>) => this.onMessage(e.data);
    this.worker.onerror = (e) => {
      store.showError({ title: 'error.scoringTitle', message: e.message || 'the scoring worker failed to start' });
    };
    this.send({ type: 'init', modelsUrl });
    store.on('settings', (s) => this.rescore(s));
  }

  /**
   * Reads and opens a file or a sample URL in the worker. Resolves true once it is the current recording,
   * false when a newer open replaced it while it loaded. Rejects with OpenFailed; the current recording stays.
   */
  open(name: string, data: File | { url: string }, sampleId: string | null, opts: OpenOptions = {}): Promise<boolean> {
    const request = this.nextRequest++;
    const job = this.nextJob++;
    this.latestJob = job;
    return new Promise((resolve, reject) => {
      this.pending.set(request, { job, opts, resolve, reject });
      this.send({
        type: 'open',
        request,
        name,
        data,
        sampleId,
        settings: this.store.settings,
        job,
        from: Math.max(0, Math.round(opts.at ?? 0)),
      });
    });
  }

  /** Opens a recording the page already holds (a replay link, a live take). */
  openRecording(opened: OpenedRecording, opts: OpenOptions = {}): void {
    const job = this.nextJob++;
    this.latestJob = job;
    this.accept(opened, job, opts);
    this.send({
      type: 'score',
      recording: opened.recording,
      settings: this.store.settings,
      job,
      from: this.store.frame,
    });
  }

  private rescore(s: Settings): void {
    const track = this.store.track;
    // A live view (src/live) is scored frame by frame by its own worker, which takes the settings itself.
    if (!track || this.store.recording?.recording.info.format === 'live') return;
    const job = this.nextJob++;
    track.currentJob = job;
    track.output = null;
    this.applyThresholds(track, s);
    this.fresh = 0;
    this.store.emit('scores', { start: 0, end: track.frameCount });
    this.store.emit('progress', { fresh: 0, total: track.frameCount, done: false });
    this.store.emit('output', null);
    this.send({ type: 'rescore', settings: s, job, from: this.store.frame });
  }

  private accept(opened: OpenedRecording, job: number, opts: OpenOptions): void {
    const track = new ScoreTrack(opened.recording.frameCount);
    track.currentJob = job;
    this.applyThresholds(track, this.store.settings);
    this.fresh = 0;
    this.store.pause();
    this.store.open(opened, track, opts.at ?? 0);
    this.store.emit('progress', { fresh: 0, total: track.frameCount, done: false });
    if (opts.autoplay) this.store.play();
  }

  private applyThresholds(track: ScoreTrack, s: Settings): void {
    track.method = s.method;
    track.baselineThreshold = s.baselineThreshold;
    if (this.modelInfo) track.thresholds = Float32Array.from(effectiveThresholds(s, this.modelInfo.thresholds));
    else track.thresholds = new Float32Array(JOINT_COUNT).fill(1);
  }

  private onMessage(m: FromWorker): void {
    const store = this.store;
    switch (m.type) {
      case 'models':
        this.modelInfo = m.info;
        this.modelsReady = true;
        store.segmentNames = m.info.segmentNames;
        store.contactHints = m.info.contactHints;
        store.emit('models', { thresholds: m.info.thresholds, scoringThreads: m.info.scoringThreads });
        if (store.track) this.applyThresholds(store.track, store.settings);
        store.emit('scores', { start: 0, end: store.frameCount });
        break;
      case 'models-error':
        store.showError({ title: 'error.modelsTitle', message: m.message });
        break;
      case 'opened': {
        const p = this.pending.get(m.request);
        this.pending.delete(m.request);
        if (!p) break;
        // Something newer was asked for while this file loaded (a link opened over the default sample,
        // a second pick): the newer one stays; this open settles without taking the stage.
        if (p.job !== this.latestJob) {
          p.resolve(false);
          break;
        }
        this.accept(
          {
            recording: m.recording,
            name: m.name,
            sampleId: m.sampleId,
            key: recordingKey(m.sampleId, m.name, m.recording),
          },
          p.job,
          p.opts,
        );
        p.resolve(true);
        break;
      }
      case 'open-superseded': {
        const p = this.pending.get(m.request);
        this.pending.delete(m.request);
        p?.resolve(false);
        break;
      }
      case 'open-error': {
        const p = this.pending.get(m.request);
        this.pending.delete(m.request);
        p?.reject(new OpenFailed(m.name, m.message));
        break;
      }
      case 'chunk': {
        const track = store.track;
        if (!track?.write(m.job, m.chunk)) break;
        // Progress counts the full pass only; the preview's frames will be written again.
        if (!m.provisional) this.fresh += m.chunk.count;
        store.emit('scores', { start: m.chunk.start, end: m.chunk.start + m.chunk.count });
        store.emit('progress', { fresh: this.fresh, total: track.frameCount, done: false });
        break;
      }
      case 'done':
        if (store.track?.currentJob === m.job)
          store.emit('progress', { fresh: store.track.frameCount, total: store.track.frameCount, done: true });
        break;
      case 'output':
        if (store.track?.currentJob !== m.job) break;
        store.track.output = m.view;
        store.emit('output', m.view);
        break;
      case 'error':
        if (store.track?.currentJob === m.job) store.showError({ title: 'error.scoringTitle', message: m.message });
        break;
    }
  }

  private send(m: ToWorker): void {
    this.worker.postMessage(m);
  }
}

/** Stable key for label storage: the sample id, or the file's name with its frame count. */
export function recordingKey(sampleId: string | null, name: string, rec: Recording): string {
  return sampleId ? `sample:${sampleId}` : `file:${name}:${rec.frameCount}`;
}
