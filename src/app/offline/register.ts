/**
 * Registers the offline service worker (sw.ts, built to dist/sw.js) in production builds, so that a
 * store display's second start comes from the browser's cache and works with the network gone.
 *
 * - Never in dev (`npm start`): there is no sw.js and Vite serves modules that change.
 * - After the page's load event and once the app is up (settled()), and its downloads at low priority:
 *   the first start's own fetches and work (scripts, models, the sample, the pose model) go first.
 * - Nothing it does can break the page: a browser without service workers, an insecure origin, a failed
 *   registration or install only leave the app online-only, and say so at info level.
 * - `window.decorumOffline.ready` resolves once this build's files are all in the cache (its worker is
 *   active), with the precache version; `document.documentElement.dataset.offline` is 'ready' then.
 *   It resolves null where there is no offline start (dev, unsupported, failed, or cleared).
 * - `?offline=clear` in the address unregisters the worker and deletes its caches (and registers none).
 */
export interface OfflineInfo {
  version: string;
  files: number;
}

declare global {
  interface Window {
    decorumOffline?: { ready: Promise<OfflineInfo | null> };
  }
}

const CACHE_PREFIX = 'decorum-precache-';

export function registerOffline(): void {
  const ready = start().catch((e: unknown) => {
    console.info(`[offline] no offline start: ${e instanceof Error ? e.message : String(e)}`);
    return null;
  });
  window.decorumOffline = { ready };
  void ready.then((info) => {
    document.documentElement.dataset.offline = info ? 'ready' : 'off';
  });
}

async function start(): Promise<OfflineInfo | null> {
  if (!import.meta.env.PROD) return null;
  if (!('serviceWorker' in navigator) || !window.isSecureContext) return null;
  const container = navigator.serviceWorker;
  const base = document.baseURI;
  if (new URLSearchParams(location.search).get('offline') === 'clear') {
    await clear(container);
    return null;
  }
  await loaded();
  await settled();
  const reg = await container.register(new URL('sw.js', base).href, {
    scope: new URL('./', base).href,
    updateViaCache: 'none',
  });
  // A new build deployed since: found now (not only at the browser's next check), cached in the
  // background. Offline there is nothing to ask, and asking would only fail.
  if (navigator.onLine) await reg.update().catch(() => undefined);
  const worker = await activated(reg);
  return version(worker);
}

/**
 * The first start's own work first: precaching (some 67 MB) waits until the app is up (the sample
 * scored, or in the live view the camera running with its pose model), or at most SETTLE_MS.
 */
const SETTLE_MS = 30_000;
function settled(): Promise<void> {
  const root = document.getElementById('app');
  const up = (): boolean => {
    if (!root) return true;
    const live = root.dataset.live;
    return live === 'running' || ((live === undefined || live === 'off') && root.dataset.scoringDone === 'true');
  };
  if (up()) return Promise.resolve();
  return new Promise((resolve) => {
    const done = (): void => {
      observer.disconnect();
      clearTimeout(timer);
      resolve();
    };
    const observer = new MutationObserver(() => {
      if (up()) done();
    });
    observer.observe(root!, { attributes: true, attributeFilter: ['data-scoring-done', 'data-live'] });
    const timer = setTimeout(done, SETTLE_MS);
  });
}

function loaded(): Promise<void> {
  if (document.readyState === 'complete') return Promise.resolve();
  return new Promise((resolve) => window.addEventListener('load', () => resolve(), { once: true }));
}

/** The registration's newest worker once it is active (its install, the precache, succeeded). */
function activated(reg: ServiceWorkerRegistration): Promise<ServiceWorker> {
  return new Promise((resolve, reject) => {
    const check = (): void => {
      const w = reg.installing ?? reg.waiting ?? reg.active;
      if (!w) return reject(new Error('no service worker'));
      if (w.state === 'activated') return resolve(w);
      if (w.state === 'redundant') {
        // Its install failed (a file would not download); an older active version still serves.
        if (reg.active && reg.active !== w && reg.active.state === 'activated') return resolve(reg.active);
        return reject(new Error('the service worker could not precache the app'));
      }
      w.addEventListener('statechange', check, { once: true });
    };
    check();
    reg.addEventListener('updatefound', check);
  });
}

function version(worker: ServiceWorker): Promise<OfflineInfo> {
  return new Promise((resolve, reject) => {
    const channel = new MessageChannel();
    const timer = setTimeout(() => reject(new Error('the service worker did not answer')), 10_000);
    channel.port1.onmessage = (e: MessageEvent<OfflineInfo>) => {
      clearTimeout(timer);
      resolve(e.data);
    };
    worker.postMessage({ type: 'decorum-offline-version' }, [channel.port2]);
  });
}

async function clear(container: ServiceWorkerContainer): Promise<void> {
  for (const reg of await container.getRegistrations()) await reg.unregister();
  for (const name of await caches.keys()) if (name.startsWith(CACHE_PREFIX)) await caches.delete(name);
  console.info('[offline] service worker and its cache cleared');
}
