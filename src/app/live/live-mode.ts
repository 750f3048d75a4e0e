import type { App } from '../app-shell.js';
import type { OpenedRecording } from '../app-state.js';
import { effectiveThresholds } from '../../pipeline/index.js';
import { calibrateOperator } from '../scoring/calibrate-operator.js';
import type { Settings } from '../scoring/app-settings.js';
import { t } from '../i18n/i18n.js';
import { Camera } from './camera.js';
import {
  CameraFrameCount,
  HOPS,
  type HopTimes,
  type LiveChunk,
  LiveWindow,
  POSE_MODELS,
  type PoseModelName,
  RateMeter,
  RecentSamples,
  TakeRecorder,
} from '../../live/index.js';
import { LiveDisplay } from './live-display.js';
import { isWorkerFailure, livePhase } from './live-phase.js';
import type { LivePhase } from './live-phase.js';
import type { Delegate, FromLive, LiveModelInfo, ToLive } from './live-protocol.js';
import { VideoPump } from './video-pump.js';

type Processor = { readable: ReadableStream<VideoFrame> };
type ProcessorCtor = new (init: { track: MediaStreamTrack; maxBufferSize?: number }) => Processor;

/**
 * The live mode of the app: webcam -> live worker (pose, 30 fps, pipeline) -> a LiveWindow that the
 * shell shows like any recording (avatar, ghost, body map, flags, timeline). This is its controller,
 * the page's side: the camera and its recovery, the worker and its messages, handing the camera's
 * frames to the worker (as a stream the worker reads itself where the browser can, else one copied
 * frame in flight; see live-protocol.ts), the phase (live-phase.ts), the stats, and recording takes.
 * What the screen shows of the window each display frame, with a playout delay that adapts to how late
 * frames come back, is live-display.ts; the overlay and the panel (live-overlay.ts, live-panel.ts)
 * render the phase and the stats.
 */
export interface LiveStats {
  cameraFps: number;
  poseFps: number;
  /** Camera capture -> avatar on screen (median of the last second or two), ms. */
  latencyMs: number;
  detectMs: number;
  /** Pipeline time per 30 fps frame (median), ms. */
  stepMs: number;
  /** Playout delay (the jitter buffer), ms. */
  bufferMs: number;
  /** latencyMs per hop (medians, ms; src/live/frame-stamps.ts), draw on top of it. */
  hops: HopTimes;
  /** The mean hops of the frames around the median latency: these add up to latencyMs (draw on top). */
  hopsAtMedian: HopTimes;
  dropped: number;
  person: boolean;
  frames: number;
  delegate: Delegate | null;
  /** The pose model the worker runs (pose-models.ts); null until it is ready. */
  poseModel: PoseModelName | null;
  blockedRequests: number;
}

export interface LiveOptions {
  delegate: Delegate;
  /** Which pose landmarker: full, or lite for weak PCs (src/live/pose-models.ts). */
  poseModel: PoseModelName;
  deviceId: string | null;
  /** Ring of the live view, frames (default 60 s). */
  capacity?: number;
  /** 'copy' always copies frames through a hidden video (the path of browsers without MediaStreamTrackProcessor). */
  frames?: 'auto' | 'copy';
  /** Frames the pipeline's scores look ahead (its display delay); default the model's calibrated lookahead. */
  lookahead?: number;
}

let streamCounter = 0;

export class LiveMode {
  readonly camera: Camera;
  window: LiveWindow | null = null;
  active = false;
  phase: LivePhase = 'off';
  phaseDetail = '';
  readonly stats: LiveStats = {
    cameraFps: 0,
    poseFps: 0,
    latencyMs: Number.NaN,
    detectMs: Number.NaN,
    stepMs: Number.NaN,
    bufferMs: 0,
    hops: Object.fromEntries(HOPS.map((h) => [h, Number.NaN])) as HopTimes,
    hopsAtMedian: Object.fromEntries(HOPS.map((h) => [h, Number.NaN])) as HopTimes,
    dropped: 0,
    person: false,
    frames: 0,
    delegate: null,
    poseModel: null,
    blockedRequests: 0,
  };
  take: TakeRecorder | null = null;
  /** Called when phase, person or take state changes (UI). */
  onChange: () => void = () => {};
  /** Called with each take that finished (saved by the caller). */
  onTakeFull: (take: TakeRecorder) => void = () => {};

