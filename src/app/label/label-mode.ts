import { PART_NAMES, type PartName } from '../../core/skeleton/joints.js';
import { LABEL_MIME, readLabels, writeLabels, type LabelFormat } from '../../labels/formats.js';
import { annotators as annotatorsOf, frameMask, type LabelFile, type LabelSegment } from '../../labels/label-file.js';
import type { AppStore, OpenedRecording } from '../app-state.js';
import { h, isTextEntry } from '../dom.js';
import { fmtRange, fmtTime, onLocale, t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import { downloadText, fileStem } from './download.js';
import { LabelEditor, type Brush } from '../../labels/label-editor.js';
import { LabelStore } from './label-store.js';
import { LabelLanes, type Lane } from './label-lanes.js';
import { loadSampleIndex, loadSampleLabels } from '../open/sample-index.js';
import { timelineView } from '../playback/timeline-zoom.js';
import { eafNotes } from '../../labels/eaf-notes.js';
import './label.css';

/**
 * Label mode: marks ranges of the current recording inappropriate, keyboard first.
 *   Space play/pause, arrows or D/F one frame (Shift: ten)  [Space and arrows are the shell's keys]
 *   hold L to mark the frames the playhead passes (playing or stepping), hold E to erase them
 *   1-6 toggle a body part (of the range under the playhead, else of the next marks), N the note,
 *   Delete removes the range under the playhead, [ ] jump between range edges,
 *   Ctrl+Z undo, Ctrl+Shift+Z (or Ctrl+Y) redo, without limit.
 * Every change is saved to IndexedDB per recording and annotator at once.
 */
const ANNOTATOR_KEY = 'decorum.annotator';
const MODE_KEY = 'decorum.labelMode';
const MAX_IMPORT_BYTES = 64 * 1024 * 1024;
const PART_KEYS = ['Digit1', 'Digit2', 'Digit3', 'Digit4', 'Digit5', 'Digit6'];

interface Paint {
  erase: boolean;
  lo: number;
  hi: number;
  last: number;
}

export class LabelMode {
  readonly element: HTMLElement;
  editor: LabelEditor | null = null;
  /** Another annotator's labels shown beside these (set by the evaluation view). */
  compare: LabelFile | null = null;
  private annotatorName: string;
  private enabled: boolean;
  private brush: Brush = { parts: [], note: '' };
  private paint: Paint | null = null;
  private recordingKey: string | null = null;
  private loadToken = 0;
  private saves = Promise.resolve();
  private pendingSaves = 0;
  private unsubscribe: (() => void) | null = null;
  private readonly listeners = new Set<() => void>();
  private readonly body: HTMLElement;
  private readonly toggle: HTMLButtonElement;
  private readonly status: HTMLElement;
  private readonly annotatorInput: HTMLInputElement;
  private readonly hereText: HTMLElement;
  private readonly partButtons = new Map<PartName, HTMLButtonElement>();
  private readonly partsLegend: HTMLElement;
  private readonly noteInput: HTMLInputElement;
  private readonly deleteButton: HTMLButtonElement;
  private readonly paintButton: HTMLButtonElement;
  private readonly undoButton: HTMLButtonElement;
  private readonly redoButton: HTMLButtonElement;
  private readonly summary: HTMLElement;
  private readonly list: HTMLElement;
  private readonly message: HTMLElement;
  private readonly fileInput: HTMLInputElement;
  /** Other annotators' saved labels of this recording, shown as lanes (read-only). */
  private others: { name: string; labels: LabelFile }[] = [];
  /** The labels a built-in sample ships with (the generator's truth), shown as a lane and evaluated when yours are empty. */
  private sampleLabels: { name: string; labels: LabelFile } | null = null;
  private readonly lanes: LabelLanes;
  private readonly othersList: HTMLElement;
  private readonly othersHead: HTMLElement;
  private readonly panel: { id: string; title: StringKey; element: HTMLElement; area: 'side'; order: number };

  constructor(private readonly store: AppStore, readonly labelStore: LabelStore) {
    this.annotatorName = readLocal(ANNOTATOR_KEY) ?? '';
    this.enabled = readLocal(MODE_KEY) === '1';

    this.toggle = h('button', { class: 'btn btn-quiet label-toggle', attrs: { type: 'button', 'aria-pressed': 'false', 'aria-controls': 'label-body' } });
    this.toggle.addEventListener('click', () => this.setEnabled(!this.enabled));
    this.status = h('span', { class: 'card-meta label-status', attrs: { role: 'status' } });

    this.annotatorInput = h('input', {
      id: 'label-annotator',
      class: 'text-input',
      attrs: { type: 'text', autocomplete: 'off', spellcheck: 'false', maxlength: 200, value: this.annotatorName },
    });
    this.annotatorInput.setAttribute('data-i18n-placeholder', 'label.annotatorPlaceholder');
    this.annotatorInput.placeholder = t('label.annotatorPlaceholder');
    this.annotatorInput.addEventListener('change', () => void this.setAnnotator(this.annotatorInput.value.trim()));
    this.annotatorInput.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this.annotatorInput.blur();
    });

    this.undoButton = this.button('label.undo', () => this.editor?.undo(), 'label.undoLabel');
    this.redoButton = this.button('label.redo', () => this.editor?.redo(), 'label.redoLabel');
    this.paintButton = this.button('label.paintStart', () => (this.paint ? this.endPaint() : this.startPaint(false)));

    this.fileInput = h('input', { class: 'visually-hidden', attrs: { type: 'file', accept: '.json,.csv,.eaf,.xml,application/json,text/csv', tabindex: -1 } });
    this.fileInput.addEventListener('change', () => {
      const f = this.fileInput.files?.[0];
      this.fileInput.value = '';
      if (f) void this.importFile(f);
    });
    const importButton = this.button('label.import', () => this.fileInput.click(), 'label.importLabel');
    const exportButtons = (['json', 'csv', 'eaf'] as const).map((f) =>
      this.button(`label.export.${f}` as StringKey, () => this.exportAs(f), `label.export.${f}Label` as StringKey));
    exportButtons.forEach((b, i) => (b.dataset.export = ['json', 'csv', 'eaf'][i]));

    this.hereText = h('span', { class: 'label-here' });
    this.partsLegend = h('legend', {});
    const parts = h('fieldset', { class: 'label-parts' }, this.partsLegend,
      ...PART_NAMES.map((p, i) => {
        const b = h('button', { class: 'chip', attrs: { type: 'button', 'aria-pressed': 'false', 'data-part': p } },
          h('kbd', { text: String(i + 1) }), h('span', { i18n: `part.${p}` as StringKey }));
        b.addEventListener('click', () => this.togglePart(p));
        this.partButtons.set(p, b);
        return b;
      }));
    this.noteInput = h('input', { id: 'label-note', class: 'text-input', attrs: { type: 'text', autocomplete: 'off', maxlength: 2000 } });
    this.noteInput.setAttribute('data-i18n-placeholder', 'label.notePlaceholder');
    this.noteInput.placeholder = t('label.notePlaceholder');
    this.noteInput.addEventListener('change', () => this.setNote(this.noteInput.value.trim()));
    this.noteInput.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this.noteInput.blur();
      if (e.key === 'Escape') {
        this.renderHere();
        this.noteInput.blur();
      }
    });
    this.deleteButton = this.button('label.delete', () => this.removeHere());

    this.summary = h('p', { class: 'label-summary' });
    this.message = h('p', { class: 'label-message', attrs: { role: 'status', 'aria-live': 'polite' } });
    this.list = h('ol', { class: 'label-list', attrs: { 'aria-label': t('label.list') } });
    this.othersHead = h('h3', { class: 'sub-head label-others-head', i18n: 'lane.others' });
    this.othersList = h('ul', { class: 'label-list label-others', attrs: { 'data-testid': 'label-others' } });

    this.body = h('div', { id: 'label-body', class: 'label-body' },
      h('div', { class: 'label-row' },
        h('label', { class: 'label-field', attrs: { for: 'label-annotator' } }, h('span', { i18n: 'label.annotator' }), this.annotatorInput),
        h('div', { class: 'label-actions' }, this.paintButton, this.undoButton, this.redoButton),
        h('div', { class: 'label-actions' }, importButton, this.fileInput, h('span', { class: 'label-sep', i18n: 'label.export' }), ...exportButtons)),
      h('div', { class: 'label-row label-row-here' },
        this.hereText, parts,
        h('label', { class: 'label-field label-note', attrs: { for: 'label-note' } }, h('span', { i18n: 'label.note' }), this.noteInput),
        this.deleteButton),
      h('p', { class: 'label-keys muted', i18n: 'label.keys' }),
      this.summary, this.message, this.list, this.othersHead, this.othersList);

    this.element = h('section', { class: 'card card-labels', attrs: { 'aria-labelledby': 'lb-h' } },
      h('header', { class: 'card-head' }, h('h2', { id: 'lb-h', i18n: 'label.title' }), this.status, this.toggle),
      this.body);

    // In the side column, so the stage keeps its height while labelling: first there in label mode, after
    // what is replaced otherwise. The ranges themselves are lanes under the timeline.
    this.panel = { id: 'labels', title: 'label.title', element: this.element, area: 'side', order: this.enabled ? 5 : 30 };
    store.addPanel(this.panel);
    this.lanes = new LabelLanes(store, timelineView(store), (i, start, end) => this.editor?.resize(i, start, end));
    timelineView(store).addLane(this.lanes.element);
    store.addKeyHandler((e) => this.onKey(e));
    window.addEventListener('keyup', (e) => {
      if (this.paint && (e.code === 'KeyL' || e.code === 'KeyE')) this.endPaint();
    });
    // A held key never gets its keyup when the window loses focus: end the stroke there.
    window.addEventListener('blur', () => this.endPaint());
    // Leaving while a change is still being written would lose it: ask first.
    window.addEventListener('beforeunload', (e) => {
      this.endPaint();
      if (this.pendingSaves > 0) e.preventDefault();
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
    b.dataset.testid = testId;
    this.toggle.before(b);
  }

  setCompare(labels: LabelFile | null): void {
    this.compare = labels;
  }

  /**
   * The labels to evaluate against: yours once you have marked a range, else the labels the sample
   * ships with (so a built-in sample can be evaluated at once); null before a recording is open.
   */
  evalLabels(): { labels: LabelFile; name: string; shipped: boolean } | null {
    const mine = this.labels();
    if (!mine) return null;
    if (mine.segments.length || !this.sampleLabels) return { labels: mine, name: this.annotatorName, shipped: false };
    return { labels: this.sampleLabels.labels, name: this.sampleLabels.name, shipped: true };
  }

  /** The shipped labels of the current sample, when it has any. */
  get shipped(): { name: string; labels: LabelFile } | null {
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
    this.annotatorInput.value = name;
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
    this.message.textContent = '';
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
    const editor = new LabelEditor(rec.frameCount, rec.fps, name, saved && saved.frameCount === rec.frameCount ? saved.segments : []);
    this.editor = editor;
    this.unsubscribe = editor.onChange(() => this.changed(r.key, name, editor));
    if (damaged) this.message.textContent = t('label.damaged');
    await this.loadOthers(r.key, name, token);
    this.renderAll();
    this.emit();
  }

  /** Everyone else's saved labels of this recording, for their lanes (a damaged record is left out). */
  private async loadOthers(key: string, me: string, token: number): Promise<void> {
    const out: { name: string; labels: LabelFile }[] = [];
    try {
      for (const name of await this.labelStore.annotators(key)) {
        if (name === me) continue;
        try {
          const labels = await this.labelStore.load(key, name);
          if (labels && this.store.recording?.key === key && labels.frameCount === this.store.frameCount) out.push({ name, labels });
        } catch {
          // Reported when that annotator's labels are opened; a lane is not worth a second message.
        }
      }
    } catch {
      return;
    }
    if (token === this.loadToken) this.others = out;
  }

  /** A built-in sample's own labels (samples/index.json "labels"), fetched from this app's origin. */
  private async loadSampleLabels(r: OpenedRecording, token: number): Promise<void> {
    if (!r.sampleId) return;
    try {
      const base = document.baseURI;
      const entry = (await loadSampleIndex(base)).find((s) => s.id === r.sampleId);
      const labels = entry ? await loadSampleLabels(base, entry, r.recording.frameCount) : null;
      if (!labels || token !== this.loadToken) return;
      const names = annotatorsOf(labels);
      this.sampleLabels = { name: names.length === 1 ? names[0]! : '', labels };
    } catch (e) {
      if (token === this.loadToken) this.store.showError({ title: 'lane.sampleError', message: (e as Error).message });
      return;
    }
    this.renderAll();
    this.emit();
  }

  private changed(key: string, name: string, editor: LabelEditor): void {
    const file = editor.toLabelFile();
    this.pendingSaves++;
    this.setStatus('label.saving');
    this.saves = this.saves
      .then(() => this.labelStore.save(key, name, file))
      .then(() => {
        // "Saved" only once the last change is written, not an earlier one.
        if (--this.pendingSaves === 0) this.setStatus(this.labelStore.persistent ? 'label.saved' : 'label.savedMemory');
      })
      .catch((e: unknown) => {
        this.pendingSaves--;
        this.setStatus('label.saveFailed');
        this.store.showError({ title: 'label.saveError', message: (e as Error).message });
      });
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
    const f = this.store.frame;
    this.paint = { erase, lo: f, hi: f, last: f };
    this.renderHere();
  }

  private onFrame(f: number): void {
    const p = this.paint;
    if (p) {
      if (this.store.playing && f < p.last) {
        // Playback looped to the start: keep what was painted and go on from here.
        this.endPaint();
        this.startPaint(p.erase);
        return;
      }
      p.lo = Math.min(p.lo, f);
      p.hi = Math.max(p.hi, f);
      p.last = f;
    }
    this.renderHere();
    if (p) this.renderLanes();
  }

  private endPaint(): void {
    const p = this.paint;
    if (!p || !this.editor) {
      this.paint = null;
      return;
    }
    this.paint = null;
    if (p.erase) this.editor.erase(p.lo, p.hi + 1);
    else this.editor.mark(p.lo, p.hi + 1, this.brush);
    this.renderHere();
    this.renderLanes();
  }

  private togglePart(part: PartName): void {
    const i = this.hereIndex();
    if (this.editor && i >= 0 && !this.paint) {
      this.editor.togglePart(i, part);
      return;
    }
    const has = this.brush.parts.includes(part);
    this.brush = { ...this.brush, parts: has ? this.brush.parts.filter((p) => p !== part) : [...this.brush.parts, part] };
    this.renderHere();
  }

  private setNote(note: string): void {
    const i = this.hereIndex();
    if (this.editor && i >= 0 && !this.paint) this.editor.setNote(i, note);
    else this.brush = { ...this.brush, note };
  }

  private removeHere(): void {
    const i = this.hereIndex();
    if (this.editor && i >= 0) this.editor.remove(i);
  }

  private jump(dir: -1 | 1): void {
    if (!this.editor) return;
    const f = this.store.frame;
    const edges = [...new Set(this.editor.segments.flatMap((s) => [s.start, Math.max(s.start, s.end - 1)]))].sort((a, b) => a - b);
    const to = dir > 0 ? edges.find((e) => e > f) : [...edges].reverse().find((e) => e < f);
    if (to !== undefined) {
      this.store.pause();
      this.store.seek(to);
    }
  }

  private onKey(e: KeyboardEvent): boolean {
    if (!this.enabled || !this.editor || isTextEntry(e.target)) return false;
    // A modal dialog (the evaluation view) has the keyboard.
    if (document.querySelector('dialog[open]')) return false;
    const mod = e.ctrlKey || e.metaKey;
    if (mod) {
      if (e.altKey) return false;
      if (e.code === 'KeyZ' || e.code === 'KeyY') {
        this.endPaint();
        if (e.code === 'KeyY' || e.shiftKey) this.editor.redo();
        else this.editor.undo();
        return true;
      }
      return false;
    }
    if (e.altKey) return false;
    switch (e.code) {
      case 'KeyD':
      case 'KeyF':
        this.store.step((e.code === 'KeyD' ? -1 : 1) * (e.shiftKey ? 10 : 1));
        return true;
      case 'KeyL':
      case 'KeyE':
        if (!e.repeat && !this.paint) this.startPaint(e.code === 'KeyE');
        return true;
      case 'KeyN':
        this.noteInput.focus();
        this.noteInput.select();
        return true;
      case 'Delete':
      case 'Backspace':
        this.removeHere();
        return true;
      case 'BracketLeft':
      case 'BracketRight':
        this.jump(e.code === 'BracketLeft' ? -1 : 1);
        return true;
    }
    const part = PART_KEYS.indexOf(e.code);
    if (part >= 0) {
      this.togglePart(PART_NAMES[part]!);
      return true;
    }
    return false;
  }

  // ---- import / export ----

  async importFile(file: File): Promise<void> {
    const r = this.store.recording;
    if (!r || !this.editor) return;
    const editor = this.editor;
    let labels: LabelFile;
    let warnings: string[];
    try {
      if (file.size > MAX_IMPORT_BYTES) throw new Error(t('label.tooBig', { name: file.name }));
      ({ labels, warnings } = readLabels(await file.text(), file.name, { frameCount: r.recording.frameCount, fps: r.recording.fps }));
    } catch (e) {
      // Nothing has been touched yet: the labels being edited stay exactly as they were.
      this.store.showError({ title: 'label.importError', message: (e as Error).message, note: 'label.unchanged' });
      return;
    }
    if (editor !== this.editor) return;
    // Into the editor: this annotator's labels, or, while the editor is still empty, a file of one
    // annotator (continuing someone's labels). Every other annotator's labels are kept for comparison.
    const groups = annotatorsOf(labels);
    if (!groups.length) {
      this.message.textContent = t('label.importedEmpty', { name: file.name });
      return;
    }
    const mine = groups.includes(this.annotatorName) ? this.annotatorName
      : groups.length <= 1 && editor.segments.length === 0 ? (groups[0] ?? '') : null;
    const lines: string[] = [];
    if (mine !== null) {
      const segs = labels.segments.filter((s) => (s.annotator ?? '') === mine);
      editor.replaceAll(segs);
      lines.push(t('label.imported', { count: segs.length, name: file.name }));
    }
    // Other annotators' labels are kept for comparison, never written over anyone's saved labels.
    const stored: string[] = [];
    for (const g of groups) {
      if (g === mine) continue;
      const name = await this.freeName(r.key, g || t('label.unnamed'));
      await this.labelStore.save(r.key, name, { ...labels, segments: labels.segments.filter((s) => (s.annotator ?? '') === g).map((s) => ({ ...s, annotator: name })) });
      stored.push(name);
    }
    if (stored.length) {
      await this.loadOthers(r.key, this.annotatorName, this.loadToken);
      this.renderLanes();
    }
    if (stored.length) lines.push(t(mine === null ? 'label.importedNone' : 'label.importedOthers', { names: stored.join(', '), name: file.name }));
    if (warnings.length) lines.push(t('label.skipped', { count: warnings.length, list: warnings.slice(0, 3).join('; ') }));
    this.message.textContent = lines.join(' ');
    this.emit();
  }

  private async freeName(key: string, name: string): Promise<string> {
    const taken = new Set(await this.labelStore.annotators(key));
    taken.add(this.annotatorName);
    if (!taken.has(name)) return name;
    for (let k = 1; ; k++) {
      const n = `${name} (${t('label.importedSuffix')}${k > 1 ? ` ${k}` : ''})`;
      if (!taken.has(n)) return n;
    }
  }

  exportAs(format: LabelFormat): void {
    const r = this.store.recording;
    const labels = this.labels();
    if (!r || !labels) return;
    this.endPaint();
    // No media descriptor: a recording is a skeleton file (.json, .csv, ...), never a video ELAN could play.
    // The .eaf says so in a comment and opens in ELAN without media (README, "Label files").
    let text = writeLabels(labels, format, { date: new Date().toISOString(), author: this.annotatorName });
    if (format === 'eaf') text = eafNotes(text, r.name);
    const ext = format === 'json' ? 'labels.json' : format === 'csv' ? 'labels.csv' : 'eaf';
    downloadText(`${fileStem(r.name, this.annotatorName)}.${ext}`, text, LABEL_MIME[format]);
  }

  // ---- rendering ----

  private button(key: StringKey, onClick: () => void, aria?: StringKey): HTMLButtonElement {
    const b = h('button', { class: 'btn btn-small', i18n: key, attrs: { type: 'button' }, ...(aria ? { aria } : {}) });
    b.addEventListener('click', onClick);
    return b;
  }

  private setStatus(key: StringKey): void {
    this.status.dataset.key = key;
    this.status.textContent = t(key);
  }

  private renderAll(): void {
    this.toggle.textContent = t('label.mode');
    this.toggle.setAttribute('aria-pressed', String(this.enabled));
    this.body.hidden = !this.enabled;
    this.element.dataset.enabled = String(this.enabled);
    this.element.dataset.annotator = this.annotatorName;
    const e = this.editor;
    this.undoButton.disabled = !e?.canUndo;
    this.redoButton.disabled = !e?.canRedo;
    if (this.status.dataset.key) this.status.textContent = t(this.status.dataset.key as StringKey);
    if (!e) {
      this.summary.textContent = '';
      this.list.replaceChildren();
      this.element.dataset.segments = '0';
      this.renderHere();
      this.renderOthers();
      this.renderLanes();
      return;
    }
    const frames = frameMask(e.toLabelFile()).reduce((a, b) => a + b, 0);
    this.element.dataset.segments = String(e.segments.length);
    this.element.dataset.frames = String(frames);
    this.summary.textContent = e.segments.length
      ? t('label.count', { count: e.segments.length, frames, seconds: fmtTime(frames / e.fps) })
      : t('label.none');
    this.list.replaceChildren(...e.segments.map((s, i) => this.row(s, i, e.fps)));
    this.renderHere();
    this.renderOthers();
    this.renderLanes();
  }

  /** Every lane: yours, the other annotators', the sample's own. */
  private laneList(): Lane[] {
    const e = this.editor;
    if (!e) return [];
    return [
      { kind: 'mine', name: this.annotatorName, segments: e.segments },
      ...this.others.map((o): Lane => ({ kind: 'other', name: o.name, segments: o.labels.segments })),
      ...(this.sampleLabels ? [{ kind: 'sample', name: this.sampleLabels.name, segments: this.sampleLabels.labels.segments } as Lane] : []),
    ];
  }

  private renderLanes(): void {
    const p = this.paint;
    this.lanes.set(this.laneList(), p ? { lo: p.lo, hi: p.hi, erase: p.erase } : null, this.enabled && !!this.editor);
  }

  /** The other lanes' ranges in the panel too: whose, when, which parts, the note. */
  private renderOthers(): void {
    const lanes = this.laneList().filter((l) => l.kind !== 'mine');
    const rows = lanes.flatMap((l) => l.segments.map((s) => {
      const seek = h('button', { class: 'label-range', text: fmtRange(s.start, s.end, this.store.fps), attrs: { type: 'button', title: this.lanes.rangeText(l, s) } });
      seek.addEventListener('click', () => {
        this.store.pause();
        this.store.seek(s.start);
      });
      const who = l.name || t('label.unnamed');
      const parts = s.parts?.length ? s.parts.map((p) => t(`part.${p}` as StringKey)).join(t('list.sep')) : t('label.wholeBody');
      return h('li', { attrs: { 'data-start': s.start, 'data-end': s.end, 'data-annotator': l.name, 'data-kind': l.kind } },
        seek, h('span', { class: 'label-row-who', text: l.kind === 'sample' ? t('lane.sample', { name: who }) : who }),
        h('span', { class: 'label-row-parts', text: parts }), h('span', { class: 'label-row-note', text: s.note ?? '', attrs: { title: s.note ?? '' } }));
    }));
    this.othersList.replaceChildren(...rows);
    this.othersHead.hidden = rows.length === 0;
    this.othersList.hidden = rows.length === 0;
  }

  private row(s: Readonly<LabelSegment>, i: number, fps: number): HTMLElement {
    const seek = h('button', {
      class: 'label-range',
      text: fmtRange(s.start, s.end, fps),
      attrs: { type: 'button', title: t('label.frames', { start: s.start, end: s.end - 1 }) },
    });
    seek.addEventListener('click', () => {
      this.store.pause();
      this.store.seek(s.start);
    });
    const parts = s.parts?.length ? s.parts.map((p) => t(`part.${p}` as StringKey)).join(t('list.sep')) : t('label.wholeBody');
    return h('li', { attrs: { 'data-index': i, 'data-start': s.start, 'data-end': s.end } },
      seek, h('span', { class: 'label-row-parts', text: parts }), h('span', { class: 'label-row-note', text: s.note ?? '', attrs: { title: s.note ?? '' } }));
  }

  /** The "at the playhead" row: which range, its parts and note (or the brush's when there is none). */
  private renderHere(): void {
    const e = this.editor;
    const i = this.hereIndex();
    const seg = e && i >= 0 && !this.paint ? e.segments[i]! : null;
    const fps = e?.fps ?? 30;
    if (this.paint) {
      this.hereText.textContent = t(this.paint.erase ? 'label.erasing' : 'label.painting', {
        start: fmtTime(this.paint.lo / fps), end: fmtTime((this.paint.hi + 1) / fps),
      });
      this.hereText.dataset.state = this.paint.erase ? 'erasing' : 'painting';
    } else if (seg) {
      this.hereText.textContent = t('label.here', { range: fmtRange(seg.start, seg.end, fps) });
      this.hereText.dataset.state = 'inappropriate';
    } else {
      this.hereText.textContent = t('label.hereNone');
      this.hereText.dataset.state = 'appropriate';
    }
    this.partsLegend.textContent = t(seg ? 'label.partsOfRange' : 'label.partsNext');
    const parts = seg ? (seg.parts ?? []) : this.brush.parts;
    for (const [p, b] of this.partButtons) b.setAttribute('aria-pressed', String(parts.includes(p)));
    if (document.activeElement !== this.noteInput) this.noteInput.value = seg ? (seg.note ?? '') : this.brush.note;
    this.deleteButton.disabled = !seg;
    this.paintButton.textContent = t(this.paint && !this.paint.erase ? 'label.paintStop' : 'label.paintStart');
    this.paintButton.setAttribute('aria-pressed', String(!!this.paint));
    for (const li of this.list.children) li.classList.toggle('is-here', Number((li as HTMLElement).dataset.index) === i);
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
