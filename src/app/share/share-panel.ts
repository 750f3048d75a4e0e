import { DecorumError, PART_COUNT } from '../../core/index.js';
import { DEFAULT_LINK_CHARS, encodeClipLink, encodeSourceLink, fitClip, type GhostView } from '../../share/index.js';
import type { AppStore, OpenedRecording } from '../app-state.js';
import { h } from '../dom.js';
import { fmt, t } from '../i18n/i18n.js';
import { loadSampleIndex } from '../open/sample-index.js';
import type { ScoringClient } from '../scoring/scoring-client.js';
import type { LabelBridgeSlot } from './label-bridge.js';
import type { LinkOpener } from './link-opener.js';

/**
 * "Copy link": shares frames [from, to) of the current recording with the settings, labels and
 * playhead. With no range typed in, it takes the longest clip around the playhead that fits in
 * DEFAULT_LINK_CHARS (the whole recording when it fits). After copying, the view switches to the clip
 * decoded from the link itself, so the sender sees exactly what the receiver will; "Back" returns to
 * the whole recording. A built-in sample too long for a link is shared by its address instead.
 */
export class SharePanel {
  readonly element: HTMLElement;
  private readonly fromInput: HTMLInputElement;
  private readonly toInput: HTMLInputElement;
  private readonly status: HTMLElement;
  private readonly output: HTMLInputElement;
  private readonly backButton: HTMLButtonElement;
  private readonly copyButton: HTMLButtonElement;
  /** The recording to go back to after viewing a clip made from it. */
  private previous: { opened: OpenedRecording; frame: number } | null = null;
  private busy = false;

  constructor(
    private readonly store: AppStore,
    private readonly scoring: Pick<ScoringClient, 'openRecording'>,
    private readonly opener: LinkOpener,
    private readonly labels: LabelBridgeSlot,
    private readonly ghost: { get(): GhostView } | null = null,
  ) {
    const num = (id: string): HTMLInputElement =>
      h('input', {
        id,
        class: 'text-input num share-time',
        attrs: {
          type: 'number',
          min: 0,
          step: 0.1,
          inputmode: 'decimal',
          placeholder: t('share.auto'),
          'data-i18n-placeholder': 'share.auto',
        },
      });
    this.fromInput = num('share-from');
    this.toInput = num('share-to');
    const around = h('button', {
      class: 'btn btn-quiet',
      i18n: 'share.around',
      title: 'share.aroundLabel',
      attrs: { type: 'button', 'data-testid': 'share-around' },
    });
    around.addEventListener('click', () => this.fillAround());
    this.copyButton = h('button', {
      class: 'btn btn-primary',
      i18n: 'share.copy',
      title: 'share.copyLabel',
      attrs: { type: 'button', 'data-testid': 'share-copy' },
    });
    this.copyButton.addEventListener('click', () => void this.copy());
    this.backButton = h('button', {
      class: 'btn btn-quiet',
      i18n: 'share.back',
      attrs: { type: 'button', hidden: true, 'data-testid': 'share-back' },
    });
    this.backButton.addEventListener('click', () => this.back());
    this.status = h('p', { class: 'card-meta share-status', attrs: { role: 'status', 'data-testid': 'share-status' } });
    this.output = h('input', {
      class: 'text-input share-output',
      aria: 'share.linkLabel',
      attrs: { type: 'text', readonly: true, hidden: true, 'data-testid': 'share-link' },
    });
    this.output.addEventListener('focus', () => this.output.select());
    this.element = h(
      'section',
      { class: 'card card-share', attrs: { 'aria-labelledby': 'sh-h' } },
      h('header', { class: 'card-head' }, h('h2', { id: 'sh-h', i18n: 'share.title' })),
      h(
        'div',
        { class: 'share-range' },
        h('label', { attrs: { for: 'share-from' }, i18n: 'share.from' }),
        this.fromInput,
        h('label', { attrs: { for: 'share-to' }, i18n: 'share.to' }),
        this.toInput,
        around,
      ),
      h('div', { class: 'share-actions' }, this.copyButton, this.backButton),
      this.status,
      this.output,
    );

    store.on('recording', (r) => {
      if (!this.opener.current || this.opener.current.key !== r.key) {
        if (!r.key.startsWith('link:')) this.previous = null;
        this.fromInput.value = '';
        this.toInput.value = '';
      }
      this.backButton.hidden = this.previous === null;
      delete this.element.dataset.track;
    });
    store.on('settings', () => delete this.element.dataset.track); // stale until the new job is done
    store.on('progress', (p) => {
      if (p.done && this.opener.current && store.recording?.key === this.opener.current.key)
        this.element.dataset.track = this.trackSummary();
    });
  }

  /** Fills the range with the longest clip around the playhead that fits in a link. */
  private fillAround(): void {
    const opened = this.store.recording;
    if (!opened) return;
    const fit = fitClip(this.linkInput(opened), this.store.frame, DEFAULT_LINK_CHARS, this.pageAddress().length);
    if (!fit) return;
    this.fromInput.value = (fit.start / opened.recording.fps).toFixed(2);
    this.toInput.value = (fit.end / opened.recording.fps).toFixed(2);
  }

