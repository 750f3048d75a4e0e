import type { ContactKind, Recording } from '../core/index.js';
import type { Locale } from './i18n/strings.js';
import type { StringKey } from './i18n/strings.js';
import type { OutputView, ScoreTrack } from '../scoring/index.js';
import type { Settings } from './scoring/app-settings.js';

/**
 * The app's shared state and its events: the one place feature modules (playback, panel, label mode,
 * sharing, live) read from and plug into. Modules never reach into each other; they read the store, call
 * its actions, listen to its events, and add panels, keys and timeline layers through it.
 */
export interface OpenedRecording {
  recording: Recording;
  /** Shown to the user: sample title or file name. */
  name: string;
  /** Built-in sample id when it is one (it goes in the URL). */
  sampleId: string | null;
  /** Stable key for this content (sample id, or file name + size + frames): label storage keys on it. */
  key: string;
}

export interface ErrorNotice {
  /** Headline (translation key). */
  title: StringKey;
  /** What and where, e.g. DecorumError's message "walk.json, frame 12, field "bodies": ...". */
  message: string;
  /** A line the app adds after the message (translation key), e.g. "Your labels are unchanged." */
  note?: StringKey;
  /**
   * Stays when another recording opens (until dismissed): a message about why the page shows something
   * else than asked for (a broken link, a sample that does not exist) must outlast the fallback opening.
   */
  sticky?: boolean;
}

/**
 * Where the current recording comes from, for words that must be true of it: a built-in sample, a file
 * the user opened, a replay link, or the live camera (src/live opens it with key "live:…" and format
 * "live"; it is scored as it arrives, so nothing is ever "ahead" of it).
 */
export type RecordingSource = 'sample' | 'file' | 'link' | 'live';

export function recordingSource(o: OpenedRecording): RecordingSource {
  if (o.recording.info.format === 'live' || o.key.startsWith('live:')) return 'live';
  if (o.sampleId) return 'sample';
  if (o.key.startsWith('link:')) return 'link';
  return 'file';
}

export interface AppEvents {
  /** A new recording is current; its track is empty until the worker streams scores. */
  recording: OpenedRecording;
  /** Frames [start, end) of the current track were (re)written. */
  scores: { start: number; end: number };
  /** Scoring progress for the current job. */
  progress: { fresh: number; total: number; done: boolean };
  settings: Settings;
  /** The integer frame under the playhead changed (at most once per animation frame). */
  frame: number;
  play: boolean;
  speed: number;
  locale: Locale;
  error: ErrorNotice;
  /** A panel was added (the layout mounts it). */
  panel: PanelSpec;
  /** The models are loaded: their calibrated per-joint thresholds. */
  models: { thresholds: number[]; scoringThreads: number };
  /** The current track's output was judged (null: cleared, a new job is running). */
  output: OutputView | null;
}

type Listener<T> = (value: T) => void;

/** A panel a feature module adds to the layout. */
export interface PanelSpec {
  id: string;
  /** Translated heading. */
  title: StringKey;
  element: HTMLElement;
  /** 'side': the explanation column; 'bottom': under the timeline. */
  area: 'side' | 'bottom';
  /** Lower comes first (built-in panels use 0-100). */
  order?: number;
}

/** A key handler; return true when it handled the key (stops the rest). Later handlers run first. */
export type KeyHandler = (e: KeyboardEvent) => boolean;

/** Draws over the timeline strip (e.g. label ranges). x(frame) maps a frame to a canvas x. */
export interface TimelineLayer {
  id: string;
  draw(
    ctx: CanvasRenderingContext2D,
    view: { x(frame: number): number; width: number; height: number; track: ScoreTrack | null },
  ): void;
}

export class AppStore {
  recording: OpenedRecording | null = null;
  track: ScoreTrack | null = null;
  settings: Settings;
  /** The model card's settings, for "reset". */
  readonly defaults: Settings;
  /** Playhead in frames, fractional while playing (the avatar interpolates between frames). */
  playhead = 0;
  playing = false;
  speed = 1;
  /** Names of the library's segments, by index (from the worker once the models load). */
  segmentNames: string[] = [];
  /** Per joint, what its proposed score says when a contact channel gives it (from the worker with the models). */
  contactHints: (ContactKind | null)[] = [];
  readonly panels: PanelSpec[] = [];
  readonly timelineLayers: TimelineLayer[] = [];
  private readonly keyHandlers: KeyHandler[] = [];
  private readonly listeners = new Map<keyof AppEvents, Set<Listener<never>>>();
  private lastFrame = -1;

