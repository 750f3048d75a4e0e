import type { AppStore } from '../app-state.js';
import { ZOOM_STEP, type TimelineView } from './timeline-zoom.js';
import { isTextEntry } from '../dom.js';

/**
 * Zooming and panning the timeline: the wheel over it zooms around the frame under the pointer (Shift +
 * wheel, or a sideways wheel / trackpad swipe, pans); + and - zoom around the playhead and 0 shows the
 * whole recording, anywhere outside text fields. While zoomed, playback turns the page when the playhead
 * runs off the edge (the strip calls follow()).
 */
export function installTimelineZoom(store: AppStore, el: HTMLElement, view: TimelineView): void {
  el.addEventListener(
    'wheel',
    (e) => {
      if (!store.frameCount || (e.ctrlKey && e.deltaY === 0)) return;
      const rect = el.getBoundingClientRect();
      const x = e.clientX - rect.left;
      const dx = e.shiftKey ? e.deltaY || e.deltaX : e.deltaX;
      const dy = e.shiftKey ? 0 : e.deltaY;
      if (Math.abs(dx) > Math.abs(dy)) {
        e.preventDefault();
        view.pan((dx / Math.max(1, view.x1 - view.x0)) * view.window.span);
        return;
      }
      if (!dy) return;
      e.preventDefault();
      // One notch (about 100 px of delta) is one step; trackpads send many small deltas.
      const factor = ZOOM_STEP ** -Math.max(-3, Math.min(3, dy / 100));
      view.zoom(factor, view.position(x));
    },
    { passive: false },
  );

  store.addKeyHandler((e) => {
    if (e.ctrlKey || e.metaKey || e.altKey || !store.frameCount || isTextEntry(e.target)) return false;
    if (document.querySelector('dialog[open]')) return false;
    if (e.key === '+' || e.key === '=' || e.code === 'NumpadAdd') {
      view.zoom(ZOOM_STEP, store.playhead);
      return true;
    }
    if (e.key === '-' || e.key === '_' || e.code === 'NumpadSubtract') {
      view.zoom(1 / ZOOM_STEP, store.playhead);
      return true;
    }
    if (e.key === '0' && e.code !== 'Numpad0') {
      view.reset();
      return true;
    }
    return false;
  });
}
