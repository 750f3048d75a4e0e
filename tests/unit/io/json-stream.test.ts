import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { Random } from '../../../src/core/random.js';
import { JsonItemStream } from '../../../src/io/json-stream.js';

/** Parses `text` fed in pieces of `size` characters; returns the items and the other top-level keys. */
function parse(text: string, size = text.length): { items: unknown[]; top: Record<string, unknown> } {
  const items: unknown[] = [];
  const top: Record<string, unknown> = {};
  const p = new JsonItemStream(
    'frames',
    { onItem: (v, i) => (items[i] = v), onTopKey: (k, v) => (top[k] = v) },
    'doc.json',
  );
  for (let i = 0; i < text.length; i += size) p.write(text.slice(i, i + size));
  p.end();
  return { items, top };
}

function failure(text: string, size?: number): DecorumError {
  try {
    parse(text, size);
  } catch (e) {
    if (e instanceof DecorumError) return e;
    throw e;
  }
  throw new Error('expected a DecorumError');
}

const DOC = {
  // biome-ignore lint/correctness/noPrecisionLoss: a number past 2^53 on purpose, read as JSON.parse reads it
  a: [1, -2.5, 3e-3, 1.7976931348623157e308, -0, 0.1, 123456789012345678, 12.345678901234567],
  frames: [
    {
      s: 'plain',
      e: 'q"uote\\back\nnl\u00e9\ud83d\ude00',
      n: null,
      t: true,
      f: false,
      nested: [[], {}, [{ x: [1, [2]] }]],
    },
    { timestamp_usec: 33333, bodies: [] },
    [1, 2, 3],
    'str',
    42,
  ],
  z: { deep: { er: ['x'] } },
};

describe('JsonItemStream', () => {
  it('gives the same values as JSON.parse, with the document split at every possible point', () => {
    const text = JSON.stringify(DOC, null, 4);
    const expected = JSON.parse(text) as typeof DOC;
    for (const size of [1, 2, 3, 7, 64, text.length]) {
      const { items, top } = parse(text, size);
      expect(items).toEqual(expected.frames);
      expect(top).toEqual({ a: expected.a, z: expected.z });
    }
  });

  it('parses numbers to the same doubles as Number(), within 2 ulp beyond 15 digits', () => {
    const exact = [
      '0',
      '-0.0',
      '1.5',
      '-123.456',
      '1e5',
      '2.5E-3',
      '-1.25e+2',
      '9007199254740993',
      '123456789012345',
      '-0.000001',
    ];
    expect(parse(`{"frames":[${exact.join(',')}]}`, 3).items).toEqual(exact.map(Number));
    // nlohmann's float32-as-double output, and other long mantissas.
    const rnd = new Random(5);
    const long = ['0.30000000000000004', '1234.5678901234567', '-2500.0000000000000001', '9.999999999999999999'];
    const float32 = Array.from({ length: 2000 }, () => String(Math.fround(rnd.uniform(-4000, 4000))));
    for (let i = 0; i < 2000; i++) long.push(String(rnd.uniform(-1, 1)));
    const all = [...long, ...float32];
    const got = parse(`{"frames":[${all.join(',')}]}`, 5).items as number[];
    all.forEach((s, i) =>
      expect(Math.abs(got[i]! - Number(s))).toBeLessThanOrEqual(2 * Number.EPSILON * Math.abs(Number(s))),
    );
    // Values that were float32 (what the SDK measures) come back as exactly that float32.
    float32.forEach((s, i) => expect(Math.fround(got[long.length + i]!)).toBe(Number(s)));
  });

  it('accepts NaN and Infinity literals so a reader can report them per frame', () => {
    const { items } = parse('{"frames":[[NaN, Infinity, -Infinity, 1]]}', 2);
    expect(items[0]).toEqual([NaN, Infinity, -Infinity, 1]);
  });

  it('does not let a "__proto__" key set the prototype', () => {
    const { items } = parse('{"frames":[{"__proto__":{"polluted":1}}]}');
    const o = items[0] as Record<string, unknown>;
    expect(Object.getPrototypeOf(o)).toBe(Object.prototype);
    expect(Object.keys(o)).toEqual(['__proto__']);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });

  it('reports a truncated document with where it stopped', () => {
    const text = JSON.stringify(DOC, null, 4);
    const cut = text.slice(0, text.indexOf('"bodies"') + 12);
    const e = failure(cut, 5);
    expect(e.message).toMatch(/truncated JSON/);
    expect(e.message).toMatch(/frames\[1\]/);
    expect(e.where.frame).toBe(1);
    expect(e.where.line).toBe(cut.split('\n').length);
    expect(failure('{"frames": [1, 2').message).toMatch(/truncated/);
    expect(failure('{"frames": [1, "ab').message).toMatch(/truncated/);
    expect(failure('').message).toMatch(/empty JSON/);
  });

  it('reports syntax errors with the line and frame', () => {
    const e = failure('{\n"frames": [\n{"a": 1},\n{"a": 1 "b": 2}\n]}', 4);
    expect(e.message).toMatch(/expected "," or "}"/);
    expect(e.where).toMatchObject({ line: 4, frame: 1, file: 'doc.json' });
    expect(failure('[1, 2]').message).toMatch(/not a JSON object/);
    expect(failure('{"frames": [tru]}').message).toMatch(/unexpected/);
    expect(failure('{"frames": [1.]}').message).toMatch(/bad number/);
    expect(failure('{"frames": []} x').message).toMatch(/after the end/);
    expect(failure('{"frames": ["a\nb"]}').message).toMatch(/control character/);
  });
});
