import type { PartName } from '../../core/index.js';
import {
  type Brush,
  edgeFrom,
  evalTarget,
  LabelEditor,
  type LabelFile,
  type LabelFormat,
  type NamedLabels,
  othersOf,
  SaveQueue,
  type SaveState,
  setNoteAt,
  shippedName,
  togglePartAt,
} from '../../labels/index.js';
import type { AppStore, OpenedRecording } from '../app-state.js';
import { onLocale, t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import { loadSampleIndex, loadSampleLabels } from '../open/sample-index.js';
import { timelineView } from '../playback/timeline-zoom.js';
import { downloadText } from './download.js';
import { bindLabelKeys } from './label-keys.js';
import { LabelLanes } from './label-lanes.js';
import { LabelPanel, type HereState } from './label-panel.js';
import type { LabelStore } from './label-store.js';
import { exportFile, importLabelFile } from './label-transfer.js';
import { laneList, type Lane } from './lane-layout.js';
import { PaintStroke } from './paint-stroke.js';
import './label.css';

/**
 * Label mode: marks ranges of the current recording inappropriate, keyboard first (the keys:
 * label-keys.ts). This module holds its state and assembles the parts: the card (label-panel.ts), the
 * lanes under the timeline (label-lanes.ts), the painted stroke (paint-stroke.ts), label files in and out
 * (label-transfer.ts), and the pure rules in src/labels (editing, edits at the playhead, import merging,
 * the save queue, the other annotators' and the sample's labels).
 * Every change is saved to IndexedDB per recording and annotator at once.
 */
const ANNOTATOR_KEY = 'decorum.annotator';
const MODE_KEY = 'decorum.labelMode';

const SAVE_STATUS: Record<Exclude<SaveState, 'saved'>, StringKey> = {
  saving: 'label.saving',
  failed: 'label.saveFailed',
};

export class LabelMode {
  readonly element: HTMLElement;
  editor: LabelEditor | null = null;
  /** Another annotator's labels shown beside these (set by the evaluation view). */
  compare: LabelFile | null = null;
  private annotatorName: string;
  private enabled: boolean;
  private brush: Brush = { parts: [], note: '' };
  private paint: PaintStroke | null = null;
  private recordingKey: string | null = null;
  private loadToken = 0;
  private readonly saves: SaveQueue;
  private unsubscribe: (() => void) | null = null;
  private readonly listeners = new Set<() => void>();
  private readonly view: LabelPanel;
  /** Other annotators' saved labels of this recording, shown as lanes (read-only). */
  private others: NamedLabels[] = [];
  /** The labels a built-in sample ships with (the generator's truth), shown as a lane and evaluated when yours are empty. */
  private sampleLabels: NamedLabels | null = null;
  private readonly lanes: LabelLanes;
  private readonly panel: { id: string; title: StringKey; element: HTMLElement; area: 'side'; order: number };

  constructor(
    private readonly store: AppStore,
    readonly labelStore: LabelStore,
  ) {
    this.annotatorName = readLocal(ANNOTATOR_KEY) ?? '';
    this.enabled = readLocal(MODE_KEY) === '1';
    this.saves = new SaveQueue(labelStore, (state, e) => {
      this.view.setStatus(
        state === 'saved' ? (labelStore.persistent ? 'label.saved' : 'label.savedMemory') : SAVE_STATUS[state],
      );
      if (state === 'failed') store.showError({ title: 'label.saveError', message: (e as Error).message });
    });

    this.view = new LabelPanel(
      {
        toggleMode: () => this.setEnabled(!this.enabled),
        setAnnotator: (name) => void this.setAnnotator(name),
        undo: () => this.editor?.undo(),
        redo: () => this.editor?.redo(),
        togglePaint: () => (this.paint ? this.endPaint() : this.startPaint(false)),
        importFile: (f) => void this.importFile(f),
        exportAs: (f) => this.exportAs(f),
        togglePart: (p) => this.togglePart(p),
        setNote: (note) => this.setNote(note),
        resetNote: () => this.renderHere(),
        removeHere: () => this.removeHere(),
        seek: (frame) => {
          this.store.pause();
          this.store.seek(frame);
        },
        rangeText: (l, s) => this.lanes.rangeText(l, s),
      },
      this.annotatorName,
    );
    this.element = this.view.element;

    // In the side column, so the stage keeps its height while labelling: first there in label mode, after
    // what is replaced otherwise. The ranges themselves are lanes under the timeline.
    this.panel = {
      id: 'labels',
      title: 'label.title',
      element: this.element,
      area: 'side',
      order: this.enabled ? 5 : 30,
    };
    store.addPanel(this.panel);
    this.lanes = new LabelLanes(store, timelineView(store), (i, start, end) => this.editor?.resize(i, start, end));
    timelineView(store).addLane(this.lanes.element);
    bindLabelKeys(store, {
      active: () => this.enabled && !!this.editor,
      painting: () => this.paint !== null,
      undo: () => this.editor?.undo(),
      redo: () => this.editor?.redo(),
      startPaint: (erase) => this.startPaint(erase),
      endPaint: () => this.endPaint(),
      focusNote: () => this.view.focusNote(),
      removeHere: () => this.removeHere(),
      jump: (dir) => this.jump(dir),
      togglePart: (p) => this.togglePart(p),
    });
    // Leaving while a change is still being written would lose it: ask first.
    window.addEventListener('beforeunload', (e) => {
      this.endPaint();
      if (this.saves.pending > 0) e.preventDefault();
    });
    store.on('recording', (r) => void this.openRecording(r));
    store.on('frame', (f) => this.onFrame(f));
    onLocale(() => this.renderAll());
    if (store.recording) void this.openRecording(store.recording);
    this.renderAll();
  }

  get annotator(): string {
    return this.annotatorName;
  }

  get key(): string | null {
    return this.recordingKey;
  }

  /** The current annotator's labels (null before a recording is open). */
  labels(): LabelFile | null {
    return this.editor?.toLabelFile() ?? null;
  }

  /** Called when the labels, the annotator or the recording change. */
  onLabels(fn: () => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  get isEnabled(): boolean {
    return this.enabled;
  }

  setEnabled(on: boolean): void {
    if (!on) this.endPaint();
    this.enabled = on;
    writeLocal(MODE_KEY, on ? '1' : '0');
    this.placePanel();
    this.renderAll();
    this.emit();
  }

  /** Adds a button beside the mode switch (e.g. the evaluation view's "Evaluate"). */
  addHeaderButton(b: HTMLButtonElement, testId: string): void {
    this.view.addHeaderButton(b, testId);
  }

  setCompare(labels: LabelFile | null): void {
    this.compare = labels;
  }

  /** The labels to evaluate against (src/labels/label-sources.ts `evalTarget`). */
  evalLabels(): { labels: LabelFile; name: string; shipped: boolean } | null {
    return evalTarget(this.labels(), this.annotatorName, this.sampleLabels);
  }

  /** The shipped labels of the current sample, when it has any. */
  get shipped(): NamedLabels | null {
    return this.sampleLabels;
  }

  /** Label mode on: the card goes first in the side column (the panel order), off: after the explanation. */
  private placePanel(): void {
    const order = this.enabled ? 5 : 30;
    if (this.panel.order === order) return;
    this.panel.order = order;
    this.store.panels.sort((a, b) => (a.order ?? 50) - (b.order ?? 50));
    this.store.emit('panel', this.panel);
  }

  async setAnnotator(name: string): Promise<void> {
    if (name === this.annotatorName) return;
    this.endPaint();
    this.annotatorName = name;
    this.view.showAnnotator(name);
    writeLocal(ANNOTATOR_KEY, name);
    if (this.store.recording) await this.openRecording(this.store.recording);
  }

  // ---- loading and saving ----

  private async openRecording(r: OpenedRecording): Promise<void> {
    this.endPaint();
    const token = ++this.loadToken;
    const name = this.annotatorName;
    this.unsubscribe?.();
    this.unsubscribe = null;
    this.editor = null;
    this.recordingKey = r.key;
    this.view.say('');
    this.others = [];
    this.sampleLabels = null;
    this.renderAll();
    void this.loadSampleLabels(r, token);
    let saved: LabelFile | null = null;
    let damaged = false;
    try {
      saved = await this.labelStore.load(r.key, name);
    } catch (e) {
      // A damaged record is left as it is; the editor starts empty and is saved only after an edit.
      damaged = true;
      this.store.showError({ title: 'label.loadError', message: (e as Error).message });
    }
    if (token !== this.loadToken) return;
    const rec = r.recording;
    const editor = new LabelEditor(
      rec.frameCount,
      rec.fps,
      name,
      saved && saved.frameCount === rec.frameCount ? saved.segments : [],
    );
    this.editor = editor;
    this.unsubscribe = editor.onChange(() => this.changed(r.key, name, editor));
    if (damaged) this.view.say(t('label.damaged'));
    await this.loadOthers(r.key, name, token);
    this.renderAll();
    this.emit();
  }

  /** Everyone else's saved labels of this recording, for their lanes. */
  private async loadOthers(key: string, me: string, token: number): Promise<void> {
    const out = await othersOf(
      this.labelStore,
      key,
      me,
      (labels) => this.store.recording?.key === key && labels.frameCount === this.store.frameCount,
    );
    if (out && token === this.loadToken) this.others = out;
  }

  /** A built-in sample's own labels (samples/index.json "labels"), fetched from this app's origin. */
  private async loadSampleLabels(r: OpenedRecording, token: number): Promise<void> {
    if (!r.sampleId) return;
    try {
      const base = document.baseURI;
      const entry = (await loadSampleIndex(base)).find((s) => s.id === r.sampleId);
      const labels = entry ? await loadSampleLabels(base, entry, r.recording.frameCount) : null;
      if (!labels || token !== this.loadToken) return;
      this.sampleLabels = { name: shippedName(labels), labels };
    } catch (e) {
      if (token === this.loadToken) this.store.showError({ title: 'lane.sampleError', message: (e as Error).message });
      return;
    }
    this.renderAll();
    this.emit();
  }

  private changed(key: string, name: string, editor: LabelEditor): void {
    this.saves.save(key, name, editor.toLabelFile());
    this.renderAll();
    this.emit();
  }

  private emit(): void {
    for (const fn of [...this.listeners]) fn();
  }

  // ---- editing ----

  private hereIndex(): number {
    return this.editor ? this.editor.segmentAt(this.store.frame) : -1;
  }

  private startPaint(erase: boolean): void {
    if (!this.editor) return;
    this.paint = new PaintStroke(erase, this.store.frame);
    this.renderHere();
  }

  private onFrame(f: number): void {
    const p = this.paint;
    if (p && !p.follow(f, this.store.playing)) {
      // Playback looped to the start: keep what was painted and go on from here.
      this.endPaint();
      this.startPaint(p.erase);
      return;
    }
    this.renderHere();
    if (p) this.renderLanes();
  }

  private endPaint(): void {
    const p = this.paint;
    this.paint = null;
    if (!p || !this.editor) return;
    p.applyTo(this.editor, this.brush);
    this.renderHere();
    this.renderLanes();
  }

  private togglePart(part: PartName): void {
    const next = togglePartAt(this.editor, this.brush, this.store.frame, this.paint !== null, part);
    if (next === this.brush) return;
    this.brush = next;
    this.renderHere();
  }

  private setNote(note: string): void {
    this.brush = setNoteAt(this.editor, this.brush, this.store.frame, this.paint !== null, note);
  }

  private removeHere(): void {
    const i = this.hereIndex();
    if (this.editor && i >= 0) this.editor.remove(i);
  }

  private jump(dir: -1 | 1): void {
    if (!this.editor) return;
    const to = edgeFrom(this.editor.segments, this.store.frame, dir);
    if (to !== undefined) {
      this.store.pause();
      this.store.seek(to);
    }
  }

  // ---- import / export ----

  async importFile(file: File): Promise<void> {
    const r = this.store.recording;
    const editor = this.editor;
    if (!r || !editor) return;
    const done = await importLabelFile(file, {
      recording: { key: r.key, frameCount: r.recording.frameCount, fps: r.recording.fps },
      editor,
      annotator: () => this.annotatorName,
      store: this.labelStore,
      current: () => editor === this.editor,
      showError: (n) => this.store.showError(n),
    });
    if (!done) return;
    if (done.stored) {
      await this.loadOthers(r.key, this.annotatorName, this.loadToken);
      this.renderLanes();
    }
    this.view.say(done.text);
    if (done.changed) this.emit();
  }

  exportAs(format: LabelFormat): void {
    const r = this.store.recording;
    const labels = this.labels();
    if (!r || !labels) return;
    this.endPaint();
    const f = exportFile(labels, format, r.name, this.annotatorName, new Date().toISOString());
    downloadText(f.name, f.text, f.mime);
  }

  // ---- rendering ----

  private hereState(): HereState {
    return { editor: this.editor, here: this.hereIndex(), paint: this.paint, brush: this.brush };
  }

  private renderAll(): void {
    this.view.render({
      ...this.hereState(),
      enabled: this.enabled,
      annotator: this.annotatorName,
      others: this.laneList().filter((l) => l.kind !== 'mine'),
      fps: this.store.fps,
    });
    this.renderLanes();
  }

  private renderHere(): void {
    this.view.renderHere(this.hereState());
  }

  /** Every lane: yours, the other annotators', the sample's own. */
  private laneList(): Lane[] {
    const e = this.editor;
    return laneList(e ? { name: this.annotatorName, segments: e.segments } : null, this.others, this.sampleLabels);
  }

  private renderLanes(): void {
    this.lanes.set(this.laneList(), this.paint?.overlay() ?? null, this.enabled && !!this.editor);
  }
}

function readLocal(key: string): string | null {
  try {
    return localStorage.getItem(key);
  } catch {
    return null;
  }
}

function writeLocal(key: string, value: string): void {
  try {
    localStorage.setItem(key, value);
  } catch {
    // Private mode: the choice just is not remembered.
  }
}
