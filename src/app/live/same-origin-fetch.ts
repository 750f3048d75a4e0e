/**
 * Side-effect module, imported first by the live worker: from then on fetch and XMLHttpRequest in this
 * worker refuse any URL that is not on the app's own origin (blob: and data: are local). MediaPipe Tasks
 * carries a usage logger that posts to a Google endpoint every minute; a store display must send
 * nothing anywhere, so the request fails here, before it leaves the machine. Refusals are counted.
 */
/** Requests refused so far (the first 100 URLs kept, for a message). */
export const blocked = { count: 0, urls: [] as string[] };

const here = (): string => (globalThis as { location?: { href: string } }).location?.href ?? 'http://localhost/';

/** True when `url` may be fetched: same origin as this script, or a local blob:/data: URL. */
export function isLocalUrl(url: string, base = here()): boolean {
  let u: URL;
  try {
    u = new URL(url, base);
  } catch {
    return false;
  }
  if (u.protocol === 'blob:' || u.protocol === 'data:') return true;
  return u.origin === new URL(base).origin;
}

function note(url: string): void {
  blocked.count++;
  if (blocked.urls.length < 100) blocked.urls.push(url);
}

function urlOf(input: RequestInfo | URL): string {
  if (typeof input === 'string') return input;
  if (input instanceof URL) return input.href;
  return input.url;
}

const g = globalThis as { fetch?: typeof fetch; XMLHttpRequest?: typeof XMLHttpRequest; __decorumSameOrigin?: boolean };
if (!g.__decorumSameOrigin) {
  g.__decorumSameOrigin = true;
  const original = g.fetch?.bind(globalThis);
  if (original) {
    g.fetch = (input: RequestInfo | URL, init?: RequestInit): Promise<Response> => {
      const url = urlOf(input);
      if (!isLocalUrl(url)) {
        note(url);
        return Promise.reject(new TypeError(`blocked: ${new URL(url, here()).origin} is not this app's origin`));
      }
      return original(input, init);
    };
  }
  const xhr = g.XMLHttpRequest?.prototype;
  if (xhr) {
    const open = xhr.open as (this: XMLHttpRequest, method: string, url: string | URL, ...rest: unknown[]) => void;
    xhr.open = function (this: XMLHttpRequest, method: string, url: string | URL, ...rest: unknown[]) {
      const s = typeof url === 'string' ? url : url.href;
      if (!isLocalUrl(s)) {
        note(s);
        throw new TypeError(`blocked: ${s} is not on this app's origin`);
      }
      return open.call(this, method, url, ...rest);
    } as typeof xhr.open;
  }
}
