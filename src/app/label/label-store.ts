import { openDB, type DBSchema, type IDBPDatabase } from 'idb';
import { type LabelFile, validateLabelFile } from '../../labels/index.js';

/**
 * Autosave of labels in IndexedDB, one record per recording (OpenedRecording.key) and annotator, written
 * after every edit so a reload or a crash loses nothing. Records are validated on the way back in: a
 * damaged record is reported and left in place (never overwritten until the user edits again).
 */
interface LabelDb extends DBSchema {
  labels: {
    key: [string, string];
    value: { recording: string; annotator: string; labels: LabelFile; savedAt: number };
    indexes: { byRecording: string };
  };
}

const DB_NAME = 'decorum-labels';

export class LabelStore {
  private constructor(
    private readonly db: IDBPDatabase<LabelDb> | null,
    private readonly memory = new Map<string, LabelFile>(),
  ) {}

  /** Falls back to memory (labels then last only for this page) when IndexedDB is unavailable. */
  static async open(): Promise<LabelStore> {
    try {
      const db = await openDB<LabelDb>(DB_NAME, 1, {
        upgrade(d) {
          const s = d.createObjectStore('labels', { keyPath: ['recording', 'annotator'] });
          s.createIndex('byRecording', 'recording');
        },
      });
      return new LabelStore(db);
    } catch (e) {
      console.warn('IndexedDB unavailable; labels are kept in memory only', e);
      return new LabelStore(null);
    }
  }

  get persistent(): boolean {
    return this.db !== null;
  }

  async save(recording: string, annotator: string, labels: LabelFile): Promise<void> {
    if (!this.db) {
      this.memory.set(memKey(recording, annotator), structuredClone(labels));
      return;
    }
    await this.db.put('labels', { recording, annotator, labels, savedAt: Date.now() });
  }

  /** The stored labels, null when there are none; throws DecorumError when the record is damaged. */
  async load(recording: string, annotator: string): Promise<LabelFile | null> {
    const raw = this.db
      ? (await this.db.get('labels', [recording, annotator]))?.labels
      : this.memory.get(memKey(recording, annotator));
    return raw === undefined ? null : validateLabelFile(raw, `saved labels of "${annotator || 'unnamed'}"`);
  }

  /** Annotators with saved labels for this recording, sorted. */
  async annotators(recording: string): Promise<string[]> {
    if (!this.db) {
      return [...this.memory.keys()]
        .filter((k) => k.startsWith(recording + '\u0000'))
        .map((k) => k.slice(recording.length + 1))
        .sort();
    }
    const rows = await this.db.getAllFromIndex('labels', 'byRecording', recording);
    return rows.map((r) => r.annotator).sort();
  }
}

function memKey(recording: string, annotator: string): string {
  return recording + '\u0000' + annotator;
}
