import type { AppStore } from '../app-state.js';
import { h } from '../dom.js';
import { t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import { icon } from '../playback/icons.js';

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

  constructor(store: AppStore) {
    this.title = h('strong', { class: 'notice-title' });
    this.message = h('p', { class: 'notice-message', attrs: { 'data-testid': 'error-message' } });
    this.kept = h('p', { class: 'notice-kept', i18n: 'error.kept' });
    const close = h('button', { class: 'btn btn-icon btn-quiet', aria: 'error.dismiss', title: 'error.dismiss', attrs: { type: 'button' } }, icon('close', 18));
    close.addEventListener('click', () => this.hide());
    this.element = h('div', { class: 'notice', attrs: { role: 'alert', hidden: true, 'data-testid': 'error' } },
      h('span', { class: 'notice-icon' }, icon('alert', 22)),
      h('div', { class: 'notice-body' }, this.title, this.message, this.kept),
      close);
    store.on('error', (n) => this.show(n.title, n.message, store.recording !== null));
    store.on('recording', () => this.hide());
    store.on('locale', () => {
      this.title.textContent = t(this.titleKey);
    });
    this.element.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') this.hide();
    });
  }

  show(title: StringKey, message: string, kept: boolean): void {
    this.titleKey = title;
    this.title.textContent = t(title);
    this.message.textContent = message;
    this.kept.hidden = !kept;
    this.element.hidden = false;
  }

  hide(): void {
    this.element.hidden = true;
  }
}
