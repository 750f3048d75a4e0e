import {
  eafNotes,
  freeName,
  keptFile,
  LABEL_MIME,
  type LabelEditor,
  type LabelFile,
  type LabelFormat,
  planImport,
  readLabels,
  writeLabels,
} from '../../labels/index.js';
import type { ErrorNotice } from '../app-state.js';
import { t } from '../i18n/i18n.js';
import { fileStem } from './download.js';

/**
 * Label files in and out of label mode: Import reads a file and merges it by the rules of
 * src/labels/import-merge.ts (storing other annotators' labels beside yours), Export writes yours. The
 * store and the editor are parameters and nothing here touches the DOM, so it is unit-tested in Node.
 */
const MAX_IMPORT_BYTES = 64 * 1024 * 1024;

export interface ImportInto {
  recording: { key: string; frameCount: number; fps: number };
  /** Your labels being edited. */
  editor: LabelEditor;
  /** Your annotator name, read where it is used. */
  annotator(): string;
  store: {
    annotators(recording: string): Promise<string[]>;
    save(recording: string, annotator: string, labels: LabelFile): Promise<void>;
  };
  /** False once the editor was replaced while the file was read (another recording or annotator): the import is dropped. */
  current(): boolean;
  showError(notice: ErrorNotice): void;
}

export interface ImportOutcome {
  /** What happened, for the card's message line. */
  text: string;
  /** Other annotators' labels were stored (their lanes need reading again). */
  stored: boolean;
  /** Anything was imported (label mode's listeners are told). */
  changed: boolean;
}

/** Imports `file`; null when nothing is to be said (the error was shown: the labels stay exactly as they were). */
export async function importLabelFile(file: File, into: ImportInto): Promise<ImportOutcome | null> {
  const { recording, editor } = into;
  let labels: LabelFile;
  let warnings: string[];
  try {
    if (file.size > MAX_IMPORT_BYTES) throw new Error(t('label.tooBig', { name: file.name }));
    ({ labels, warnings } = readLabels(await file.text(), file.name, {
      frameCount: recording.frameCount,
      fps: recording.fps,
    }));
  } catch (e) {
    // Nothing has been touched yet: the labels being edited stay exactly as they were.
    into.showError({ title: 'label.importError', message: (e as Error).message, note: 'label.unchanged' });
    return null;
  }
  if (!into.current()) return null;
  const plan = planImport(labels, into.annotator(), editor.segments.length === 0);
  if (!plan) return { text: t('label.importedEmpty', { name: file.name }), stored: false, changed: false };
  const lines: string[] = [];
  if (plan.into !== null) {
    editor.replaceAll(plan.segments);
    lines.push(t('label.imported', { count: plan.segments.length, name: file.name }));
  }
  // Read the names again for each one: the one stored just before takes its name too.
  const stored: string[] = [];
  for (const g of plan.kept) {
    const taken = new Set(await into.store.annotators(recording.key));
    taken.add(into.annotator());
    const name = freeName(g || t('label.unnamed'), taken, t('label.importedSuffix'));
    await into.store.save(recording.key, name, keptFile(labels, g, name));
    stored.push(name);
  }
  if (stored.length)
    lines.push(
      t(plan.into === null ? 'label.importedNone' : 'label.importedOthers', {
        names: stored.join(', '),
        name: file.name,
      }),
    );
  if (warnings.length)
    lines.push(t('label.skipped', { count: warnings.length, list: warnings.slice(0, 3).join('; ') }));
  return { text: lines.join(' '), stored: stored.length > 0, changed: true };
}

/** The file Export downloads: "<recording>.<annotator>.labels.json", ".labels.csv" or ".eaf". */
export function exportFile(
  labels: LabelFile,
  format: LabelFormat,
  recordingName: string,
  annotator: string,
  date: string,
): { name: string; text: string; mime: string } {
  // No media descriptor: a recording is a skeleton file (.json, .csv, ...), never a video ELAN could play.
  // The .eaf says so in a comment and opens in ELAN without media (README, "Label files").
  let text = writeLabels(labels, format, { date, author: annotator });
  if (format === 'eaf') text = eafNotes(text, recordingName);
  const ext = format === 'json' ? 'labels.json' : format === 'csv' ? 'labels.csv' : 'eaf';
  return { name: `${fileStem(recordingName, annotator)}.${ext}`, text, mime: LABEL_MIME[format] };
}
