import type { ReliabilityModel } from './model-types.js';
import type { OrtOptions } from './ort.js';
import type { FromScorer, ReliabilitySpec, ToScorer } from './reliability-protocol.js';
import { failureOf } from './reliability-pool.js';

/** The worker's side of a message channel (a worker thread's parentPort, a Worker's global scope). */
export interface ScorerEndpoint {
  post(message: FromScorer, transfer?: ArrayBuffer[]): void;
  listen(onMessage: (m: ToScorer) => void): void;
}

/**
 * A pool worker's whole job: build the model from the first message, then answer every 'score' with the
 * model's scores, in the order asked (the session takes one run at a time anyway). `build` is
 * createReliabilityModel (src/models/load.ts), passed in so this file needs no onnxruntime.
 */
export function serveReliability(
  endpoint: ScorerEndpoint,
  build: (bytes: Uint8Array, spec: ReliabilitySpec, opts: OrtOptions) => Promise<ReliabilityModel>,
): void {
  let model: Promise<ReliabilityModel> | null = null;
  endpoint.listen((m) => {
    if (m.type === 'init') {
      model = build(m.bytes, m.spec, m.wasmPaths ? { wasmPaths: m.wasmPaths } : {});
      model.then(
        () => endpoint.post({ type: 'ready' }),
        (e: unknown) => endpoint.post({ type: 'init-failed', failure: failureOf(e) }),
      );
      return;
    }
    const ready = model;
    if (!ready) {
      endpoint.post({ type: 'failed', id: m.id, failure: { message: 'scored before the model was sent' } });
      return;
    }
    ready
      .then((r) => r.score(m.windows, m.batch, m.measured))
      .then(
        (scores) => endpoint.post({ type: 'scores', id: m.id, scores }, [scores.buffer as ArrayBuffer]),
        (e: unknown) => endpoint.post({ type: 'failed', id: m.id, failure: failureOf(e) }),
      );
  });
}
