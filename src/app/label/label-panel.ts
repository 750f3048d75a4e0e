import { PART_NAMES, type PartName } from '../../core/index.js';
import { type Brush, frameMask, type LabelEditor, type LabelFormat, type LabelSegment } from '../../labels/index.js';
import { h } from '../dom.js';
import { fmtRange, fmtTime, t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import type { Lane } from './lane-layout.js';
import type { PaintStroke } from './paint-stroke.js';

/**
 * Label mode's card in the side column (the view): the mode switch, the annotator, paint / undo / redo,
 * import and export, the "at the playhead" row (its parts and note), your ranges and the other lanes'.
 * It builds the DOM and renders what label mode hands it; every action goes back through LabelPanelActions.
 */
export interface LabelPanelActions {
  toggleMode(): void;
  setAnnotator(name: string): void;
  undo(): void;
  redo(): void;
  /** The paint button: starts a stroke, or ends the one being painted. */
  togglePaint(): void;
  importFile(file: File): void;
  exportAs(format: LabelFormat): void;
  togglePart(part: PartName): void;
  setNote(note: string): void;
  /** Escape in the note field: show the note at the playhead again. */
  resetNote(): void;
  removeHere(): void;
  /** A range's time was clicked. */
  seek(frame: number): void;
  /** A range's full description ("kim · 0:12.0–0:16.0 · Right arm · note"), as its lane gives it. */
  rangeText(lane: Lane, s: Readonly<LabelSegment>): string;
}

/** What the "at the playhead" row shows (rendered on every frame, so kept small). */
export interface HereState {
  editor: LabelEditor | null;
  /** The range under the playhead, -1 for none (painting or not). */
  here: number;
  paint: PaintStroke | null;
  brush: Brush;
}

/** What the card shows. */
export interface LabelPanelState extends HereState {
  enabled: boolean;
  annotator: string;
  /** The lanes other than yours, listed in the card too. */
  others: Lane[];
  /** The recording's frame rate, for the other lanes' times. */
  fps: number;
}

export class LabelPanel {
  readonly element: HTMLElement;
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
  private readonly othersList: HTMLElement;
  private readonly othersHead: HTMLElement;

  constructor(
    private readonly actions: LabelPanelActions,
    annotator: string,
  ) {
    this.toggle = h('button', {
      class: 'btn btn-quiet label-toggle',
      attrs: { type: 'button', 'aria-pressed': 'false', 'aria-controls': 'label-body' },
    });
    this.toggle.addEventListener('click', () => actions.toggleMode());
    this.status = h('span', { class: 'card-meta label-status', attrs: { role: 'status' } });

    this.annotatorInput = h('input', {
      id: 'label-annotator',
      class: 'text-input',
      attrs: { type: 'text', autocomplete: 'off', spellcheck: 'false', maxlength: 200, value: annotator },
    });
    this.annotatorInput.setAttribute('data-i18n-placeholder', 'label.annotatorPlaceholder');
    this.annotatorInput.placeholder = t('label.annotatorPlaceholder');
    this.annotatorInput.addEventListener('change', () => actions.setAnnotator(this.annotatorInput.value.trim()));
    this.annotatorInput.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this.annotatorInput.blur();
    });

    this.undoButton = button('label.undo', () => actions.undo(), 'label.undoLabel');
    this.redoButton = button('label.redo', () => actions.redo(), 'label.redoLabel');
    this.paintButton = button('label.paintStart', () => actions.togglePaint());

    this.fileInput = h('input', {
      class: 'visually-hidden',
      attrs: { type: 'file', accept: '.json,.csv,.eaf,.xml,application/json,text/csv', tabindex: -1 },
    });
    this.fileInput.addEventListener('change', () => {
      const f = this.fileInput.files?.[0];
      this.fileInput.value = '';
      if (f) actions.importFile(f);
    });
    const importButton = button('label.import', () => this.fileInput.click(), 'label.importLabel');
    const exportButtons = (['json', 'csv', 'eaf'] as const).map((f) =>
      button(`label.export.${f}` as StringKey, () => actions.exportAs(f), `label.export.${f}Label` as StringKey),
    );
    exportButtons.forEach((b, i) => (b.dataset.export = ['json', 'csv', 'eaf'][i]));

    this.hereText = h('span', { class: 'label-here' });
    this.partsLegend = h('legend', {});
    const parts = h(
      'fieldset',
      { class: 'label-parts' },
      this.partsLegend,
      ...PART_NAMES.map((p, i) => {
        const b = h(
          'button',
          { class: 'chip', attrs: { type: 'button', 'aria-pressed': 'false', 'data-part': p } },
          h('kbd', { text: String(i + 1) }),
          h('span', { i18n: `part.${p}` as StringKey }),
        );
        b.addEventListener('click', () => actions.togglePart(p));
        this.partButtons.set(p, b);
        return b;
      }),
    );
    this.noteInput = h('input', {
      id: 'label-note',
      class: 'text-input',
      attrs: { type: 'text', autocomplete: 'off', maxlength: 2000 },
    });
    this.noteInput.setAttribute('data-i18n-placeholder', 'label.notePlaceholder');
    this.noteInput.placeholder = t('label.notePlaceholder');
    this.noteInput.addEventListener('change', () => actions.setNote(this.noteInput.value.trim()));
    this.noteInput.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this.noteInput.blur();
      if (e.key === 'Escape') {
        actions.resetNote();
        this.noteInput.blur();
      }
    });
    this.deleteButton = button('label.delete', () => actions.removeHere());

    this.summary = h('p', { class: 'label-summary' });
    this.message = h('p', { class: 'label-message', attrs: { role: 'status', 'aria-live': 'polite' } });
    this.list = h('ol', { class: 'label-list', attrs: { 'aria-label': t('label.list') } });
    this.othersHead = h('h3', { class: 'sub-head label-others-head', i18n: 'lane.others' });
    this.othersList = h('ul', { class: 'label-list label-others', attrs: { 'data-testid': 'label-others' } });

    this.body = h(
      'div',
      { id: 'label-body', class: 'label-body' },
      h(
        'div',
        { class: 'label-row' },
        h(
          'label',
          { class: 'label-field', attrs: { for: 'label-annotator' } },
          h('span', { i18n: 'label.annotator' }),
          this.annotatorInput,
        ),
        h('div', { class: 'label-actions' }, this.paintButton, this.undoButton, this.redoButton),
        h(
          'div',
          { class: 'label-actions' },
          importButton,
          this.fileInput,
          h('span', { class: 'label-sep', i18n: 'label.export' }),
          ...exportButtons,
        ),
      ),
      h(
        'div',
        { class: 'label-row label-row-here' },
        this.hereText,
        parts,
        h(
          'label',
          { class: 'label-field label-note', attrs: { for: 'label-note' } },
          h('span', { i18n: 'label.note' }),
          this.noteInput,
        ),
        this.deleteButton,
      ),
      h('p', { class: 'label-keys muted', i18n: 'label.keys' }),
      this.summary,
      this.message,
      this.list,
      this.othersHead,
      this.othersList,
    );

    this.element = h(
      'section',
      { class: 'card card-labels', attrs: { 'aria-labelledby': 'lb-h' } },
      h('header', { class: 'card-head' }, h('h2', { id: 'lb-h', i18n: 'label.title' }), this.status, this.toggle),
      this.body,
    );
  }

  /** Adds a button beside the mode switch. */
  addHeaderButton(b: HTMLButtonElement, testId: string): void {
    b.dataset.testid = testId;
    this.toggle.before(b);
  }

  showAnnotator(name: string): void {
    this.annotatorInput.value = name;
  }

  /** The line under the summary (what an import did, a damaged record). */
  say(text: string): void {
    this.message.textContent = text;
  }

  /** The save state in the header; kept as a key so a language change translates it. */
  setStatus(key: StringKey): void {
    this.status.dataset.key = key;
    this.status.textContent = t(key);
  }

  focusNote(): void {
    this.noteInput.focus();
    this.noteInput.select();
  }

  render(s: LabelPanelState): void {
    this.toggle.textContent = t('label.mode');
    this.toggle.setAttribute('aria-pressed', String(s.enabled));
    this.body.hidden = !s.enabled;
    this.element.dataset.enabled = String(s.enabled);
    this.element.dataset.annotator = s.annotator;
    const e = s.editor;
    this.undoButton.disabled = !e?.canUndo;
    this.redoButton.disabled = !e?.canRedo;
    if (this.status.dataset.key) this.status.textContent = t(this.status.dataset.key as StringKey);
    if (!e) {
      this.summary.textContent = '';
      this.list.replaceChildren();
      this.element.dataset.segments = '0';
      this.renderHere(s);
      this.renderOthers(s);
      return;
    }
    const frames = frameMask(e.toLabelFile()).reduce((a, b) => a + b, 0);
    this.element.dataset.segments = String(e.segments.length);
    this.element.dataset.frames = String(frames);
    this.summary.textContent = e.segments.length
      ? t('label.count', { count: e.segments.length, frames, seconds: fmtTime(frames / e.fps) })
      : t('label.none');
    this.list.replaceChildren(...e.segments.map((seg, i) => this.row(seg, i, e.fps)));
    this.renderHere(s);
    this.renderOthers(s);
  }

  /** The "at the playhead" row: which range, its parts and note (or the brush's when there is none). */
  renderHere(s: HereState): void {
    const { editor: e, here: i, paint } = s;
    const seg = e && i >= 0 && !paint ? e.segments[i]! : null;
    const fps = e?.fps ?? 30;
    if (paint) {
      this.hereText.textContent = t(paint.erase ? 'label.erasing' : 'label.painting', {
        start: fmtTime(paint.lo / fps),
        end: fmtTime((paint.hi + 1) / fps),
      });
      this.hereText.dataset.state = paint.erase ? 'erasing' : 'painting';
    } else if (seg) {
      this.hereText.textContent = t('label.here', { range: fmtRange(seg.start, seg.end, fps) });
      this.hereText.dataset.state = 'inappropriate';
    } else {
      this.hereText.textContent = t('label.hereNone');
      this.hereText.dataset.state = 'appropriate';
    }
    this.partsLegend.textContent = t(seg ? 'label.partsOfRange' : 'label.partsNext');
    const parts = seg ? (seg.parts ?? []) : s.brush.parts;
    for (const [p, b] of this.partButtons) b.setAttribute('aria-pressed', String(parts.includes(p)));
    if (document.activeElement !== this.noteInput) this.noteInput.value = seg ? (seg.note ?? '') : s.brush.note;
    this.deleteButton.disabled = !seg;
    this.paintButton.textContent = t(paint && !paint.erase ? 'label.paintStop' : 'label.paintStart');
    this.paintButton.setAttribute('aria-pressed', String(!!paint));
    for (const li of this.list.children)
      li.classList.toggle('is-here', Number((li as HTMLElement).dataset.index) === i);
  }

  /** The other lanes' ranges in the panel too: whose, when, which parts, the note. */
  private renderOthers(s: LabelPanelState): void {
    const rows = s.others.flatMap((l) =>
      l.segments.map((seg) => {
        const seek = h('button', {
          class: 'label-range',
          text: fmtRange(seg.start, seg.end, s.fps),
          attrs: { type: 'button', title: this.actions.rangeText(l, seg) },
        });
        seek.addEventListener('click', () => this.actions.seek(seg.start));
        const who = l.name || t('label.unnamed');
        return h(
          'li',
          { attrs: { 'data-start': seg.start, 'data-end': seg.end, 'data-annotator': l.name, 'data-kind': l.kind } },
          seek,
          h('span', { class: 'label-row-who', text: l.kind === 'sample' ? t('lane.sample', { name: who }) : who }),
          h('span', { class: 'label-row-parts', text: partsText(seg) }),
          h('span', { class: 'label-row-note', text: seg.note ?? '', attrs: { title: seg.note ?? '' } }),
        );
      }),
    );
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
    seek.addEventListener('click', () => this.actions.seek(s.start));
    return h(
      'li',
      { attrs: { 'data-index': i, 'data-start': s.start, 'data-end': s.end } },
      seek,
      h('span', { class: 'label-row-parts', text: partsText(s) }),
      h('span', { class: 'label-row-note', text: s.note ?? '', attrs: { title: s.note ?? '' } }),
    );
  }
}

function button(key: StringKey, onClick: () => void, aria?: StringKey): HTMLButtonElement {
  const b = h('button', { class: 'btn btn-small', i18n: key, attrs: { type: 'button' }, ...(aria ? { aria } : {}) });
  b.addEventListener('click', onClick);
  return b;
}

/** "Right arm, Head", or "Whole body" for a range without parts. */
function partsText(s: Readonly<LabelSegment>): string {
  return s.parts?.length ? s.parts.map((p) => t(`part.${p}` as StringKey)).join(t('list.sep')) : t('label.wholeBody');
}