  private worker: Worker | null = null;
  private modelInfo: LiveModelInfo | null = null;
  private poseReady = false;
  private track: MediaStreamTrack | null = null;
  private streamSession = 0;
  private readonly pump: VideoPump;
  private streamTrack: MediaStreamTrack | null = null;
  private restartTimer: ReturnType<typeof setTimeout> | null = null;
  private readonly detect = new RecentSamples(30);
  private readonly step = new RecentSamples(30);
  private readonly cameraFrames = new CameraFrameCount();
  private readonly poseRate = new RateMeter();
  private readonly display: LiveDisplay;
  private readonly opts: Required<Omit<LiveOptions, 'lookahead'>> & Pick<LiveOptions, 'lookahead'>;

  constructor(
    private readonly app: App,
    host: HTMLElement,
    opts: LiveOptions,
  ) {
    this.opts = { capacity: 60 * 30, frames: 'auto', ...opts };
    this.camera = new Camera({ deviceId: opts.deviceId });
    this.camera.onState = () => {
      if (this.active) this.setPhase(this.derivedPhase());
    };
    this.camera.onTrack = (track) => {
      this.cameraFrames.newTrack();
      this.track = track;
      this.sendTrack();
    };
    this.pump = new VideoPump(host, (image, time) => {
      // No worker to take it (restarting): the copy is closed here, and the pump may send the next.
      if (!this.post({ type: 'frame', image, time }, [image])) {
        image.close();
        this.pump.done();
      }
    });
    this.pump.onHung = () => this.restartWorker(0);
    document.addEventListener('visibilitychange', () =>
      this.post({ type: 'visible', visible: document.visibilityState === 'visible' }),
    );
    const store = app.store;
    store.on('recording', (o: OpenedRecording) => {
      // Another recording opened: the live view steps aside (its camera goes off).
      if (this.active && o.recording !== this.window?.recording) this.stop();
    });
    store.on('settings', (s) => {
      if (!this.active) return;
      this.applyThresholds(s);
      this.post({ type: 'settings', settings: s });
    });
    this.display = new LiveDisplay(store, this);
    this.display.onFlush = (now) => this.refreshStats(now);
  }

  get stageDraws(): number {
    return this.app.stage.draws;
  }

  get delegate(): Delegate {
    return this.opts.delegate;
  }

  /** Opens the live view in the shell and starts the camera. */
  start(): void {
    if (this.active) return;
    this.active = true;
    const win = new LiveWindow(this.opts.capacity);
    this.window = win;
    this.display.reset();
    this.stats.frames = 0;
    this.cameraFrames.restart();
    this.stats.dropped = this.cameraFrames.dropped;
    const store = this.app.store;
    store.open({ recording: win.recording, name: t('live.name'), sampleId: null, key: 'live:camera' }, win.track, 0);
    this.applyThresholds(store.settings);
    store.emit('progress', { fresh: 0, total: win.capacity, done: true });
    store.play();
    this.ensureWorker();
    this.setPhase(this.derivedPhase());
    this.camera.start();
  }

  /** Camera off, worker gone (its memory with it); the last minute stays on screen, paused. */
  stop(): void {
    if (!this.active) return;
    this.active = false;
    this.camera.stop();
    this.pump.detach();
    if (this.restartTimer !== null) clearTimeout(this.restartTimer);
    this.restartTimer = null;
    this.worker?.terminate();
    this.worker = null;
    this.poseReady = false;
    this.stats.delegate = null;
    this.stats.poseModel = null;
    if (this.app.store.recording?.recording === this.window?.recording) this.app.store.pause();
    this.setPhase('off');
  }

  get poseModel(): PoseModelName {
    return this.opts.poseModel;
  }

  setPoseModel(m: PoseModelName): void {
    if (m === this.opts.poseModel) return;
    this.opts.poseModel = m;
    if (this.active) this.restartWorker(0);
  }

  setDelegate(d: Delegate): void {
    if (d === this.opts.delegate) return;
    this.opts.delegate = d;
    if (this.active) this.restartWorker(0);
  }

  setDevice(id: string | null): void {
    this.opts.deviceId = id;
    this.camera.setDevice(id);
  }

