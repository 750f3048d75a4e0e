/// <reference lib="webworker" />
/**
 * The offline service worker: a store display's second start comes from the browser's cache, and it
 * starts with the network gone. Built by the `decorum-offline` plugin in vite.config.ts, which inlines
 * the precache list (every file of the build, as served) and a version (a hash of their contents), and
 * writes it to dist/sw.js. Registered by register.ts in production builds only.
 *
 * - install: every listed file into the cache `decorum-precache-<version>`, revalidated against the
 *   server (never a stale HTTP-cache copy); only when all are in does this version activate.
 * - activate: caches of other versions are deleted; this version takes over at the next start.
 * - fetch: a listed file (hashed bundles, wasm, models, pose model, fonts, samples) cache first; a page
 *   navigation network first, falling back to the cached index.html (the one that matches the cached
 *   assets; at once where the browser knows it is offline); anything else goes to the network untouched.
 *   A page from the network that is not the cached build (a new build, its worker still installing)
 *   takes the unhashed files (models, samples) from the network too, so it never mixes two builds.
 *
 * A plain script (no import/export): service workers are registered as classic scripts.
 */
declare const __DECORUM_PRECACHE__: { version: string; files: string[] };

{
  const sw = self as unknown as ServiceWorkerGlobalScope;
  const manifest = __DECORUM_PRECACHE__;
  const PREFIX = 'decorum-precache-';
  const CACHE = PREFIX + manifest.version;
  const scope = new URL('./', sw.location.href);
  const listed = manifest.files.map((f) => new URL(f, scope).href);
  const isListed = new Set(listed);
  const INDEX = new URL('index.html', scope).href;
  /** A navigation waits this long for the network before the cached page answers (a dead link hangs). */
  const NAVIGATION_TIMEOUT_MS = 4000;
  /** Files fetched at once while precaching. */
  const PARALLEL = 4;

  sw.addEventListener('install', (event) => {
    event.waitUntil(
      (async () => {
        const cache = await caches.open(CACHE);
        // An install cut short (the page closed) keeps what it had: the next try fetches only the rest.
        const have = new Set((await cache.keys()).map((r) => r.url));
        const todo = listed.filter((u) => !have.has(u));
        let next = 0;
        const one = async (): Promise<void> => {
          while (next < todo.length) {
            const url = todo[next++]!;
            const res = await fetch(url, { cache: 'no-cache', priority: 'low' } as RequestInit);
            if (!res.ok) throw new Error(`precache ${url}: HTTP ${res.status}`);
            await cache.put(url, res);
          }
        };
        await Promise.all(Array.from({ length: PARALLEL }, one));
        // A kiosk tab never closes: the new version takes over without waiting for that.
        await sw.skipWaiting();
      })(),
    );
  });

  sw.addEventListener('activate', (event) => {
    event.waitUntil(
      (async () => {
        for (const name of await caches.keys()) {
          if (name.startsWith(PREFIX) && name !== CACHE) await caches.delete(name);
        }
      })(),
    );
  });

  sw.addEventListener('message', (event) => {
    const data = event.data as { type?: unknown } | null;
    if (data?.type === 'decorum-offline-version')
      event.ports[0]?.postMessage({ version: manifest.version, files: listed.length });
  });

  /** Vite's hashed output (assets/name-<hash>.ext): a name never names other bytes. */
  const HASHED = /^assets\/[^/]+-[\w-]{8}\.\w+$/;
  const hashed = new Set(listed.filter((u) => HASHED.test(u.slice(scope.href.length))));
  /**
   * False while the page came from the network and is not the cached build (a new build deployed, its
   * service worker not yet installed): its unhashed files (models/, samples/, vendor/) must then be the
   * server's too, not the cached build's, so they go network first until a cached page starts again.
   */
  let pageIsCached = true;
  const isIndex = (url: URL): boolean => url.pathname === scope.pathname || url.origin + url.pathname === INDEX;

  const fromCache = async (url: string): Promise<Response | undefined> => (await caches.open(CACHE)).match(url);

  const cachedPage = async (request: Request): Promise<Response | undefined> => {
    const url = new URL(request.url);
    const own = url.origin + url.pathname;
    return (isListed.has(own) && !own.endsWith('/') ? await fromCache(own) : undefined) ?? (await fromCache(INDEX));
  };

  const navigate = async (request: Request): Promise<Response> => {
    // Known to be offline: the cached page at once, no request that can only fail.
    if (sw.navigator.onLine === false) {
      const hit = await cachedPage(request);
      if (hit) {
        pageIsCached = true;
        return hit;
      }
    }
    const abort = new AbortController();
    const timer = setTimeout(() => abort.abort(), NAVIGATION_TIMEOUT_MS);
    try {
      const res = await fetch(request, { signal: abort.signal });
      // A server that answers but fails (5xx) is no better than none.
      if (res.status >= 500) {
        const hit = await cachedPage(request);
        if (hit) {
          pageIsCached = true;
          return hit;
        }
      }
      const cached = isIndex(new URL(request.url)) ? await fromCache(INDEX) : undefined;
      if (cached) pageIsCached = res.ok && (await res.clone().text()) === (await cached.text());
      return res;
    } catch (e) {
      const hit = await cachedPage(request);
      if (hit) {
        pageIsCached = true;
        return hit;
      }
      throw e;
    } finally {
      clearTimeout(timer);
    }
  };

  const cacheFirst = async (request: Request, key: string): Promise<Response> =>
    (await fromCache(key)) ?? fetch(request);
  const networkFirst = async (request: Request, key: string): Promise<Response> => {
    try {
      return await fetch(request);
    } catch (e) {
      const hit = await fromCache(key);
      if (hit) return hit;
      throw e;
    }
  };

  sw.addEventListener('fetch', (event) => {
    const request = event.request;
    if (request.method !== 'GET') return;
    const url = new URL(request.url);
    if (url.origin !== scope.origin || !url.pathname.startsWith(scope.pathname)) return;
    if (request.mode === 'navigate') {
      event.respondWith(navigate(request));
      return;
    }
    const key = url.origin + url.pathname;
    if (!isListed.has(key) || request.headers.has('range')) return;
    event.respondWith(pageIsCached || hashed.has(key) ? cacheFirst(request, key) : networkFirst(request, key));
  });
}
