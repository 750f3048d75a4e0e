import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { JOINT_COUNT } from '../../../src/core/skeleton/joints.js';
import { baseThresholds, operatingThreshold, withOperatingThreshold } from '../../../src/eval/operating-point.js';
import { DEFAULT_SETTINGS, validateSettings } from '../../../src/pipeline/settings.js';

describe('operating threshold <-> pipeline settings', () => {
  const model = Float32Array.from({ length: JOINT_COUNT }, (_, j) => 0.1 + j / 100);

  it('divides proposed scores by the calibrated thresholds and baseline scores by 1', () => {
    const s = validateSettings({ ...DEFAULT_SETTINGS });
    expect([...baseThresholds('proposed', s, model)]).toEqual([...model]);
    const own = Array.from({ length: JOINT_COUNT }, () => 0.5);
    expect([...baseThresholds('proposed', { ...s, thresholds: own }, model)]).toEqual(own);
    expect([...baseThresholds('baseline', s, model)]).toEqual(new Array(JOINT_COUNT).fill(1));
  });

  it('maps a picked threshold to thresholdScale / baselineThreshold and back, through hysteresisEnter', () => {
    const s = validateSettings({ ...DEFAULT_SETTINGS, hysteresisEnter: 1.25, hysteresisExit: 1 });
    expect(operatingThreshold('proposed', s)).toBe(1.25);
    const p = withOperatingThreshold('proposed', s, 2.5);
    expect(p.thresholdScale).toBe(2);
    expect(p.baselineThreshold).toBe(s.baselineThreshold);
    expect(operatingThreshold('proposed', p)).toBe(2.5);
    const b = withOperatingThreshold('baseline', s, 0.75);
    expect(b.baselineThreshold).toBeCloseTo(0.6, 12);
    expect(operatingThreshold('baseline', b)).toBeCloseTo(0.75, 12);
    expect(() => withOperatingThreshold('proposed', s, 1e6)).toThrow(DecorumError);
  });
});
