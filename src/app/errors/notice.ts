import type { AppStore } from '../app-state.js';
import { h } from '../dom.js';
import { t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import { icon } from '../playback/icons.js';
import { describeError } from './describe.js';

/**
 * One clear message for a problem (a broken file, a failed sample, the worker stopping): what and where,
 * and that the current recording keeps playing. A newer message replaces the older one, so there is only
 * ever one; it stays until dismissed (Escape or the button) or the next file opens fine.
 */
export class ErrorNotice {
  readonly element: HTMLElement;
  private readonly title: HTMLElement;
  private readonly message: HTMLElement;
  private readonly kept: HTMLElement;
  private titleKey: StringKey = 'error.title';
  private raw = '';
  private noteKey: StringKey | null = null;
  private sticky = false;

  constructor(store: AppStore) {
    this.title = h('strong', { class: 'notice-title' });
    this.message = h('p', { class: 'notice-message', attrs: { 'data-testid': 'error-message' } });
    this.kept = h('p', { class: 'notice-kept', i18n: 'error.kept' });
    const close = h(
      'button',
      { class: 'btn btn-icon btn-quiet', aria: 'error.dismiss', title: 'error.dismiss', attrs: { type: 'button' } },
      icon('close', 18),
    );
    close.addEventListener('click', () => this.hide());
    this.element = h(
      'div',
      { class: 'notice', attrs: { role: 'alert', hidden: true, 'data-testid': 'error' } },
      h('span', { class: 'notice-icon' }, icon('alert', 22)),
      h('div', { class: 'notice-body' }, this.title, this.message, this.kept),
      close,
    );
    store.on('error', (n) => {
      this.show(n.title, n.message, store.recording !== null, n.note);
      this.sticky = n.sticky === true;
    });
    store.on('recording', () => {
      if (this.sticky) this.kept.hidden = true;
      else this.hide();
    });
    store.on('locale', () => this.render());
    this.element.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') this.hide();
    });
  }

  show(title: StringKey, message: string, kept: boolean, note?: StringKey): void {
    this.titleKey = title;
    this.raw = message;
    this.noteKey = note ?? null;
    this.render();
    this.kept.hidden = !kept;
    this.element.hidden = false;
  }

  /** In the current language: the headline, where it happened and the app's own words (see describe.ts). */
  private render(): void {
    this.title.textContent = t(this.titleKey);
    const d = describeError(this.raw);
    const detail = h('span', { class: 'notice-detail', text: d.detail });
    if (d.untranslatedLabel) detail.lang = 'en';
    // Outside English, a detail left as written goes on its own line, labelled, after the translated where.
    const what = h(
      'span',
      { class: d.untranslatedLabel ? 'notice-what notice-what-untranslated' : 'notice-what' },
      ...(d.untranslatedLabel ? [h('span', { class: 'notice-untranslated', text: `${d.untranslatedLabel} ` })] : []),
      detail,
      ...(this.noteKey ? [h('span', { class: 'notice-note', text: ` — ${t(this.noteKey)}` })] : []),
    );
    this.message.replaceChildren(
      ...(d.where ? [h('span', { class: 'notice-where', text: d.where + d.sep })] : []),
      what,
    );
  }

  hide(): void {
    this.sticky = false;
    this.element.hidden = true;
  }
}
