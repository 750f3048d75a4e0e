import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { CachedReliability, hashFloats } from '../../../src/models/cached-reliability.js';
import { readRecording } from '../../../src/io/read-recording.js';
import { loadModels } from '../../../src/models/load.js';
import { REPO_MODELS_DIR, fsModelSource } from '../../../src/models/node/fs-source.js';
import type { Models } from '../../../src/models/model-types.js';
import { scoreRecording } from '../../../src/pipeline/index.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';

/**
 * The app's worker re-scores a recording after a settings change with the autoencoder's batches from a
 * cache. With the committed models in onnxruntime-web: a cached re-score is exactly (byte for byte) what
 * a fresh run gives, for every method, and it asks the model nothing new.
 */
const ROOT = new URL('../../../', import.meta.url).pathname;
let models: Models;

beforeAll(async () => {
  models = await loadModels(fsModelSource(REPO_MODELS_DIR));
});

describe('CachedReliability', () => {
  it('hashes exact bytes: equal arrays agree, one flipped bit differs', () => {
    const a = new Float32Array(30 * 75).map((_, i) => Math.sin(i));
    const b = a.slice();
    expect(hashFloats(a)).toBe(hashFloats(b));
    new Uint32Array(b.buffer)[1234]! ^= 1;
    expect(hashFloats(a)).not.toBe(hashFloats(b));
    expect(hashFloats(a.subarray(0, 75))).not.toBe(hashFloats(a.subarray(75, 150)));
  });

  it('re-scores a real recording bit for bit like a fresh run, from the cache', async () => {
    const text = readFileSync(`${ROOT}public/samples/labanotation/Ges05_demopoint.csv`, 'utf8');
    const rec = await readRecording({ name: 'Ges05_demopoint.csv', data: text });
    const cached = new CachedReliability(models.reliability);
    const withCache = { ...models, reliability: cached };
    const run = async (m: Models, method: 'proposed' | 'baseline' | 'both'): Promise<string> => {
      const out: string[] = [];
      await scoreRecording(
        rec,
        m,
        { ...DEFAULT_SETTINGS, method },
        (f) => {
          // Every number at full precision: the comparison is exact.
          out.push(
            JSON.stringify([
              Array.from(f.scores),
              Array.from(f.baselineScores),
              Array.from(f.jointFlags),
              Array.from(f.partFlags),
              f.segment,
              Array.from(f.features),
              f.root,
              f.idle,
            ]),
          );
        },
        { batch: 64 },
      );
      return out.join('\n');
    };
    const fresh = await run(models, 'proposed');
    expect(await run(withCache, 'proposed')).toBe(fresh);
    const misses = cached.misses;
    expect(misses).toBeGreaterThan(0);
    // Different settings, same input windows: no new model runs, and the same outputs as without a cache.
    expect(await run(withCache, 'both')).toBe(await run(models, 'both'));
    expect(await run(withCache, 'proposed')).toBe(fresh);
    expect(cached.misses).toBe(misses);
    expect(cached.hits).toBe(2 * misses);
  });
});
