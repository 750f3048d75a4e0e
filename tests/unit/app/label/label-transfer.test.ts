import { describe, expect, it } from 'vitest';
import { readLabels, writeLabels } from '../../../../src/labels/formats.js';
import { LabelEditor } from '../../../../src/labels/label-editor.js';
import type { LabelFile, LabelSegment } from '../../../../src/labels/label-file.js';
import type { ErrorNotice } from '../../../../src/app/app-state.js';
import { exportFile, importLabelFile, type ImportInto } from '../../../../src/app/label/label-transfer.js';
import { t } from '../../../../src/app/i18n/i18n.js';

const N = 100;
const seg = (start: number, end: number, annotator?: string): LabelSegment => ({
  start,
  end,
  label: 'inappropriate',
  ...(annotator !== undefined ? { annotator } : {}),
});
const file = (...segments: LabelSegment[]): LabelFile => ({ version: 1, frameCount: N, fps: 30, segments });
const json = (name: string, f: LabelFile) => new File([writeLabels(f, 'json')], name);

/** Label mode's side of an import: an editor, a store in memory, the errors it would show. */
function target(editor = new LabelEditor(N, 30, 'kim'), saved: string[] = [], me = 'kim') {
  const store = new Map<string, LabelFile>(saved.map((n) => [n, file()]));
  const errors: ErrorNotice[] = [];
  let current = true;
  const into: ImportInto = {
    recording: { key: 'rec', frameCount: N, fps: 30 },
    editor,
    annotator: () => me,
    store: {
      annotators: async () => [...store.keys()].sort(),
      save: async (_rec, name, labels) => void store.set(name, labels),
    },
    current: () => current,
    showError: (n) => void errors.push(n),
  };
  return { into, editor, store, errors, drop: () => (current = false) };
}

const spans = (segs: readonly LabelSegment[]) => segs.map((s) => [s.start, s.end, s.annotator]);

