import type { App } from '../app-shell.js';
import type { OpenedRecording } from '../app-state.js';
import { effectiveThresholds } from '../../pipeline/settings.js';
import { calibrateOperator } from '../scoring/calibrate-operator.js';
import type { Settings } from '../scoring/app-settings.js';
import { Camera } from './camera.js';
import type { CameraState } from './camera.js';
import type { LiveChunk } from '../../live/live-chunk.js';
import { LiveWindow } from '../../live/live-window.js';
import type { Delegate, FromLive, LiveModelInfo, ToLive } from './live-protocol.js';
import { CounterRate, RateMeter, RecentSamples } from '../../live/stats.js';
import { TakeRecorder } from '../../live/take.js';
import { lt } from './live-strings.js';
import { PlayoutFollower } from '../../live/playout.js';
import { VideoPump } from './video-pump.js';

type Processor = { readable: ReadableStream<VideoFrame> };
type ProcessorCtor = new (init: { track: MediaStreamTrack; maxBufferSize?: number }) => Processor;

/**
 * The live mode of the app: webcam -> live worker (pose, 30 fps, pipeline) -> a LiveWindow that the
 * shell shows like any recording (avatar, ghost, body map, flags, timeline). The page's side of it:
 * the camera and its recovery, handing the camera's frames to the worker (as a stream the worker reads
 * itself where the browser can, else one copied frame in flight; see protocol.ts), a playout delay
 * that adapts to how late frames come back (so the avatar moves smoothly with the least delay), the
 * stats, and recording takes.
 */
export type LivePhase = 'off' | 'loading' | CameraState | 'pose-error' | 'models-error';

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
  dropped: number;
  person: boolean;
  frames: number;
  delegate: Delegate | null;
  blockedRequests: number;
}

export interface LiveOptions {
  delegate: Delegate;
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
    cameraFps: 0, poseFps: 0, latencyMs: Number.NaN, detectMs: Number.NaN, stepMs: Number.NaN, bufferMs: 0, dropped: 0, person: false, frames: 0,
    delegate: null, blockedRequests: 0,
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
  private readonly staleness = new RecentSamples(90, 3000);
  private readonly latency = new RecentSamples(60, 2000);
  private readonly detect = new RecentSamples(30);
  private readonly step = new RecentSamples(30);
  private readonly cameraRate = new CounterRate();
  /** Camera frames the worker estimated poses on (all tracks), and the split at the current track. */
  private processed = 0;
  private processedAtTrack = 0;
  private droppedBefore = 0;
  private framesBefore = 0;
  private lastTotal = 0;
  private workerDropped = 0;
  private readonly poseRate = new RateMeter();
  private newestTick = Number.NaN;
  private lastMeasured = -1;
  private dirty: [number, number] | null = null;
  private lastFlush = 0;
  private delayMs = 120;
  /** The pipeline's lookahead, ms: every frame comes back that much later, by design (not jitter). */
  private lookaheadMs = 0;
  private readonly playout = new PlayoutFollower();
  private readonly opts: Required<Omit<LiveOptions, 'lookahead'>> & Pick<LiveOptions, 'lookahead'>;

