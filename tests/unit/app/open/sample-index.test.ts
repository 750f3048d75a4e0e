import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../../src/core/errors.js';
import { parseSampleIndex } from '../../../../src/app/open/sample-index.js';

describe('sample index', () => {
  it('reads entries and keeps optional fields', () => {
    const list = parseSampleIndex(
      JSON.stringify({
        samples: [
          { id: 'a', title: 'A', file: 'generated/a.json', default: true, titles: { ja: 'エー' } },
          { id: 'b', title: 'B', file: 'labanotation/b.csv', group: 'Real' },
        ],
      }),
    );
    expect(list.map((s) => s.id)).toEqual(['a', 'b']);
    expect(list[0]!.default).toBe(true);
    expect(list[0]!.titles?.ja).toBe('エー');
    expect(list[1]!.group).toBe('Real');
  });

  it('refuses paths that leave samples/ and says which field', () => {
    for (const file of ['../x.json', '/etc/passwd', 'https://example.com/a.json']) {
      try {
        parseSampleIndex(JSON.stringify([{ id: 'a', title: 'A', file }]));
        expect.unreachable();
      } catch (e) {
        expect(e).toBeInstanceOf(DecorumError);
        expect((e as DecorumError).where.field).toBe('samples[0].file');
      }
    }
    expect(() => parseSampleIndex('{')).toThrow(DecorumError);
    expect(() => parseSampleIndex('[{"id":"a","file":"a.json"}]')).toThrow(/samples\[0\]\.title/);
  });
});
