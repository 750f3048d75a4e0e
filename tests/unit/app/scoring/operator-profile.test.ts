import { describe, expect, it, vi } from 'vitest';
import { AppStore } from '../../../../src/app/app-state.js';
import {
  installOperatorProfile,
  readOperatorProfile,
  writeOperatorProfile,
} from '../../../../src/app/scoring/operator-profile.js';
import { defaultSettings } from '../../../../src/app/scoring/app-settings.js';

function memory(): {
  getItem(k: string): string | null;
  setItem(k: string, v: string): void;
  removeItem(k: string): void;
  map: Map<string, string>;
} {
  const map = new Map<string, string>();
  return {
    map,
    getItem: (k) => map.get(k) ?? null,
    setItem: (k, v) => void map.set(k, v),
    removeItem: (k) => void map.delete(k),
  };
}

const model = Array.from({ length: 25 }, (_, j) => 1 + j);
const own = model.map((v, j) => (j === 6 ? v * 1.4 : v));

describe('operator profile', () => {
  it('round-trips, and reads anything else as no profile', () => {
    const s = memory();
    expect(readOperatorProfile(s)).toBeNull();
    writeOperatorProfile({ thresholds: own, model }, s);
    expect(readOperatorProfile(s)).toEqual({ thresholds: own, model });
    for (const bad of [
      '{',
      '[]',
      '{"thresholds":[1,2],"model":[1,2]}',
      JSON.stringify({ thresholds: own.map(() => -1), model }),
    ]) {
      s.map.set('decorum.operator', bad);
      expect(readOperatorProfile(s)).toBeNull();
    }
    writeOperatorProfile(null, s);
    expect(s.map.size).toBe(0);
  });

  it('applies the stored thresholds once the same models load, and only then', () => {
    const s = memory();
    writeOperatorProfile({ thresholds: own, model }, s);
    const store = new AppStore(defaultSettings());
    installOperatorProfile(store, false, s);
    expect(store.settings.thresholds).toBeNull();
    store.emit('models', { thresholds: model, scoringThreads: 1 });
    expect(store.settings.thresholds).toEqual(own);
  });

  it('drops a profile made for other models, and never applies one to a page opened from a link', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const s = memory();
    writeOperatorProfile({ thresholds: own, model }, s);
    const linked = new AppStore(defaultSettings());
    installOperatorProfile(linked, true, s);
    linked.emit('models', { thresholds: model, scoringThreads: 1 });
    expect(linked.settings.thresholds).toBeNull();
    expect(readOperatorProfile(s)).not.toBeNull();

    const retrained = new AppStore(defaultSettings());
    installOperatorProfile(retrained, false, s);
    retrained.emit('models', { thresholds: model.map((v) => v * 1.1), scoringThreads: 1 });
    expect(retrained.settings.thresholds).toBeNull();
    expect(readOperatorProfile(s)).toBeNull();
    expect(warn).toHaveBeenCalledOnce();
    warn.mockRestore();
  });
});
