import type { BrowserContext, CDPSession, Page } from 'playwright-core';

/**
 * What a page and its workers hold, read over the Chrome DevTools Protocol after a full garbage
 * collection (HeapProfiler.collectGarbage), so garbage that is merely waiting does not count:
 *   the page: JS heap used (Runtime.getHeapUsage), DOM nodes, documents and JS event listeners
 *   (Memory.getDOMCounters), and what its JS objects hold without V8's compiled code (a heap snapshot);
 *   each dedicated worker (the live worker, the scoring worker): its JS heap used, keyed by the worker's
 *   script name without its build hash ("live-worker", "scoring-worker").
 * Workers are reached through the page session's Target.setAutoAttach (flatten off, so their protocol
 * messages come wrapped on this session: playwright-core's CDPSession has no child sessions); attaching
 * never pauses them. For kiosk-soak (bench and browser test); read only, nothing on the page changes.
 */
export interface PageCounters {
  heapBytes: number;
  /**
   * The page's JS heap without V8's compiled code (bytecode, machine code and their metadata) and
   * without Blink's native objects, from a heap snapshot: what the app's own objects hold. The whole
   * heap also carries the code of every function V8 compiles and recompiles as it tiers up, which in
   * headless Chromium's slow software rendering keeps growing for tens of minutes (bounded: about as
   * many functions hold code at 14 minutes as at 5) and moves by up to 0.75 MB between two readings.
   */
  jsObjectBytes: number;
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
      const jsObjectBytes = await jsObjectsInSnapshot(cdp);
      const dom = await send<{ documents: number; nodes: number; jsEventListeners: number }>('Memory.getDOMCounters');
      return {
        heapBytes: heap.usedSize,
        jsObjectBytes,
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

/** Self sizes of a heap snapshot's nodes, less compiled code and native (Blink) objects, in bytes. */
async function jsObjectsInSnapshot(cdp: CDPSession): Promise<number> {
  const chunks: string[] = [];
  const on = (e: { chunk: string }): void => void chunks.push(e.chunk);
  cdp.on('HeapProfiler.addHeapSnapshotChunk' as never, on as never);
  try {
    await cdp.send('HeapProfiler.takeHeapSnapshot' as never, { reportProgress: false } as never);
  } finally {
    cdp.off('HeapProfiler.addHeapSnapshotChunk' as never, on as never);
  }
  return jsObjectBytesOf(JSON.parse(chunks.join('')) as HeapSnapshot);
}

export interface HeapSnapshot {
  snapshot: { meta: { node_fields: string[]; node_types: [string[], ...unknown[]] } };
  nodes: number[];
}

/** What a snapshot's objects hold: every node but V8's code and Blink's native and synthetic nodes. */
export function jsObjectBytesOf(s: HeapSnapshot): number {
  const fields = s.snapshot.meta.node_fields;
  const types = s.snapshot.meta.node_types[0];
  const T = fields.indexOf('type');
  const SIZE = fields.indexOf('self_size');
  let bytes = 0;
  for (let i = 0; i < s.nodes.length; i += fields.length) {
    const t = types[s.nodes[i + T]!];
    if (t !== 'code' && t !== 'native' && t !== 'synthetic') bytes += s.nodes[i + SIZE]!;
  }
  return bytes;
}