describe('importing a label file', () => {
  it('merges your ranges into the editor and stores the others under free names', async () => {
    const x = target(undefined, ['lee']);
    const done = await importLabelFile(
      json('day.labels.json', file(seg(0, 5, 'kim'), seg(10, 20, 'lee'), seg(30, 40))),
      x.into,
    );
    expect(spans(x.editor.segments)).toEqual([[0, 5, 'kim']]);
    expect(x.editor.canUndo).toBe(true);
    // 'lee' already has saved labels here: the imported ones do not overwrite them.
    const unnamed = t('label.unnamed');
    expect([...x.store.keys()].sort()).toEqual([unnamed, 'lee', `lee (${t('label.importedSuffix')})`].sort());
    expect(x.store.get('lee')!.segments).toEqual([]);
    expect(spans(x.store.get(`lee (${t('label.importedSuffix')})`)!.segments)).toEqual([
      [10, 20, `lee (${t('label.importedSuffix')})`],
    ]);
    expect(spans(x.store.get(unnamed)!.segments)).toEqual([[30, 40, unnamed]]);
    expect(done).toEqual({
      text: `${t('label.imported', { count: 1, name: 'day.labels.json' })} ${t('label.importedOthers', { names: `${unnamed}, lee (${t('label.importedSuffix')})`, name: 'day.labels.json' })}`,
      stored: true,
      changed: true,
    });
  });

  it('stores nothing when the file holds only your ranges', async () => {
    const x = target();
    const done = await importLabelFile(json('kim.json', file(seg(3, 9, 'kim'))), x.into);
    expect(spans(x.editor.segments)).toEqual([[3, 9, 'kim']]);
    expect(done).toEqual({ text: t('label.imported', { count: 1, name: 'kim.json' }), stored: false, changed: true });
    expect(x.store.size).toBe(0);
  });

  it('stores a file of others only, when the editor already holds your ranges', async () => {
    const editor = new LabelEditor(N, 30, 'kim', [seg(50, 60)]);
    const x = target(editor);
    const done = await importLabelFile(json('lee.json', file(seg(10, 20, 'lee'))), x.into);
    expect(spans(editor.segments)).toEqual([[50, 60, 'kim']]);
    expect(done?.text).toBe(t('label.importedNone', { names: 'lee', name: 'lee.json' }));
    expect(done?.stored).toBe(true);
  });

  it('gives each kept annotator a name nobody has: not yours, not one just stored', async () => {
    const unnamed = t('label.unnamed');
    const imported = `${unnamed} (${t('label.importedSuffix')})`;
    // Your name is "(unnamed)": the file's unnamed ranges are not stored over yours.
    const mine = target(new LabelEditor(N, 30, unnamed, [seg(50, 60)]), [], unnamed);
    await importLabelFile(json('a.json', file(seg(10, 20), seg(30, 40, 'lee'))), mine.into);
    expect([...mine.store.keys()].sort()).toEqual([imported, 'lee'].sort());
    // A file with unnamed ranges and ranges by someone called "(unnamed)": two names, neither overwritten.
    const x = target(new LabelEditor(N, 30, 'kim', [seg(50, 60)]));
    await importLabelFile(json('b.json', file(seg(10, 20), seg(30, 40, unnamed))), x.into);
    expect([...x.store.keys()].sort()).toEqual([unnamed, imported].sort());
    expect([...x.store.values()].map((f) => f.segments.length)).toEqual([1, 1]);
  });

  it('says so, and changes nothing, for a file without ranges', async () => {
    const x = target();
    expect(await importLabelFile(json('empty.json', file()), x.into)).toEqual({
      text: t('label.importedEmpty', { name: 'empty.json' }),
      stored: false,
      changed: false,
    });
    expect(x.store.size).toBe(0);
  });

  it('shows an unreadable or oversized file as an error, leaving the labels exactly as they were', async () => {
    const x = target(new LabelEditor(N, 30, 'kim', [seg(1, 2)]));
    expect(await importLabelFile(new File(['{"version": 1, "frameCount": 7'], 'bad.json'), x.into)).toBeNull();
    const huge = { name: 'huge.json', size: 65 * 1024 * 1024, text: async () => '' } as unknown as File;
    expect(await importLabelFile(huge, x.into)).toBeNull();
    expect(x.errors.map((e) => [e.title, e.note])).toEqual([
      ['label.importError', 'label.unchanged'],
      ['label.importError', 'label.unchanged'],
    ]);
    expect(x.errors[1]!.message).toBe(t('label.tooBig', { name: 'huge.json' }));
    expect(spans(x.into.editor.segments)).toEqual([[1, 2, 'kim']]);
    expect(x.into.editor.canUndo).toBe(false);
  });

  it('drops the import when another recording opened while the file was read', async () => {
    const x = target();
    x.drop();
    expect(await importLabelFile(json('a.json', file(seg(0, 5, 'kim'), seg(6, 8, 'lee'))), x.into)).toBeNull();
    expect(x.editor.segments).toEqual([]);
    expect(x.store.size).toBe(0);
  });
});

describe('exporting', () => {
  it('names the file after the recording and the annotator, and writes what reads back', () => {
    const labels = file(seg(10, 20, 'kim'));
    const j = exportFile(labels, 'json', 'walk.json', 'kim', '2024-01-01T00:00:00.000Z');
    expect([j.name, j.mime]).toEqual(['walk.kim.labels.json', 'application/json']);
    expect(readLabels(j.text, j.name, { frameCount: N, fps: 30 }).labels.segments.map((s) => [s.start, s.end])).toEqual(
      [[10, 20]],
    );
    expect(exportFile(labels, 'csv', 'walk.json', 'kim', '').name).toBe('walk.kim.labels.csv');
    const eaf = exportFile(labels, 'eaf', 'walk.json', '', '2024-01-01T00:00:00.000Z');
    expect(eaf.name).toBe('walk.eaf');
    expect(eaf.text).toContain('walk.json'); // the note that the recording is a skeleton file, not media
  });
});
