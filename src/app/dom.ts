import type { StringKey } from './i18n/strings.js';
import { t } from './i18n/i18n.js';

/**
 * A small element builder: plain DOM, no framework. `i18n` sets translated text that follows language
 * changes; `aria` does the same for aria-label. Text is always set as text, never parsed as HTML.
 */
export interface Props {
  class?: string;
  id?: string;
  i18n?: StringKey;
  aria?: StringKey;
  title?: StringKey;
  text?: string;
  attrs?: Record<string, string | number | boolean>;
  on?: { [K in keyof HTMLElementEventMap]?: (e: HTMLElementEventMap[K]) => void };
}

export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Props = {},
  ...children: (Node | string | null | undefined | false)[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  if (props.class) el.className = props.class;
  if (props.id) el.id = props.id;
  if (props.i18n) {
    el.dataset.i18n = props.i18n;
    el.textContent = t(props.i18n);
  }
  if (props.aria) {
    el.setAttribute('data-i18n-aria-label', props.aria);
    el.setAttribute('aria-label', t(props.aria));
  }
  if (props.title) {
    el.setAttribute('data-i18n-title', props.title);
    el.setAttribute('title', t(props.title));
  }
  if (props.text !== undefined) el.textContent = props.text;
  if (props.attrs) {
    for (const [k, v] of Object.entries(props.attrs)) {
      if (v === false) continue;
      el.setAttribute(k, v === true ? '' : String(v));
    }
  }
  if (props.on) {
    for (const [type, fn] of Object.entries(props.on)) el.addEventListener(type, fn as EventListener);
  }
  for (const c of children) if (c !== null && c !== undefined && c !== false) el.append(c);
  return el;
}

export const SVG_NS = 'http://www.w3.org/2000/svg';

export function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number> = {},
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  return el;
}

/** Replaces an element's children. */
export function replaceChildren(el: Element, ...children: (Node | string)[]): void {
  el.replaceChildren(...children);
}

/** Whether a key event's target takes typed text (so shortcut keys leave it alone). */
export function isTextEntry(target: EventTarget | null): boolean {
  const el = target as HTMLElement | null;
  const tag = el?.tagName;
  const type = (el as HTMLInputElement | null)?.type;
  return (
    tag === 'TEXTAREA' ||
    tag === 'SELECT' ||
    !!el?.isContentEditable ||
    (tag === 'INPUT' && type !== 'checkbox' && type !== 'button' && type !== 'radio' && type !== 'range')
  );
}
