import type { AppStore } from '../app-state.js';

/**
 * Playback keys that work anywhere on the page except where the focused control needs the key itself
 * (text fields, selects, sliders, radio groups; Space on a button presses the button):
 * Space play/pause, Left/Right one frame (Shift: ten), Home/End.
 * Feature modules add their own keys with store.addKeyHandler; theirs run first.
 */
export function installKeys(store: AppStore): void {
  store.addKeyHandler((e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return false;
    const el = e.target as HTMLElement | null;
    const tag = el?.tagName;
    const type = (el as HTMLInputElement | null)?.type;
    const editing =
      tag === 'TEXTAREA' ||
      tag === 'SELECT' ||
      el?.isContentEditable ||
      (tag === 'INPUT' && type !== 'checkbox' && type !== 'button');
    if (editing) return false;
    const role = el?.getAttribute('role');
    if (e.key === ' ') {
      if (tag === 'BUTTON' || tag === 'SUMMARY' || tag === 'INPUT') return false;
      store.toggle();
      return true;
    }
    if (role === 'slider' || role === 'radio') return false;
    if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
      store.step((e.key === 'ArrowLeft' ? -1 : 1) * (e.shiftKey ? 10 : 1));
      return true;
    }
    if (e.key === 'Home' || e.key === 'End') {
      store.pause();
      store.seek(e.key === 'Home' ? 0 : store.frameCount - 1);
      return true;
    }
    return false;
  });
  window.addEventListener('keydown', (e) => {
    if (e.defaultPrevented) return;
    if (store.handleKey(e)) e.preventDefault();
  });
}