  private async copy(): Promise<void> {
    const opened = this.store.recording;
    if (!opened || this.busy) return;
    this.busy = true;
    this.copyButton.disabled = true;
    try {
      const fragment = await this.makeLink(opened);
      if (!fragment) return;
      const url = this.pageAddress() + fragment;
      this.output.value = url;
      this.output.hidden = false;
      const copied = await copyText(url);
      this.status.textContent = t(copied ? 'share.copied' : 'share.copyManually', {
        chars: url.length.toLocaleString(),
      });
      this.element.dataset.link = fragment;
      // The address bar shows the link (a reload reopens it), and the view becomes the decoded clip.
      if (!opened.key.startsWith('link:')) this.previous = { opened, frame: this.store.frame };
      history.pushState(history.state, '', url);
      await this.opener.open(fragment);
      this.backButton.hidden = this.previous === null;
    } catch (e) {
      const message = e instanceof DecorumError || e instanceof Error ? e.message : String(e);
      this.store.showError({ title: 'share.makeError', message });
    } finally {
      this.busy = false;
      this.copyButton.disabled = false;
    }
  }

  /** The fragment for the chosen range, or null (with a message) when none can be made. */
  private async makeLink(opened: OpenedRecording): Promise<string | null> {
    const rec = opened.recording;
    const budget = DEFAULT_LINK_CHARS - this.pageAddress().length;
    const input = this.linkInput(opened);
    const range = this.typedRange(rec.fps, rec.frameCount) ?? fitClip(input, this.store.frame, budget);
    if (!range) {
      this.status.textContent = t('share.tooLong', { max: DEFAULT_LINK_CHARS.toLocaleString() });
      return null;
    }
    const link = encodeClipLink({ ...input, start: range.start, end: range.end });
    if (link.length <= budget) return link;
    // Too long: a built-in sample can be shared by its address; anything else needs a shorter range.
    if (opened.sampleId) {
      const sample = (await loadSampleIndex(document.baseURI)).find((s) => s.id === opened.sampleId);
      if (sample)
        return encodeSourceLink({
          ...input,
          src: `samples/${sample.file}`,
          frameCount: rec.frameCount,
          start: range.start,
          end: range.end,
        });
    }
    const fit = fitClip(input, this.store.frame, budget);
    this.status.textContent = t('share.tooLongRange', {
      chars: link.length.toLocaleString(),
      max: budget.toLocaleString(),
      seconds: fit ? fmt((fit.end - fit.start) / rec.fps, 1) : '0',
    });
    return null;
  }

  private linkInput(opened: OpenedRecording): Omit<Parameters<typeof encodeClipLink>[0], 'start' | 'end'> {
    return {
      recording: opened.recording,
      settings: this.store.settings,
      labels: this.labels.now?.current() ?? null,
      playhead: this.store.frame,
      name: opened.name.slice(0, 200),
      ...(this.ghost ? { ghost: this.ghost.get() } : {}),
    };
  }

  /** The typed range in frames, or null when both fields are empty; a bad range throws a clear error. */
  private typedRange(fps: number, frameCount: number): { start: number; end: number } | null {
    const a = this.fromInput.value.trim();
    const b = this.toInput.value.trim();
    if (!a && !b) return null;
    const start = a ? Math.round(Number(a) * fps) : 0;
    const end = b ? Math.round(Number(b) * fps) : frameCount;
    if (!Number.isFinite(start) || !Number.isFinite(end) || start < 0 || end > frameCount || end <= start) {
      throw new DecorumError(t('share.badRange', { total: fmt(frameCount / fps, 1) }), { field: 'range' });
    }
    return { start, end };
  }

  private back(): void {
    const prev = this.previous;
    if (!prev) return;
    this.previous = null;
    history.pushState(history.state, '', this.pageAddress());
    this.scoring.openRecording(prev.opened, { at: prev.frame });
  }

  private pageAddress(): string {
    return location.origin + location.pathname;
  }

  /** Per frame: the six part flags and the playing segment, e.g. "001000:3" (for tests and inspection). */
  private trackSummary(): string {
    const track = this.store.track;
    if (!track) return '';
    const out: string[] = [];
    for (let f = 0; f < track.frameCount; f++) {
      let flags = '';
      for (let p = 0; p < PART_COUNT; p++) flags += String(track.partFlags[f * PART_COUNT + p]);
      out.push(`${flags}:${track.segment[f]}`);
    }
    return out.join(',');
  }
}

/** Copies to the clipboard; false when the browser refuses or leaves a permission prompt unanswered. */
async function copyText(text: string): Promise<boolean> {
  try {
    const timeout = new Promise<never>((_, reject) => setTimeout(() => reject(new Error('timeout')), 3000));
    await Promise.race([navigator.clipboard.writeText(text), timeout]);
    return true;
  } catch {
    return false; // no permission or not a secure context: the link stays in the field to copy by hand
  }
}