  startTake(): void {
    if (!this.active || this.take) return;
    this.take = new TakeRecorder(undefined, Math.round(this.stats.cameraFps) || 30);
    this.onChange();
  }

  /** Ends the take and hands it back (null when none was running). */
  stopTake(): TakeRecorder | null {
    const take = this.take;
    this.take = null;
    this.onChange();
    return take;
  }

  private ensureWorker(): void {
    if (this.worker) return;
    const base = document.baseURI;
    const w = new Worker(new URL('./live-worker.ts', import.meta.url), { type: 'module', name: 'decorum-live' });
    w.onmessage = (e: MessageEvent<FromLive>) => this.onMessage(e.data);
    w.onerror = (e) => {
      e.preventDefault();
      this.phaseDetail = e.message || 'the live worker stopped';
      // A crashed worker comes back on its own: a kiosk must not need a person to press reload.
      this.restartWorker(2000);
    };
    this.worker = w;
    this.poseReady = false;
    // A new worker loads its models before any frame comes back: not a stall (see Camera).
    this.camera.awaitFrames();
    if (isWorkerFailure(this.phase)) this.phase = 'loading';
    this.post({
      type: 'init',
      modelsUrl: new URL('models/', base).href,
      wasmUrl: new URL('vendor/mediapipe/wasm/', base).href,
      poseModelUrl: new URL(`vendor/mediapipe/${POSE_MODELS[this.opts.poseModel].file}`, base).href,
      delegate: this.opts.delegate,
      settings: this.app.store.settings,
      ...(this.opts.lookahead !== undefined ? { lookahead: this.opts.lookahead } : {}),
      pageTimeOrigin: performance.timeOrigin,
    });
    this.post({ type: 'visible', visible: document.visibilityState === 'visible' });
    this.sendTrack();
  }

  /**
   * Hands the current camera track's frames to the worker: as a stream it reads itself where the
   * browser has MediaStreamTrackProcessor (one-frame buffer: the newest wins), else through the pump.
   */
  private sendTrack(): void {
    const track = this.active ? this.track : null;
    if (this.streamSession) this.post({ type: 'stream-end', session: this.streamSession });
    this.streamSession = 0;
    this.streamTrack?.stop();
    this.streamTrack = null;
    this.pump.detach();
    if (!track || !this.worker) return;
    const Ctor = (globalThis as { MediaStreamTrackProcessor?: ProcessorCtor }).MediaStreamTrackProcessor;
    if (Ctor && this.opts.frames !== 'copy') {
      try {
        // The processor reads a clone, so ending the stream never ends the camera's own track.
        const clone = track.clone();
        this.streamTrack = clone;
        const processor = new Ctor({ track: clone, maxBufferSize: 1 });
        this.streamSession = ++streamCounter;
        const fps = track.getSettings().frameRate ?? 30;
        if (
          this.post({ type: 'stream', readable: processor.readable, session: this.streamSession, fps }, [
            processor.readable as unknown as Transferable,
          ])
        )
          return;
      } catch {
        // No processor for this track.
      }
      // No transferable streams here: fall back to copying frames.
      this.streamTrack?.stop();
      this.streamTrack = null;
      this.streamSession = 0;
    }
    this.pump.attach(track);
  }

  private restartWorker(afterMs: number): void {
    this.worker?.terminate();
    this.worker = null;
    this.poseReady = false;
    this.streamSession = 0;
    this.streamTrack?.stop();
    this.streamTrack = null;
    this.pump.detach();
    if (this.restartTimer !== null) clearTimeout(this.restartTimer);
    this.restartTimer = setTimeout(() => {
      this.restartTimer = null;
      if (this.active) {
        this.ensureWorker();
        this.setPhase(this.derivedPhase());
      }
    }, afterMs);
  }

  /** False when there is no worker or the message could not be sent (its transferables stay here). */
  private post(m: ToLive, transfer: Transferable[] = []): boolean {
    if (!this.worker) return false;
    try {
      this.worker.postMessage(m, transfer);
      return true;
    } catch {
      return false;
    }
  }

