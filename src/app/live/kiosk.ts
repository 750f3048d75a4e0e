/**
 * Kiosk mode (?kiosk=1): the store display. The stage fills the screen and every control is gone
 * (CSS in live.css keys on the .kiosk class); the page asks for full screen at the first touch or key
 * (browsers only grant it on a user gesture; a kiosk browser started full screen needs none), keeps the
 * screen awake while visible, and hides the pointer when it rests.
 */
export interface KioskOptions {
  /** Pointer hides after this long without moving, ms. */
  cursorMs?: number;
}

export function enterKiosk(root: HTMLElement, opts: KioskOptions = {}): () => void {
  root.classList.add('kiosk');
  document.documentElement.classList.add('kiosk-page');
  const cleanups: (() => void)[] = [];
  const on = <K extends keyof DocumentEventMap>(type: K, fn: (e: DocumentEventMap[K]) => void): void => {
    document.addEventListener(type, fn);
    cleanups.push(() => document.removeEventListener(type, fn));
  };

  const fullscreen = (): void => {
    if (document.fullscreenElement || !document.documentElement.requestFullscreen) return;
    document.documentElement.requestFullscreen({ navigationUI: 'hide' }).catch(() => undefined);
  };
  on('pointerdown', fullscreen);
  on('keydown', fullscreen);

  type WakeLock = { release(): Promise<void> };
  const nav = navigator as Navigator & { wakeLock?: { request(type: 'screen'): Promise<WakeLock> } };
  let lock: WakeLock | null = null;
  const awake = (): void => {
    if (!nav.wakeLock || document.visibilityState !== 'visible' || lock) return;
    nav.wakeLock.request('screen').then(
      (l) => {
        lock = l;
        (l as unknown as EventTarget).addEventListener?.('release', () => {
          lock = null;
        });
      },
      () => undefined,
    );
  };
  awake();
  // The browser drops the lock when the page is hidden: take it again on return.
  on('visibilitychange', awake);

  let cursorTimer: ReturnType<typeof setTimeout> | null = null;
  const rest = (): void => {
    root.classList.remove('kiosk-cursor-hidden');
    if (cursorTimer !== null) clearTimeout(cursorTimer);
    cursorTimer = setTimeout(() => root.classList.add('kiosk-cursor-hidden'), opts.cursorMs ?? 3000);
  };
  on('pointermove', rest);
  rest();

  return () => {
    for (const c of cleanups.splice(0)) c();
    if (cursorTimer !== null) clearTimeout(cursorTimer);
    void lock?.release();
    root.classList.remove('kiosk', 'kiosk-cursor-hidden');
    document.documentElement.classList.remove('kiosk-page');
  };
}