  constructor(private readonly app: App, host: HTMLElement, opts: LiveOptions) {
    this.opts = { capacity: 60 * 30, frames: 'auto', ...opts };
    this.camera = new Camera({ deviceId: opts.deviceId });
    this.camera.onState = () => {
      if (this.active) this.setPhase(this.derivedPhase());
    };
    this.camera.onTrack = (track) => {
      this.droppedBefore = this.stats.dropped;
      this.processedAtTrack = this.processed;
      this.framesBefore += this.lastTotal;
      this.lastTotal = 0;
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
    document.addEventListener('visibilitychange', () => this.post({ type: 'visible', visible: document.visibilityState === 'visible' }));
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
    const frame = (now: number): void => {
      this.onAnimationFrame(now);
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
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
    this.newestTick = Number.NaN;
    this.lastMeasured = -1;
    this.playout.reset();
    this.staleness.clear();
    this.latency.clear();
    this.stats.frames = 0;
    this.stats.dropped = 0;
    const store = this.app.store;
    store.open({ recording: win.recording, name: lt('live.name'), sampleId: null, key: 'live:camera' }, win.track, 0);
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
    if (this.app.store.recording?.recording === this.window?.recording) this.app.store.pause();
    this.setPhase('off');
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
    const t = this.take;
    this.take = null;
    this.onChange();
    return t;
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
    if (this.phase === 'pose-error' || this.phase === 'models-error') this.phase = 'loading';
    this.post({
      type: 'init',
      modelsUrl: new URL('models/', base).href,
      wasmUrl: new URL('vendor/mediapipe/wasm/', base).href,
      poseModelUrl: new URL('vendor/mediapipe/pose_landmarker_full.task', base).href,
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
        if (this.post({ type: 'stream', readable: processor.readable, session: this.streamSession, fps }, [processor.readable as unknown as Transferable])) return;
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
          const now = performance.now();
          // Camera fps: frames the worker read plus those it (or the pump) dropped.
          this.processed = m.cameraFrames;
          this.workerDropped = m.droppedFrames + this.pump.dropped;
          this.poseRate.tick(now);
          if (m.detectMs > 0) this.detect.push(m.detectMs);
          if (m.person !== this.stats.person) {
            this.stats.person = m.person;
            this.onChange();
          }
        }
        if (m.chunk.count) this.step.push(m.stepMs);
        this.lookaheadMs = (m.delayFrames * 1000) / 30;
        this.stats.blockedRequests = m.blocked;
        this.onFrames(m.chunk);
        break;
    }
  }

  private onFrames(c: LiveChunk): void {
    const win = this.window;
    if (!win || !this.active || !c.count) return;
    const now = performance.now();
    // How stale the newest frame was just before this arrival: the playout delay must cover it.
    if (Number.isFinite(this.newestTick)) this.staleness.push(now - this.newestTick, now);
    this.newestTick = c.tickTime[c.count - 1]!;
    const start = win.length;
    const shifted = win.append(c);
    const store = this.app.store;
    if (shifted) {
      this.lastMeasured = Math.max(-1, this.lastMeasured - shifted);
      this.playout.shift(shifted);
      if (store.recording?.recording === win.recording) store.seek(Math.max(0, store.playhead - shifted));
      this.dirty = [0, win.capacity];
    } else this.dirty = this.dirty ? [Math.min(this.dirty[0], start), win.length] : [start, win.length];
    this.stats.frames += c.count;
    if (this.take && !this.take.add(c)) {
      const t = this.take;
      this.take = null;
      this.onTakeFull(t);
      this.onChange();
    }
  }

  private onAnimationFrame(now: number): void {
    const win = this.window;
    const store = this.app.store;
    if (!win || store.recording?.recording !== win.recording) return;
    if (this.active && store.playing && win.length) {
      // Playout: show the moment `delay` ago, interpolated; the delay covers the worst recent lateness.
      const late = this.staleness.quantile(0.95, now);
      const want = Number.isFinite(late) ? late + 12 : 120;
      // Adapt down slowly, up at once (a starved playhead stutters; a long one only lags). The bounds are
      // for jitter: the lookahead's fixed delay comes on top, or a 0.6 s cap would starve the playhead.
      this.delayMs = want > this.delayMs ? want : this.delayMs + (want - this.delayMs) * 0.02;
      this.delayMs = Math.min(600 + this.lookaheadMs, Math.max(35 + this.lookaheadMs, this.delayMs));
      // Towards that moment at a pace close to real time, so a late batch never makes the avatar leap.
      const f = win.frameAtTime(now - this.delayMs);
      if (f !== null) store.seek(this.playout.next(f, win.newest, now));
    }
    // Latency of what is on screen now: from its camera capture to this frame.
    const shown = Math.floor(store.playhead);
    if (shown > this.lastMeasured && shown < win.length) {
      this.lastMeasured = shown;
      if (Number.isFinite(win.sourceTime[shown]!)) {
        const frac = store.playhead - shown;
        this.latency.push(now - (win.tickTime[shown]! + (frac * 1000) / 30), now);
      }
    }
    if (now - this.lastFlush > 250) {
      this.lastFlush = now;
      if (this.dirty) {
        store.emit('scores', { start: this.dirty[0], end: this.dirty[1] });
        this.dirty = null;
      }
      if (this.active) store.emit('progress', { fresh: win.length, total: win.capacity, done: true });
      const s = this.stats;
      this.countCameraFrames(now);
      s.cameraFps = this.camera.state === 'running' ? this.cameraRate.rate(now) : 0;
      s.poseFps = this.camera.state === 'running' ? this.poseRate.rate(now) : 0;
      s.latencyMs = this.latency.quantile(0.5, now);
      s.detectMs = this.detect.quantile(0.5);
      s.stepMs = this.step.quantile(0.5);
      s.bufferMs = this.delayMs;
      this.onChange();
    }
  }

  /**
   * The camera's own frame count where the browser reports it (MediaStreamTrack.stats: every frame the
   * camera produced), so fps and drops are exact; else the worker's estimate from timestamp gaps.
   */
  private countCameraFrames(now: number): void {
    const stats = (this.track as (MediaStreamTrack & { stats?: { totalFrames?: number } }) | null)?.stats;
    const total = stats?.totalFrames;
    if (typeof total === 'number' && Number.isFinite(total)) {
      this.lastTotal = total;
      this.cameraRate.push(now, this.framesBefore + total);
      this.stats.dropped = this.droppedBefore + Math.max(0, total - (this.processed - this.processedAtTrack));
    } else {
      this.cameraRate.push(now, this.processed + this.workerDropped);
      this.stats.dropped = this.workerDropped;
    }
  }

  /**
   * Calibrates the thresholds to the person in view on what the live window holds (up to its last
   * minute): src/app/scoring/calibrate-operator.ts, as the evaluation view does for a take. Returns the
   * sentence to show.
   */
  calibrate(): string {
    const win = this.window;
    if (!win || !this.modelInfo) return lt('live.calibrateWait');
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
    if (!this.active) return 'off';
    if (this.phase === 'pose-error' || this.phase === 'models-error') return this.phase;
    const cam = this.camera.state;
    if (cam === 'running' && (!this.poseReady || !this.modelInfo)) return 'loading';
    if (cam === 'off') return 'starting';
    return cam;
  }

  private setPhase(p: LivePhase): void {
    if (p === this.phase) return;
    this.phase = p;
    this.onChange();
  }
}
