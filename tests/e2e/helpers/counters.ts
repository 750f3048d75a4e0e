import type { BrowserContext, CDPSession, Page } from 'playwright-core';

/**
 * What a page and its workers hold, read over the Chrome DevTools Protocol after a full garbage
 * collection (HeapProfiler.collectGarbage), so garbage that is merely waiting does not count:
 *   the page: JS heap used (Runtime.getHeapUsage), DOM nodes, documents and JS event listeners
 *   (Memory.getDOMCounters);
 *   each dedicated worker (the live worker, the scoring worker): its JS heap used, keyed by the worker's
 *   script name without its build hash ("live-worker", "scoring-worker").
 * Workers are reached through the page session's Target.setAutoAttach (flatten off, so their protocol
 * messages come wrapped on this session: playwright-core's CDPSession has no child sessions); attaching
 * never pauses them. For kiosk-soak (bench and browser test); read only, nothing on the page changes.
 */
export interface PageCounters {
  heapBytes: number;
  nodes: number;
  documents: number;
  listeners: number;
  workers: Record<string, number>;
}

export interface Counters {
  read(): Promise<PageCounters>;
  close(): Promise<void>;
}

interface Child {
  name: string;
  sessionId: string;
  nextId: number;
  pending: Map<number, { resolve: (v: unknown) => void; reject: (e: Error) => void }>;
  gone: boolean;
}

/** "http://127.0.0.1:4173/assets/live-worker-DbN0G4Zv.js" -> "live-worker"; a blob: or odd URL as is. */
export function workerName(url: string): string {
  const file = url.split(/[/?#]/).filter(Boolean).pop() ?? url;
  return file.replace(/(-[A-Za-z0-9_-]{8})?\.(js|ts|mjs)$/, '');
}

export async function attachCounters(context: BrowserContext, page: Page): Promise<Counters> {
  const cdp: CDPSession = await context.newCDPSession(page);
  const children = new Map<string, Child>();
  type Attached = { sessionId: string; targetInfo: { type: string; url: string } };
  type Received = { sessionId: string; message: string };
  cdp.on(
    'Target.attachedToTarget' as never,
    ((e: Attached) => {
      if (e.targetInfo.type !== 'worker') return;
      children.set(e.sessionId, {
        name: workerName(e.targetInfo.url),
        sessionId: e.sessionId,
        nextId: 1,
        pending: new Map(),
        gone: false,
      });
    }) as never,
  );
  cdp.on(
    'Target.detachedFromTarget' as never,
    ((e: { sessionId: string }) => {
      const c = children.get(e.sessionId);
      if (!c) return;
      c.gone = true;
      for (const p of c.pending.values()) p.reject(new Error(`worker ${c.name} went away`));
      children.delete(e.sessionId);
    }) as never,
  );
  cdp.on(
    'Target.receivedMessageFromTarget' as never,
    ((e: Received) => {
      const c = children.get(e.sessionId);
      if (!c) return;
      const m = JSON.parse(e.message) as { id?: number; result?: unknown; error?: { message: string } };
      if (m.id === undefined) return;
      const p = c.pending.get(m.id);
      if (!p) return;
      c.pending.delete(m.id);
      if (m.error) p.reject(new Error(m.error.message));
      else p.resolve(m.result);
    }) as never,
  );
  await cdp.send(
    'Target.setAutoAttach' as never,
    { autoAttach: true, waitForDebuggerOnStart: false, flatten: false } as never,
  );

  const inWorker = async <T>(c: Child, method: string, params: object = {}): Promise<T> => {
    const id = c.nextId++;
    const answer = new Promise<unknown>((resolve, reject) => c.pending.set(id, { resolve, reject }));
    await cdp.send(
      'Target.sendMessageToTarget' as never,
      { sessionId: c.sessionId, message: JSON.stringify({ id, method, params }) } as never,
    );
    return (await answer) as T;
  };
  const send = <T>(method: string, params: object = {}): Promise<T> =>
    cdp.send(method as never, params as never) as Promise<T>;

  return {
    async read() {
      const workers: Record<string, number> = {};
      for (const c of [...children.values()]) {
        try {
          await inWorker(c, 'HeapProfiler.collectGarbage');
          const h = await inWorker<{ usedSize: number }>(c, 'Runtime.getHeapUsage');
          // Two workers of one script (a restart in between): the figures add up.
          workers[c.name] = (workers[c.name] ?? 0) + h.usedSize;
        } catch {
          // The worker ended while it was asked (a restart): it holds nothing now.
        }
      }
      await send('HeapProfiler.collectGarbage');
      const heap = await send<{ usedSize: number }>('Runtime.getHeapUsage');
      const dom = await send<{ documents: number; nodes: number; jsEventListeners: number }>('Memory.getDOMCounters');
      return {
        heapBytes: heap.usedSize,
        nodes: dom.nodes,
        documents: dom.documents,
        listeners: dom.jsEventListeners,
        workers,
      };
    },
    async close() {
      await cdp.detach().catch(() => undefined);
    },
  };
}
