import type { ReliabilityModel } from './model-types.js';

/**
 * The autoencoder's scores depend on the input windows alone, not on the settings, so re-scoring a
 * recording after a threshold or method change asks for exactly the same batches again. This wrapper
 * remembers each batch's result under a 64-bit hash of its exact bytes: the same call gives the same
 * numbers as running the model again (bit for bit), and a re-score costs only the rest of the pipeline.
 */
export class CachedReliability implements ReliabilityModel {
  private readonly cache = new Map<string, Float32Array>();
  hits = 0;
  misses = 0;

  constructor(
    private readonly inner: ReliabilityModel,
    private readonly maxEntries = 4096,
  ) {}

  /** Batches remembered (0 right after a new recording). */
  get size(): number {
    return this.cache.size;
  }

  get window(): number {
    return this.inner.window;
  }

  get parallelism(): number | undefined {
    return this.inner.parallelism;
  }

  async score(windows: Float32Array, batch: number, measured?: Uint8Array): Promise<Float32Array> {
    // The measured flags change the contact channels, so they are part of the key.
    const key = `${batch}:${hashFloats(windows)}:${measured ? hashBytes(measured) : 'all'}`;
    const hit = this.cache.get(key);
    if (hit) {
      this.hits++;
      return hit.slice();
    }
    this.misses++;
    const out = await this.inner.score(windows, batch, measured);
    if (this.cache.size >= this.maxEntries) this.cache.clear();
    this.cache.set(key, out.slice());
    return out;
  }

  clear(): void {
    this.cache.clear();
  }
}

/** Two independent 32-bit FNV-1a style hashes over the float bits, as 16 hex digits. */
export function hashFloats(a: Float32Array): string {
  const u = new Uint32Array(a.buffer, a.byteOffset, a.length);
  let h1 = 0x811c9dc5;
  let h2 = 0x01000193 ^ a.length;
  for (let i = 0; i < u.length; i++) {
    const v = u[i]!;
    h1 = Math.imul(h1 ^ v, 0x01000193);
    h2 = Math.imul(h2 ^ ((v >>> 16) | (v << 16)), 0x5bd1e995) + i;
  }
  return (h1 >>> 0).toString(16).padStart(8, '0') + (h2 >>> 0).toString(16).padStart(8, '0');
}

/** The same two hashes over bytes (the measured flags), as 16 hex digits. */
export function hashBytes(a: Uint8Array): string {
  let h1 = 0x811c9dc5;
  let h2 = 0x01000193 ^ a.length;
  for (let i = 0; i < a.length; i++) {
    const v = a[i]!;
    h1 = Math.imul(h1 ^ v, 0x01000193);
    h2 = Math.imul(h2 ^ (v << 8), 0x5bd1e995) + i;
  }
  return (h1 >>> 0).toString(16).padStart(8, '0') + (h2 >>> 0).toString(16).padStart(8, '0');
}