  constructor(defaults: Settings) {
    this.defaults = defaults;
    this.settings = defaults;
  }

  on<K extends keyof AppEvents>(type: K, fn: Listener<AppEvents[K]>): () => void {
    let set = this.listeners.get(type);
    if (!set) this.listeners.set(type, (set = new Set()));
    set.add(fn as Listener<never>);
    return () => set.delete(fn as Listener<never>);
  }

  emit<K extends keyof AppEvents>(type: K, value: AppEvents[K]): void {
    const set = this.listeners.get(type);
    if (!set) return;
    for (const fn of [...set]) {
      try {
        (fn as Listener<AppEvents[K]>)(value);
      } catch (e) {
        // One module's bug must not stop the others from updating.
        console.error(`listener for "${type}" failed`, e);
      }
    }
  }

  /** Makes a recording current (the caller has already read it without error). */
  open(opened: OpenedRecording, track: ScoreTrack, at = 0): void {
    this.recording = opened;
    this.track = track;
    this.lastFrame = -1;
    this.playhead = clampFrame(at, opened.recording.frameCount);
    this.emit('recording', opened);
    this.emitFrame();
  }

  get frameCount(): number {
    return this.recording?.recording.frameCount ?? 0;
  }

  get fps(): number {
    return this.recording?.recording.fps ?? 30;
  }

  /** Integer frame under the playhead. */
  get frame(): number {
    return Math.min(Math.max(0, Math.floor(this.playhead)), Math.max(0, this.frameCount - 1));
  }

  seek(frame: number): void {
    this.playhead = clampFrame(frame, this.frameCount);
    this.emitFrame();
  }

  step(frames: number): void {
    this.pause();
    this.seek(Math.round(this.frame + frames));
  }

  /**
   * One render-loop step: moves the playhead by wall-clock seconds, but never into frames the worker has
   * not scored yet. Returns true while playback waits for the scoring worker ("Scoring ahead…"). A live
   * view is scored as the camera delivers it (src/live moves its playhead while the camera runs): its
   * newest frame is never waiting on the worker, so it never says so.
   */
  tick(seconds: number): boolean {
    const track = this.track;
    if (!this.playing || !track || !this.recording) return false;
    const next = Math.floor(this.playhead + seconds * this.fps * this.speed) + 1;
    const need = next >= this.frameCount ? 0 : next;
    if (track.has(need) || (track.has(this.frameCount - 1) && next >= this.frameCount)) {
      this.advance(seconds);
      return false;
    }
    return recordingSource(this.recording) !== 'live';
  }

  /** Advances the playhead by wall-clock seconds; called by the render loop. */
  advance(seconds: number): void {
    if (!this.playing || !this.frameCount) return;
    let next = this.playhead + seconds * this.fps * this.speed;
    if (next >= this.frameCount - 1) next = 0; // a store display loops
    this.playhead = next;
    this.emitFrame();
  }

  play(): void {
    if (this.playing || !this.frameCount) return;
    this.playing = true;
    this.emit('play', true);
  }

  pause(): void {
    if (!this.playing) return;
    this.playing = false;
    this.emit('play', false);
  }

  toggle(): void {
    if (this.playing) this.pause();
    else this.play();
  }

  setSpeed(speed: number): void {
    this.speed = speed;
    this.emit('speed', speed);
  }

  setSettings(next: Settings): void {
    this.settings = next;
    this.emit('settings', next);
  }

  showError(notice: ErrorNotice): void {
    this.emit('error', notice);
  }

  addPanel(panel: PanelSpec): void {
    this.panels.push(panel);
    this.panels.sort((a, b) => (a.order ?? 50) - (b.order ?? 50));
    this.emit('panel', panel);
  }

  addKeyHandler(fn: KeyHandler): () => void {
    this.keyHandlers.unshift(fn);
    return () => {
      const i = this.keyHandlers.indexOf(fn);
      if (i >= 0) this.keyHandlers.splice(i, 1);
    };
  }

  handleKey(e: KeyboardEvent): boolean {
    for (const fn of this.keyHandlers) if (fn(e)) return true;
    return false;
  }

  addTimelineLayer(layer: TimelineLayer): void {
    this.timelineLayers.push(layer);
    this.emit('scores', { start: 0, end: 0 });
  }

  private emitFrame(): void {
    const f = this.frame;
    if (f === this.lastFrame) return;
    this.lastFrame = f;
    this.emit('frame', f);
  }
}

function clampFrame(f: number, n: number): number {
  if (!Number.isFinite(f) || n <= 0) return 0;
  return Math.min(Math.max(0, f), n - 1);
}
