import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { AppStore } from '../../../../src/app/app-state.js';
import { calibrateOperator } from '../../../../src/app/scoring/calibrate-operator.js';
import { readOperatorProfile } from '../../../../src/app/scoring/operator-profile.js';
import { ScoreTrack } from '../../../../src/scoring/score-track.js';
import { defaultSettings } from '../../../../src/app/scoring/app-settings.js';
import { JOINT_COUNT } from '../../../../src/core/skeleton/joints.js';

const model = Array.from({ length: JOINT_COUNT }, () => 2);

/** 300 tracked frames at half the threshold, ElbowLeft (6) over it in every other frame. */
function track(): ScoreTrack {
  const tr = new ScoreTrack(300);
  tr.present.fill(1);
  tr.scores.fill(1);
  for (let f = 0; f < 300; f += 2) tr.scores[f * JOINT_COUNT + 6] = 3;
  return tr;
}

describe('calibrateOperator (the app side of operator calibration)', () => {
  beforeEach(() => {
    const map = new Map<string, string>();
    vi.stubGlobal('localStorage', {
      getItem: (k: string) => map.get(k) ?? null,
      setItem: (k: string, v: string) => void map.set(k, v),
      removeItem: (k: string) => void map.delete(k),
    });
  });
  afterEach(() => vi.unstubAllGlobals());

  it('puts the lifted thresholds in the settings, under the thresholdScale, and in the profile', () => {
    const store = new AppStore(defaultSettings());
    store.setSettings({ ...store.settings, thresholdScale: 0.5 });
    const { text, result } = calibrateOperator(store, track(), model, { from: 0, to: 300 });
    expect(text).toMatch(/^Calibrated on 300 frames: 100\.0% were flagged, 0\.0% now\. Raised: /);
    expect(result!.raised).toContain(6);
    // In effect: thresholds x scale = the lifted ones.
    const eff = store.settings.thresholds!.map((v) => v * 0.5);
    expect(eff[6]).toBeGreaterThan(3);
    expect(readOperatorProfile()?.thresholds).toEqual(store.settings.thresholds);
    expect(readOperatorProfile()?.model).toEqual(model);
  });

  it('leaves out labelled and untracked frames, and says when too little is left', () => {
    const store = new AppStore(defaultSettings());
    const tr = track();
    tr.present.fill(0, 250);
    const exclude = new Uint8Array(300).fill(1, 0, 120);
    const { text, result } = calibrateOperator(store, tr, model, { from: 0, to: 300 }, exclude);
    expect(result).toBeNull();
    expect(text).toBe(
      'Only 4.3 s of tracked motion (frames labelled inappropriate left out); calibration needs at least 5 s.',
    );
    expect(store.settings.thresholds).toBeNull();
  });
});