  private onMessage(m: FromLive): void {
    const receivedAt = performance.now();
    switch (m.type) {
      case 'models':
        this.modelInfo = m.info;
        if (!this.app.store.segmentNames.length) this.app.store.segmentNames = m.info.segmentNames;
        if (!this.app.store.contactHints.length) this.app.store.contactHints = m.info.contactHints;
        this.applyThresholds(this.app.store.settings);
        this.app.store.emit('scores', { start: 0, end: this.window?.capacity ?? 0 });
        this.setPhase(this.derivedPhase());
        break;
      case 'pose-ready':
        this.poseReady = true;
        this.stats.delegate = m.delegate;
        this.stats.poseModel = this.opts.poseModel;
        this.setPhase(this.derivedPhase());
        break;
      case 'error':
        if (m.part === 'pose') {
          this.phaseDetail = m.message;
          this.setPhase('pose-error');
        } else if (m.part === 'models') {
          this.phaseDetail = m.message;
          this.setPhase('models-error');
        } else console.warn(`live ${m.part}: ${m.message}`);
        break;
      case 'frames':
        if (m.camera) {
          this.pump.done();
          // A pose estimate came back: from the first, the camera's stall watchdog counts (before it the
          // pose model is loading and frames come back without one; that is no stall).
          if (this.poseReady) this.camera.frameSeen();
          // Camera fps where the browser does not count the camera's frames: those the worker read plus
          // those it (or the pump) dropped.
          this.cameraFrames.fromWorker(m.cameraFrames, m.droppedFrames + this.pump.dropped);
          this.poseRate.tick(performance.now());
          if (m.detectMs > 0) this.detect.push(m.detectMs);
          if (m.person !== this.stats.person) {
            this.stats.person = m.person;
            this.onChange();
          }
        }
        if (m.chunk.count) this.step.push(m.stepMs);
        this.display.setLookahead(m.delayFrames);
        this.stats.blockedRequests = m.blocked;
        this.onFrames(m.chunk, receivedAt);
        break;
    }
  }

  private onFrames(c: LiveChunk, receivedAt: number): void {
    const win = this.window;
    if (!win || !this.active || !c.count) return;
    this.display.append(win, c, receivedAt);
    this.stats.frames += c.count;
    if (this.take && !this.take.add(c)) {
      const take = this.take;
      this.take = null;
      this.onTakeFull(take);
      this.onChange();
    }
  }

  /** The stats the overlay shows, a few times a second (the display's flush). */
  private refreshStats(now: number): void {
    const s = this.stats;
    // The camera's own frame count where the browser reports it (MediaStreamTrack.stats): exact fps and drops.
    const total = (this.track as (MediaStreamTrack & { stats?: { totalFrames?: number } }) | null)?.stats?.totalFrames;
    this.cameraFrames.sample(now, total);
    s.dropped = this.cameraFrames.dropped;
    s.cameraFps = this.camera.state === 'running' ? this.cameraFrames.fps(now) : 0;
    s.poseFps = this.camera.state === 'running' ? this.poseRate.rate(now) : 0;
    s.latencyMs = this.display.latencyMs(now);
    s.detectMs = this.detect.quantile(0.5);
    s.stepMs = this.step.quantile(0.5);
    s.bufferMs = this.display.bufferMs;
    s.hops = this.display.hopMedians(now);
    s.hopsAtMedian = this.display.hopsAtMedian(now);
    this.onChange();
  }

  /**
   * Calibrates the thresholds to the person in view on what the live window holds (up to its last
   * minute): src/app/scoring/calibrate-operator.ts, as the evaluation view does for a take. Returns the
   * sentence to show.
   */
  calibrate(): string {
    const win = this.window;
    if (!win || !this.modelInfo) return t('live.calibrateWait');
    return calibrateOperator(this.app.store, win.track, this.modelInfo.thresholds, { from: 0, to: win.length }).text;
  }

  private applyThresholds(s: Settings): void {
    const track = this.window?.track;
    if (!track) return;
    track.method = s.method;
    track.baselineThreshold = s.baselineThreshold;
    if (this.modelInfo) track.thresholds = Float32Array.from(effectiveThresholds(s, this.modelInfo.thresholds));
  }

  private derivedPhase(): LivePhase {
    return livePhase({
      active: this.active,
      phase: this.phase,
      camera: this.camera.state,
      poseReady: this.poseReady,
      modelsReady: this.modelInfo !== null,
    });
  }

  private setPhase(p: LivePhase): void {
    if (p === this.phase) return;
    this.phase = p;
    this.onChange();
  }
}
