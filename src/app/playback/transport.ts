import type { AppStore } from '../app-state.js';
import { h } from '../dom.js';
import { fmtTime, t } from '../i18n/i18n.js';
import { icon, setIcon, type IconName } from './icons.js';

/**
 * Play/pause, frame step, start/end, speed and the time readout. The scrubbable timeline is the strip
 * below it (TimelineStrip). Keyboard: every button is a real button; Space and the arrow keys work
 * anywhere outside text fields (see keys.ts).
 */
export const SPEEDS = [0.25, 0.5, 1, 1.5, 2] as const;

export class Transport {
  readonly element: HTMLElement;
  private readonly playBtn: HTMLButtonElement;
  private readonly playIcon: SVGSVGElement;
  private readonly time: HTMLElement;
  private readonly now = h('span', { class: 'time-now' });
  private readonly total = h('span', { class: 'time-total' });
  private readonly frameNo = h('span', { class: 'time-frame' });
  private readonly status: HTMLElement;
  private readonly speed: HTMLSelectElement;

  constructor(private readonly store: AppStore) {
    const btn = (
      name: IconName,
      label: 'transport.start' | 'transport.prev' | 'transport.next' | 'transport.end',
      fn: () => void,
    ): HTMLButtonElement => {
      const b = h(
        'button',
        { class: 'btn btn-icon', aria: label, title: label, attrs: { type: 'button', 'data-action': name } },
        icon(name),
      );
      b.addEventListener('click', fn);
      return b;
    };
    this.playIcon = icon('play', 26);
    this.playBtn = h(
      'button',
      { class: 'btn btn-play', aria: 'transport.play', attrs: { type: 'button', 'data-action': 'play' } },
      this.playIcon,
    );
    this.playBtn.addEventListener('click', () => store.toggle());
    this.time = h(
      'div',
      { class: 'time num', attrs: { 'data-testid': 'time' } },
      this.now,
      h('span', { class: 'time-sep', text: ' / ' }),
      this.total,
      this.frameNo,
    );
    this.status = h('div', { class: 'transport-status', attrs: { role: 'status' } });
    this.speed = h(
      'select',
      { class: 'select', aria: 'transport.speed', attrs: { id: 'speed' } },
      ...SPEEDS.map((s) => h('option', { attrs: { value: s, selected: s === 1 }, text: `${s}×` })),
    );
    this.speed.addEventListener('change', () => store.setSpeed(Number(this.speed.value)));

    this.element = h(
      'div',
      {
        class: 'transport',
        attrs: { role: 'group', 'data-i18n-aria-label': 'transport.label', 'aria-label': t('transport.label') },
      },
      h(
        'div',
        { class: 'transport-buttons' },
        btn('start', 'transport.start', () => {
          store.pause();
          store.seek(0);
        }),
        btn('prev', 'transport.prev', () => store.step(-1)),
        this.playBtn,
        btn('next', 'transport.next', () => store.step(1)),
        btn('end', 'transport.end', () => {
          store.pause();
          store.seek(store.frameCount - 1);
        }),
      ),
      this.time,
      this.status,
      h('label', { class: 'speed' }, h('span', { i18n: 'transport.speed' }), this.speed),
      keysHelp(),
    );
    store.on('play', () => this.showPlay());
    store.on('frame', () => this.showTime());
    store.on('recording', () => this.showTime());
    store.on('speed', (s) => {
      this.speed.value = String(s);
    });
    store.on('locale', () => {
      this.showPlay();
      this.showTime();
    });
    this.showPlay();
    this.showTime();
  }

  /** Shown while the playhead waits for the worker (it never plays unscored frames). */
  setBuffering(on: boolean): void {
    const text = on ? t('transport.buffering') : '';
    if (this.status.textContent !== text) this.status.textContent = text;
  }

  private showPlay(): void {
    const playing = this.store.playing;
    setIcon(this.playIcon, playing ? 'pause' : 'play');
    const key = playing ? 'transport.pause' : 'transport.play';
    this.playBtn.setAttribute('data-i18n-aria-label', key);
    this.playBtn.setAttribute('aria-label', t(key));
    this.playBtn.dataset.playing = String(playing);
  }

  private showTime(): void {
    const n = this.store.frameCount;
    const fps = this.store.fps;
    const f = this.store.frame;
    this.now.textContent = fmtTime(f / fps);
    this.total.textContent = fmtTime(Math.max(0, n - 1) / fps);
    this.frameNo.textContent = `#${f}`;
  }
}

/** A small disclosure listing the playback keys (native <details>: keyboard and screen reader friendly). */
function keysHelp(): HTMLElement {
  const row = (
    keys: string[],
    what: 'keys.play' | 'keys.step' | 'keys.step10' | 'keys.ends' | 'keys.second' | 'keys.zoom' | 'keys.zoomReset',
  ): HTMLElement =>
    h('div', { class: 'keys-row' }, h('dt', {}, ...keys.map((k) => h('kbd', { text: k }))), h('dd', { i18n: what }));
  return h(
    'details',
    { class: 'keys-help' },
    h('summary', { class: 'btn btn-icon btn-quiet', aria: 'keys.title', title: 'keys.title', text: '⌨' }),
    h(
      'div',
      { class: 'keys-pop' },
      h('h3', { class: 'sub-head', i18n: 'keys.title' }),
      h(
        'dl',
        {},
        row(['Space'], 'keys.play'),
        row(['←', '→'], 'keys.step'),
        row(['Shift', '←', '→'], 'keys.step10'),
        row(['Home', 'End'], 'keys.ends'),
        row(['PgUp', 'PgDn'], 'keys.second'),
        row(['+', '−'], 'keys.zoom'),
        row(['0'], 'keys.zoomReset'),
      ),
    ),
  );
}
