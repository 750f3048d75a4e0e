import { recordingSource, type AppStore, type OpenedRecording } from '../app-state.js';
import { h } from '../dom.js';
import { locale, t } from '../i18n/i18n.js';
import { icon } from '../playback/icons.js';
import type { SampleEntry } from './sample-index.js';

/**
 * Ways to open a recording: the sample picker, the file button (a real <input type=file> behind it) and
 * drag-and-drop anywhere on the page. .vrm files go to the avatar instead.
 */
export const RECORDING_ACCEPT = '.json,.csv,.skeleton,.bvh,.txt';

export interface OpenerActions {
  openSample(s: SampleEntry): void;
  openFile(f: File): void;
  openVrm(f: File): void;
}

export class Opener {
  readonly element: HTMLElement;
  private readonly select: HTMLSelectElement;
  private readonly fileName: HTMLElement;
  private readonly progress: HTMLElement;
  private readonly notes: HTMLDetailsElement;
  private readonly notesSummary: HTMLElement;
  private readonly notesList: HTMLElement;
  private samples: SampleEntry[] = [];

  constructor(
    private readonly store: AppStore,
    private readonly actions: OpenerActions,
  ) {
    this.select = h('select', {
      class: 'select sample-select',
      aria: 'open.sampleLabel',
      attrs: { id: 'sample-select', 'data-testid': 'sample-select' },
    });
    this.select.addEventListener('change', () => {
      const s = this.samples.find((x) => x.id === this.select.value);
      if (s) actions.openSample(s);
    });
    const input = h('input', {
      class: 'visually-hidden',
      attrs: {
        type: 'file',
        accept: `${RECORDING_ACCEPT},.vrm`,
        id: 'file-input',
        'data-testid': 'file-input',
        tabindex: -1,
      },
    });
    input.addEventListener('change', () => {
      const f = input.files?.[0];
      if (f) this.route(f);
      input.value = '';
    });
    const btn = h(
      'button',
      { class: 'btn', aria: 'open.fileLabel', attrs: { type: 'button', 'data-testid': 'open-file' } },
      icon('open', 18),
      h('span', { i18n: 'open.file' }),
    );
    btn.addEventListener('click', () => input.click());
    this.fileName = h('span', { class: 'recording-name', attrs: { 'data-testid': 'recording-name' } });
    this.progress = h('span', { class: 'progress-chip', attrs: { 'aria-live': 'off' } });
    // What the reader noted about the file (bad frames treated as no body, resampling ...).
    this.notesSummary = h('summary', { class: 'notes-summary' });
    this.notesList = h('ul', { class: 'notes-list' });
    this.notes = h(
      'details',
      { class: 'notes', attrs: { hidden: true, 'data-testid': 'recording-notes' } },
      this.notesSummary,
      this.notesList,
    );
    this.element = h(
      'div',
      { class: 'opener' },
      h('label', { class: 'visually-hidden', i18n: 'open.sampleLabel', attrs: { for: 'sample-select' } }),
      this.select,
      btn,
      input,
      this.fileName,
      this.notes,
      this.progress,
    );

    store.on('recording', (o) => {
      this.select.value = o.sampleId ?? '';
      this.showName();
      this.showNotes();
    });
    store.on('progress', (p) => {
      this.progress.textContent =
        p.done || !p.total ? '' : `${t('stage.status.scoring')} ${Math.floor((100 * p.fresh) / p.total)}%`;
    });
    store.on('locale', () => {
      this.fillSamples();
      this.showName();
      this.showNotes();
    });
    this.installDrop();
  }

  setSamples(samples: SampleEntry[]): void {
    this.samples = samples;
    this.fillSamples();
  }

  /** What is open, when the sample picker does not say it; truncated by CSS, whole in the title. */
  private showName(): void {
    const o = this.store.recording;
    const text = o ? recordingLabel(o) : '';
    this.fileName.textContent = text;
    this.fileName.title = text;
    this.fileName.dataset.source = o ? recordingSource(o) : '';
  }

  private showNotes(): void {
    const w = this.store.recording?.recording.info.warnings ?? [];
    this.notes.hidden = w.length === 0;
    this.notes.open = false;
    this.notesSummary.textContent = t('open.notes', { count: w.length });
    this.notesList.replaceChildren(...w.map((x) => h('li', { text: x })));
  }

  private fillSamples(): void {
    const current = this.store.recording?.sampleId ?? '';
    const l = locale();
    const groups = new Map<string, SampleEntry[]>();
    for (const s of this.samples) {
      const g = s.group ?? '';
      if (!groups.has(g)) groups.set(g, []);
      groups.get(g)!.push(s);
    }
    const opt = (s: SampleEntry): HTMLOptionElement =>
      h('option', { attrs: { value: s.id, title: s.description ?? '' }, text: s.titles?.[l] ?? s.title });
    const children: HTMLElement[] = [
      h('option', { attrs: { value: '', disabled: true, hidden: true }, text: t('open.sample') }),
    ];
    for (const [g, list] of groups) {
      if (!g) children.push(...list.map(opt));
      else children.push(h('optgroup', { attrs: { label: groupLabel(g) } }, ...list.map(opt)));
    }
    this.select.replaceChildren(...children);
    this.select.value = current;
  }

  private route(f: File): void {
    if (f.name.toLowerCase().endsWith('.vrm')) this.actions.openVrm(f);
    else this.actions.openFile(f);
  }

  private installDrop(): void {
    const overlay = h(
      'div',
      { class: 'drop-overlay', attrs: { hidden: true, 'aria-hidden': 'true' } },
      h('div', { i18n: 'open.drop' }),
    );
    document.body.append(overlay);
    let depth = 0;
    const hasFiles = (e: DragEvent): boolean => !!e.dataTransfer && Array.from(e.dataTransfer.types).includes('Files');
    window.addEventListener('dragenter', (e) => {
      if (!hasFiles(e)) return;
      depth++;
      overlay.hidden = false;
    });
    window.addEventListener('dragleave', () => {
      depth = Math.max(0, depth - 1);
      if (!depth) overlay.hidden = true;
    });
    window.addEventListener('dragover', (e) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      if (e.dataTransfer) e.dataTransfer.dropEffect = 'copy';
    });
    window.addEventListener('drop', (e) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      depth = 0;
      overlay.hidden = true;
      const f = e.dataTransfer?.files[0];
      if (f) this.route(f);
    });
  }
}

/**
 * The top bar's words for what is open, true of each source: a file, or a replay link's clip of one, says
 * "File: walk.json" ("File: walk, 1.0–5.0 s (shared)"); the live camera is no file: "Live camera"; a
 * sample is named by the picker.
 */
export function recordingLabel(o: OpenedRecording): string {
  switch (recordingSource(o)) {
    case 'sample':
      return '';
    case 'live':
      return t('open.live');
    case 'link':
    case 'file':
      return t('open.custom', { name: o.name });
  }
}

/** The index's group ids the app knows get a translated heading; others show as written. */
function groupLabel(g: string): string {
  if (g === 'generated') return t('open.group.generated');
  if (g === 'real') return t('open.group.real');
  return g;
}
