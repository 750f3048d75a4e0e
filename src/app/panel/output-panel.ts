import type { AppStore } from '../app-state.js';
import { h } from '../dom.js';
import { fmtTime, onLocale, t } from '../i18n/i18n.js';
import { outputTable, worstMomentText } from './output-measures.js';

/**
 * What the customer sees: the corrected motion of the whole clip, judged in the worker after each
 * scoring pass (src/eval/output-quality), with its worst moment named and a button that seeks to it.
 */
export class OutputPanel {
  readonly element: HTMLElement;
  private readonly status: HTMLElement;
  private readonly seekButton: HTMLButtonElement;
  private readonly table: HTMLElement;

  constructor(private readonly store: AppStore) {
    this.status = h('p', { class: 'output-worst', attrs: { 'data-testid': 'output-worst', 'aria-live': 'polite' } });
    this.seekButton = h('button', {
      class: 'btn btn-small',
      i18n: 'panel.output.seek',
      attrs: { type: 'button', 'data-testid': 'output-worst-seek', hidden: true },
    });
    this.seekButton.addEventListener('click', () => {
      const w = this.store.track?.output?.worst;
      if (!w) return;
      this.store.pause();
      this.store.seek(w.frame);
    });
    this.table = h('div', { class: 'output-measures' });
    this.element = h(
      'section',
      { class: 'card card-output', attrs: { 'aria-labelledby': 'out-h', 'data-testid': 'output-panel' } },
      h('header', { class: 'card-head' }, h('h2', { id: 'out-h', i18n: 'panel.output' })),
      h('div', { class: 'output-worst-row' }, this.status, this.seekButton),
      h('details', { class: 'flag-raw' }, h('summary', { i18n: 'eval.output' }), this.table),
    );
    store.on('output', () => this.render());
    store.on('recording', () => this.render());
    onLocale(() => this.render());
    this.render();
  }

  private render(): void {
    const v = this.store.track?.output ?? null;
    this.element.dataset.ready = String(v !== null);
    if (!v) {
      this.status.textContent = this.store.track ? t('panel.output.pending') : '';
      this.seekButton.hidden = true;
      delete this.element.dataset.worstFrame;
      this.table.replaceChildren();
      return;
    }
    const text = worstMomentText(v, this.store.fps);
    this.status.textContent = text ?? t('panel.output.clean');
    this.seekButton.hidden = !v.worst;
    if (v.worst) {
      this.element.dataset.worstFrame = String(v.worst.frame);
      this.seekButton.setAttribute(
        'aria-label',
        t('panel.output.seekLabel', { time: fmtTime(v.worst.frame / this.store.fps) }),
      );
    } else delete this.element.dataset.worstFrame;
    this.table.replaceChildren(outputTable(v));
  }
}
