import type { ReliabilityModel } from './model-types.js';
import { ModelOutputError } from './output-check.js';
import type { FromScorer, ReliabilitySpec, ScorerFailure, ScorerPort } from './reliability-protocol.js';

/**
 * The autoencoder on several workers at once: each holds its own onnxruntime session of the same model,
 * and each score() call goes whole to the worker with the fewest calls pending. A call's scores are the
 * worker's model's, so they are the bits the model gives in one thread (same kernels, same batch); only
 * the calls overlap. Batch scoring (scoreRecording) keeps `parallelism` calls in flight to use them.
 */
export class ReliabilityPool implements ReliabilityModel {
  readonly parallelism: number;
  private readonly pending: Map<number, { resolve: (s: Float32Array) => void; reject: (e: Error) => void }>[];
  private readonly dead: (string | null)[];
  private nextId = 1;

  private constructor(
    private readonly ports: ScorerPort[],
    readonly window: number,
  ) {
    this.parallelism = ports.length;
    this.pending = ports.map(() => new Map());
    this.dead = ports.map(() => null);
  }

  /**
   * Starts `ports` on the model (its ONNX bytes and spec) and resolves once every one is ready. Any that
   * fails to start fails the whole pool (and closes every port): the caller then scores in its own thread.
   */
  static async start(
    ports: ScorerPort[],
    bytes: Uint8Array,
    spec: ReliabilitySpec,
    wasmPaths?: string,
  ): Promise<ReliabilityPool> {
    if (!ports.length) throw new RangeError('a pool needs at least one worker');
    const pool = new ReliabilityPool(ports, spec.window);
    const ready = ports.map(
      (port, k) =>
        new Promise<void>((resolve, reject) => {
          port.listen(
            (m) => {
              if (m.type === 'ready') {
                port.busy?.(false);
                resolve();
              } else if (m.type === 'init-failed') reject(errorOf(m.failure));
              else pool.onMessage(k, m);
            },
            (reason) => {
              reject(new Error(reason));
              pool.lost(k, reason);
            },
          );
          port.busy?.(true);
          // Each worker gets its own copy, transferred (not cloned a second time).
          const copy = bytes.slice();
          port.post({ type: 'init', bytes: copy, spec, wasmPaths }, [copy.buffer]);
        }),
    );
    try {
      await Promise.all(ready);
    } catch (e) {
      pool.close();
      throw e;
    }
    return pool;
  }

  async score(windows: Float32Array, batch: number, measured?: Uint8Array): Promise<Float32Array> {
    const k = this.leastBusy();
    if (k < 0) throw new Error(`reliability workers lost: ${this.dead.find((d) => d) ?? 'closed'}`);
    const id = this.nextId++;
    const pending = this.pending[k]!;
    const scores = new Promise<Float32Array>((resolve, reject) => pending.set(id, { resolve, reject }));
    if (pending.size === 1) this.ports[k]!.busy?.(true);
    // Copied by postMessage's structured clone: the caller may reuse its buffers at once.
    this.ports[k]!.post({ type: 'score', id, windows, batch, measured });
    return scores;
  }

  /** Ends every worker; calls still pending fail. */
  close(): void {
    this.ports.forEach((port, k) => {
      this.lost(k, 'the pool was closed');
      port.close();
    });
  }

  private leastBusy(): number {
    let best = -1;
    for (let k = 0; k < this.ports.length; k++) {
      if (this.dead[k]) continue;
      if (best < 0 || this.pending[k]!.size < this.pending[best]!.size) best = k;
    }
    return best;
  }

  private onMessage(k: number, m: FromScorer): void {
    if (m.type !== 'scores' && m.type !== 'failed') return;
    const pending = this.pending[k]!;
    const call = pending.get(m.id);
    if (!call) return;
    pending.delete(m.id);
    if (pending.size === 0) this.ports[k]!.busy?.(false);
    if (m.type === 'scores') call.resolve(m.scores);
    else call.reject(errorOf(m.failure));
  }

  /** A worker died: its pending calls fail, and it takes no more (the others carry on). */
  private lost(k: number, reason: string): void {
    this.dead[k] ??= reason;
    const pending = this.pending[k]!;
    for (const call of pending.values()) call.reject(new Error(`reliability worker lost: ${reason}`));
    if (pending.size) this.ports[k]!.busy?.(false);
    pending.clear();
  }
}

/** The error a worker reported, as the model in this thread would have thrown it. */
export function errorOf(f: ScorerFailure): Error {
  if (f.modelOutput) return new ModelOutputError(f.modelOutput.detail, f.modelOutput.output, f.modelOutput.window);
  return new Error(f.message);
}

/** What a caught error becomes on the way back. */
export function failureOf(e: unknown): ScorerFailure {
  if (e instanceof ModelOutputError)
    return { message: e.message, modelOutput: { detail: e.detail, output: e.output, window: e.window } };
  return { message: e instanceof Error ? e.message : String(e) };
}
