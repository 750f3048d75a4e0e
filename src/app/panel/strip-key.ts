import { h } from '../dom.js';
import { ratioCss } from './colour.js';

/** The legend under the timeline: what the colours of the flag lanes and the heat map mean. */
export class StripKey {
  readonly element: HTMLElement;
  constructor() {
    const item = (
      colour: string,
      key:
        | 'method.proposed'
        | 'method.baseline'
        | 'method.both'
        | 'method.guess'
        | 'panel.legend.low'
        | 'panel.legend.over',
    ): HTMLElement =>
      h('span', {}, h('span', { class: 'swatch', attrs: { style: `background:${colour}` } }), h('span', { i18n: key }));
    this.element = h(
      'div',
      { class: 'strip-key', attrs: { 'aria-hidden': 'true' } },
      item('var(--proposed)', 'method.proposed'),
      item('var(--baseline)', 'method.baseline'),
      item('var(--both)', 'method.both'),
      item('var(--guess)', 'method.guess'),
      item(ratioCss(0.4), 'panel.legend.low'),
      item(ratioCss(1.3), 'panel.legend.over'),
    );
  }
}
