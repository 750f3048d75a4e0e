// Messages between a ReliabilityPool (src/models/reliability-pool.ts) and the workers it scores on
// (src/models/reliability-service.ts): the model's bytes once, then windows in and scores out.

/** How to build the autoencoder from its ONNX bytes: what loadModels read off the model card. */
export interface ReliabilitySpec {
  window: number;
  maxBatch: number;
  inputName: string;
  outputName: string;
  proximityName?: string;
  channels?: number;
}

export type ToScorer =
  | { type: 'init'; bytes: Uint8Array; spec: ReliabilitySpec; wasmPaths?: string }
  | { type: 'score'; id: number; windows: Float32Array; batch: number; measured?: Uint8Array };

/** A ModelOutputError crosses as its parts, so the pool throws the same error the model would. */
export interface ScorerFailure {
  message: string;
  modelOutput?: { detail: string; output: string; window: number };
}

export type FromScorer =
  | { type: 'ready' }
  | { type: 'init-failed'; failure: ScorerFailure }
  | { type: 'scores'; id: number; scores: Float32Array }
  | { type: 'failed'; id: number; failure: ScorerFailure };

/**
 * One worker as the pool sees it: a Node worker thread or a browser Worker behind the same four calls
 * (adapters: src/models/node/thread-scorers.ts, src/app/worker/worker-scorers.ts).
 */
export interface ScorerPort {
  post(message: ToScorer, transfer?: ArrayBuffer[]): void;
  /** Every message from the worker; `lost` when it died (an uncaught error, the thread ended). */
  listen(onMessage: (m: FromScorer) => void, lost: (reason: string) => void): void;
  /** Whether requests are pending (a Node thread keeps the process alive only while it has work). */
  busy?(busy: boolean): void;
  close(): void;
}
