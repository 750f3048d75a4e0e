import { deflateSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { Random } from '../../../src/core/random.js';
import { decodeBase64url, encodeBase64url } from '../../../src/share/base64url.js';
import { inflateBounded } from '../../../src/share/bounded-inflate.js';
import { ByteReader, ByteWriter } from '../../../src/share/bytes.js';
import { crc32 } from '../../../src/share/crc32.js';
import {
  ROTATION_STEP,
  swingCoords,
  swingVector,
  tiltAngles,
  tiltVector,
  unwrapHeading,
  HEADING_STEPS,
} from '../../../src/share/quantise.js';
import { angleBetween, fromRotationVector, fromUnitVectors, toRotationVector } from '../../../src/core/math/quat.js';
import { REST_DIRECTION } from '../../../src/core/skeleton/rest.js';
import { normalize } from '../../../src/core/math/vec3.js';

describe('base64url', () => {
  it('matches Node for every length, without padding', () => {
    const r = new Random(3);
    for (let n = 0; n < 70; n++) {
      const b = Uint8Array.from({ length: n }, () => r.int(0, 256));
      const s = encodeBase64url(b);
      expect(s).toBe(Buffer.from(b).toString('base64url'));
      expect(Array.from(decodeBase64url(s))).toEqual(Array.from(b));
    }
  });

  it('rejects characters outside the alphabet, impossible lengths and non-canonical endings', () => {
    for (const bad of ['ab+c', 'ab/c', 'ab=c', 'abc d', 'a', 'abcde', 'ab\u00e9c', 'AB']) {
      expect(() => decodeBase64url(bad)).toThrow(DecorumError);
    }
    expect(Array.from(decodeBase64url('AA'))).toEqual([0]);
  });
});

describe('varints', () => {
  it('round-trip unsigned and zig-zag signed values at the edges', () => {
    const w = new ByteWriter();
    const u = [0, 1, 127, 128, 16383, 16384, 2 ** 31, 0xffffffff];
    const s = [0, -1, 1, -64, 64, -(2 ** 31), 2 ** 31 - 1];
    for (const v of u) w.uvar(v);
    for (const v of s) w.svar(v);
    const r = new ByteReader(w.finish());
    expect(u.map(() => r.uvar('u'))).toEqual(u);
    expect(s.map(() => r.svar('s'))).toEqual(s);
    expect(r.remaining).toBe(0);
  });

  it('reject overlong, oversized and cut-off numbers', () => {
    expect(() => new ByteReader(Uint8Array.from([0x80, 0x80, 0x80, 0x80, 0x80, 0x01])).uvar('x')).toThrow(/too long/);
    expect(() => new ByteReader(Uint8Array.from([0xff, 0xff, 0xff, 0xff, 0x7f])).uvar('x')).toThrow(/too large/);
    expect(() => new ByteReader(Uint8Array.from([0x80])).uvar('x')).toThrow(/ends early/);
    expect(() => new ByteReader(Uint8Array.from([5])).uvarIn('count', 0, 4)).toThrow(/field "count"/);
  });
});

describe('bounded inflate', () => {
  it('unpacks what deflate packed, and refuses more output than allowed', () => {
    const data = Uint8Array.from({ length: 50_000 }, (_, i) => (i * 7) % 13);
    const packed = deflateSync(data);
    expect(Array.from(inflateBounded(packed, 50_000))).toEqual(Array.from(data));
    expect(() => inflateBounded(packed, 49_999)).toThrow(/more than 49999 bytes/);
  });

  it('refuses truncated and garbage streams with a DecorumError', () => {
    const packed = deflateSync(Uint8Array.from({ length: 5000 }, (_, i) => (i * 31) & 0xff));
    expect(() => inflateBounded(packed.subarray(0, packed.length - 10), 1e6)).toThrow(DecorumError);
    expect(() => inflateBounded(Uint8Array.from([0xff, 0xff, 0xff]), 1e6)).toThrow(DecorumError);
  });
});

describe('crc32', () => {
  it('gives the standard check value', () => {
    expect(crc32(new TextEncoder().encode('123456789'))).toBe(0xcbf43926);
  });
});

describe('quantisation parameters', () => {
  const BOUND = ROTATION_STEP / Math.SQRT2 + 1e-12;

  it('a bone swing survives rounding its two coordinates within STEP/sqrt(2)', () => {
    const r = new Random(11);
    for (let i = 0; i < 2000; i++) {
      const j = r.int(1, 25);
      const dir = normalize([r.normal(), r.normal(), r.normal()]);
      const v = toRotationVector(fromUnitVectors(REST_DIRECTION[j]!, dir));
      const [a, b] = swingCoords(j, v);
      const back = swingVector(
        j,
        Math.round(a / ROTATION_STEP) * ROTATION_STEP,
        Math.round(b / ROTATION_STEP) * ROTATION_STEP,
      );
      expect(angleBetween(fromRotationVector(v), fromRotationVector(back))).toBeLessThanOrEqual(BOUND);
      // Unrounded, the two coordinates carry the rotation exactly (it has no twist about the rest direction).
      expect(angleBetween(fromRotationVector(v), fromRotationVector(swingVector(j, a, b)))).toBeLessThan(1e-6);
    }
  });

  it('a root tilt survives rounding its two angles within STEP/sqrt(2)', () => {
    const r = new Random(12);
    for (let i = 0; i < 2000; i++) {
      const alpha = r.uniform(-1.5, 1.5);
      const beta = r.uniform(-3, 3);
      const t = tiltVector(alpha, beta);
      const [a, b] = tiltAngles(t);
      expect(a).toBeCloseTo(alpha, 9);
      expect(b).toBeCloseTo(beta, 9);
      const back = tiltVector(
        Math.round(a / ROTATION_STEP) * ROTATION_STEP,
        Math.round(b / ROTATION_STEP) * ROTATION_STEP,
      );
      expect(angleBetween(fromRotationVector(t), fromRotationVector(back))).toBeLessThanOrEqual(BOUND);
    }
  });

  it('unwraps heading across the +-pi seam', () => {
    expect(unwrapHeading(-HEADING_STEPS / 2 + 3, HEADING_STEPS / 2 - 2)).toBe(HEADING_STEPS / 2 + 3);
    expect(unwrapHeading(5, 2 * HEADING_STEPS + 1)).toBe(2 * HEADING_STEPS + 5);
  });
});
