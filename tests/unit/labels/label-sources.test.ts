import { describe, expect, it } from 'vitest';
import type { LabelFile } from '../../../src/labels/label-file.js';
import { evalTarget, othersOf, shippedName, type LabelReader } from '../../../src/labels/label-sources.js';

const file = (frameCount: number, ...annotators: (string | undefined)[]): LabelFile => ({
  version: 1,
  frameCount,
  fps: 30,
  segments: annotators.map((a, i) => ({
    start: i * 10,
    end: i * 10 + 5,
    label: 'inappropriate',
    ...(a !== undefined ? { annotator: a } : {}),
  })),
});

function reader(saved: Record<string, LabelFile | Error>, listFails = false): LabelReader {
  return {
    async annotators() {
      if (listFails) throw new Error('no database');
      return Object.keys(saved).sort();
    },
    async load(_rec, name) {
      const v = saved[name];
      if (v instanceof Error) throw v;
      return v ?? null;
    },
  };
}

describe('the other labels of a recording', () => {
  it("reads everyone else's that fit, leaving out yours and damaged records", async () => {
    const store = reader({
      ana: file(100, 'ana'),
      kim: file(100, 'kim'),
      lee: new Error('damaged'),
      bo: file(50, 'bo'),
    });
    const out = await othersOf(store, 'rec', 'kim', (l) => l.frameCount === 100);
    expect(out?.map((o) => o.name)).toEqual(['ana']);
  });

  it('says null when the store cannot list them (the lanes stay as they were)', async () => {
    expect(await othersOf(reader({}, true), 'rec', 'kim', () => true)).toBeNull();
    expect(await othersOf(reader({}), 'rec', 'kim', () => true)).toEqual([]);
  });

  it("names a sample's shipped labels after their one annotator only", () => {
    expect(shippedName(file(100, 'generator', 'generator'))).toBe('generator');
    expect(shippedName(file(100, 'a', 'b'))).toBe('');
    expect(shippedName(file(100))).toBe('');
  });

  it('evaluates against yours once you have marked a range, else against the shipped labels', () => {
    const mine = file(100, 'kim');
    const empty = file(100);
    const shipped = { name: 'generator', labels: file(100, 'generator') };
    expect(evalTarget(mine, 'kim', shipped)).toEqual({ labels: mine, name: 'kim', shipped: false });
    expect(evalTarget(empty, 'kim', shipped)).toEqual({ labels: shipped.labels, name: 'generator', shipped: true });
    expect(evalTarget(empty, 'kim', null)).toEqual({ labels: empty, name: 'kim', shipped: false });
    expect(evalTarget(null, 'kim', shipped)).toBeNull();
  });
});
