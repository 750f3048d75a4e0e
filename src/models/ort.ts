import * as ort from 'onnxruntime-web/wasm';

/**
 * onnxruntime-web, wasm backend, one thread: these models are tiny, a second thread only made the latency
 * tail worse (docs/landscape in shared docs), and one thread needs no cross-origin isolation. In the browser
 * the bundler serves ort's .wasm from the app itself; `wasmPaths` can point elsewhere on the same origin.
 */
export interface OrtOptions {
  wasmPaths?: string;
}

export function configureOrt(opts: OrtOptions = {}): typeof ort {
  ort.env.wasm.numThreads = 1;
  ort.env.wasm.proxy = false;
  if (opts.wasmPaths) ort.env.wasm.wasmPaths = opts.wasmPaths;
  return ort;
}

export type OrtSession = ort.InferenceSession;

export async function createSession(bytes: Uint8Array, opts: OrtOptions = {}): Promise<OrtSession> {
  const o = configureOrt(opts);
  return o.InferenceSession.create(bytes, { executionProviders: ['wasm'], graphOptimizationLevel: 'all' });
}

/** One run at a time per session: onnxruntime-web sessions do not take overlapping run() calls. */
export class SerialSession {
  private tail: Promise<unknown> = Promise.resolve();
  constructor(readonly session: OrtSession) {}

  run(feeds: Record<string, ort.Tensor>): Promise<ort.InferenceSession.OnnxValueMapType> {
    const next = this.tail.then(() => this.session.run(feeds));
    this.tail = next.catch(() => undefined);
    return next;
  }
}

export function floatTensor(data: Float32Array, dims: number[]): ort.Tensor {
  return new ort.Tensor('float32', data, dims);
}
