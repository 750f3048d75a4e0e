import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import {
  DEFAULT_SETTINGS,
  effectiveThresholds,
  parseSettings,
  serializeSettings,
  validateSettings,
} from '../../../src/pipeline/settings.js';

describe('pipeline settings', () => {
  it('defaults validate and use the model card thresholds', () => {
    const s = validateSettings({});
    expect(s).toEqual({ ...DEFAULT_SETTINGS });
    expect(s.thresholds).toBeNull();
    const model = Float32Array.from({ length: 25 }, (_, j) => 0.1 + j * 0.01);
    const t = effectiveThresholds({ ...s, thresholdScale: 2 }, model);
    expect(t[3]).toBeCloseTo(2 * (0.1 + 0.03), 6);
  });

  it('serialises to the same string for the same settings, whatever the key order', () => {
    const a = validateSettings({ method: 'both', minDwellFrames: 5, blendHalfLife: 0.2 });
    const b = validateSettings({ blendHalfLife: 0.2, minDwellFrames: 5, method: 'both' });
    expect(serializeSettings(a)).toBe(serializeSettings(b));
    expect(serializeSettings(a)).toBe(
      '{"method":"both","thresholds":null,"thresholdScale":1,"baselineThreshold":1,"hysteresisEnter":1,"hysteresisExit":0.8,' +
        '"minDwellFrames":5,"blendHalfLife":0.2,"reselectMargin":0.1,"velocityWeight":0,"segmentTailFrames":15,"minTrackingConfidence":0.2}',
    );
    const thr = Array.from({ length: 25 }, (_, j) => 0.123456789 + j);
    const c = validateSettings({ thresholds: thr });
    expect(parseSettings(serializeSettings(c))).toEqual(c);
  });

  it('rejects bad values naming the field', () => {
    const field = (o: unknown): string | undefined => {
      try {
        validateSettings(o);
      } catch (e) {
        expect(e).toBeInstanceOf(DecorumError);
        return (e as DecorumError).where.field;
      }
      return undefined;
    };
    expect(field({ method: 'magic' })).toBe('method');
    expect(field({ minDwellFrames: 2.5 })).toBe('minDwellFrames');
    expect(field({ blendHalfLife: -1 })).toBe('blendHalfLife');
    expect(field({ thresholdScale: Number.NaN })).toBe('thresholdScale');
    expect(field({ thresholds: [1, 2, 3] })).toBe('thresholds');
    expect(field({ thresholds: Array.from({ length: 25 }, (_, j) => (j === 7 ? 0 : 1)) })).toBe('thresholds[7]');
    expect(field({ hysteresisEnter: 1, hysteresisExit: 1.5 })).toBe('hysteresisExit');
    expect(field({ colour: 'red' })).toBe('colour');
    expect(() => parseSettings('{nope', 'link')).toThrow(/link: not JSON/);
  });
});
