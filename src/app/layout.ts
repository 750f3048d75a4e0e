import type { AppStore, PanelSpec } from './app-state.js';
import { h } from './dom.js';

/**
 * The page: a top bar (brand, recording picker, language), the stage with the avatar and, under it, the
 * transport and timeline; the explanation column on the right runs the full height. Panels registered in the store
 * (built-in or from feature modules) are mounted in their area in order, including ones added later.
 */
export interface Layout {
  root: HTMLElement;
  topbarStart: HTMLElement;
  topbarEnd: HTMLElement;
  stage: HTMLElement;
  side: HTMLElement;
  transport: HTMLElement;
  bottom: HTMLElement;
  notices: HTMLElement;
}

export function createLayout(root: HTMLElement, store: AppStore): Layout {
  const topbarStart = h('div', { class: 'topbar-start' });
  const topbarEnd = h('div', { class: 'topbar-end' });
  const brand = h(
    'div',
    { class: 'brand' },
    h('span', { class: 'brand-mark', attrs: { 'aria-hidden': 'true' } }),
    h('span', { class: 'brand-name', i18n: 'app.title' }),
    h('span', { class: 'brand-tagline', i18n: 'app.tagline' }),
  );
  const skip = h('a', { class: 'skip-link', i18n: 'app.skip', attrs: { href: '#transport' } });
  const topbar = h('header', { class: 'topbar' }, brand, topbarStart, topbarEnd);
  const notices = h('div', { class: 'notices' });
  const stage = h('section', { class: 'stage-area', aria: 'stage.label', attrs: { role: 'region' } });
  const side = h('aside', { class: 'side', aria: 'panel.label' });
  const transport = h('section', {
    class: 'transport-area',
    id: 'transport',
    aria: 'transport.label',
    attrs: { role: 'region', tabindex: -1 },
  });
  const bottom = h('div', { class: 'bottom-panels' });
  // The explanation column runs the full height beside the stage and the dock.
  // Messages sit above the stage in the flow, so they cover nothing while they are shown.
  const left = h('div', { class: 'main-column' }, notices, stage, h('div', { class: 'dock' }, transport, bottom));
  const main = h('main', { class: 'workspace' }, left, side);
  root.replaceChildren(skip, topbar, main);
  root.classList.add('app');

  const mounted = new Set<PanelSpec>();
  const mount = (): void => {
    for (const p of store.panels) {
      if (mounted.has(p)) continue;
      mounted.add(p);
      p.element.dataset.panel = p.id;
    }
    // Re-append in order (moves existing nodes, keeps their state).
    for (const p of store.panels) (p.area === 'side' ? side : bottom).append(p.element);
    bottom.hidden = !store.panels.some((p) => p.area === 'bottom');
  };
  store.on('panel', mount);
  mount();
  return { root, topbarStart, topbarEnd, stage, side, transport, bottom, notices };
}
