import { h } from '../dom.js';
import { t } from '../i18n/i18n.js';
import type { LiveMode } from './live-mode.js';
import type { LivePhase } from './live-phase.js';
import type { LiveStringKey } from './live-strings.js';

/**
 * What the live view shows over the stage: a small stats chip (camera fps, pose fps, camera-to-avatar
 * latency) and, when the camera is not delivering, one clear sentence saying why and what happens next,
 * with a "try again" button where a person can help (permission). In kiosk mode the stats hide unless
 * asked for (?stats=1); the state sentence stays, calm and large, over the idle avatar.
 */
const PROBLEM: Partial<Record<LivePhase, LiveStringKey>> = {
  starting: 'live.state.starting',
  loading: 'live.state.loading',
  denied: 'live.state.denied',
  'no-camera': 'live.state.no-camera',
  busy: 'live.state.busy',
  lost: 'live.state.lost',
  hidden: 'live.state.hidden',
  unsupported: 'live.state.unsupported',
  'pose-error': 'live.state.poseError',
  'models-error': 'live.state.modelsError',
};

export class LiveOverlay {
  readonly element: HTMLElement;
  private readonly stats: HTMLElement;
  private readonly statsMain: HTMLElement;
  private readonly statsDetail: HTMLElement;
  private readonly statsHops: HTMLElement;
  private readonly banner: HTMLElement;
  private readonly bannerText: HTMLElement;
  private readonly retry: HTMLButtonElement;
  private last = '';

  constructor(
    private readonly live: LiveMode,
    showStats: boolean,
  ) {
    this.statsMain = h('span', { class: 'live-stats-main num' });
    this.statsDetail = h('span', { class: 'live-stats-detail num' });
    this.statsHops = h('span', { class: 'live-stats-detail num', attrs: { 'data-testid': 'live-stats-hops' } });
    this.stats = h(
      'div',
      { class: 'live-stats', attrs: { 'data-testid': 'live-stats', hidden: !showStats } },
      this.statsMain,
      this.statsDetail,
      this.statsHops,
    );
    this.bannerText = h('p', { class: 'live-banner-text', attrs: { 'data-testid': 'live-banner-text' } });
    this.retry = h('button', { class: 'btn', attrs: { type: 'button', 'data-testid': 'live-retry' } });
    this.retry.addEventListener('click', () => live.camera.retry());
    this.banner = h(
      'div',
      {
        class: 'live-banner',
        attrs: { role: 'status', 'aria-live': 'polite', hidden: true, 'data-testid': 'live-banner' },
      },
      this.bannerText,
      this.retry,
    );
    this.element = h('div', { class: 'live-overlay', attrs: { hidden: true } }, this.stats, this.banner);
  }

  render(): void {
    const live = this.live;
    this.element.hidden = !live.active;
    if (!live.active) return;
    const s = live.stats;
    const ms = (v: number): string => (Number.isFinite(v) ? String(Math.round(v)) : '–');
    const main = t('live.stats', {
      camera: s.cameraFps.toFixed(0),
      pose: s.poseFps.toFixed(0),
      latency: ms(s.latencyMs),
    });
    const detail = t('live.statsDetail', {
      detect: ms(s.detectMs),
      step: Number.isFinite(s.stepMs) ? s.stepMs.toFixed(1) : '–',
      buffer: ms(s.bufferMs),
      dropped: s.dropped,
    });
    const hops = t('live.statsHops', {
      capture: ms(s.hops.capture),
      estimate: ms(s.hops.estimate),
      resample: ms(s.hops.resample),
      lookahead: ms(s.hops.lookahead),
      pipeline: ms(s.hops.pipeline),
      playout: ms(s.hops.playout),
      draw: ms(s.hops.draw),
    });
    const key = PROBLEM[live.phase];
    const text = key ? t(key, { message: live.phaseDetail }) : '';
    const sig = `${main}|${detail}|${hops}|${text}|${live.phase}`;
    if (sig === this.last) return;
    this.last = sig;
    this.statsMain.textContent = main;
    this.statsDetail.textContent = detail;
    this.statsHops.textContent = hops;
    this.banner.hidden = !key;
    this.banner.dataset.phase = live.phase;
    this.bannerText.textContent = text;
    this.retry.textContent = t('live.retry');
    this.retry.hidden = live.phase !== 'denied' && live.phase !== 'no-camera' && live.phase !== 'busy';
  }

  /** Forces the next render to redraw (language change). */
  invalidate(): void {
    this.last = '';
  }
}
