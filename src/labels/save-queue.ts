import type { LabelFile } from './label-file.js';

/**
 * Label mode's autosave: every change is written, one write after another, so an earlier change never
 * lands after a later one. The store is a parameter (IndexedDB in the app, a fake in the unit tests).
 */
export interface LabelSink {
  save(recording: string, annotator: string, labels: LabelFile): Promise<void>;
}

/** 'saving' when a write is asked for; 'saved' once the last one asked for is written; 'failed' per failed write. */
export type SaveState = 'saving' | 'saved' | 'failed';

export class SaveQueue {
  private chain: Promise<void> = Promise.resolve();
  private count = 0;

  constructor(
    private readonly sink: LabelSink,
    private readonly onState: (state: SaveState, error?: unknown) => void,
  ) {}

  /** Writes asked for and not yet settled (leaving the page now would lose them). */
  get pending(): number {
    return this.count;
  }

  save(recording: string, annotator: string, labels: LabelFile): void {
    this.count++;
    this.onState('saving');
    this.chain = this.chain
      .then(() => this.sink.save(recording, annotator, labels))
      .then(() => {
        // "Saved" only once the last change is written, not an earlier one.
        if (--this.count === 0) this.onState('saved');
      })
      .catch((e: unknown) => {
        // A failed write does not stop the later ones.
        this.count--;
        this.onState('failed', e);
      });
  }

  /** Resolves once every write asked for so far has settled. */
  settled(): Promise<void> {
    return this.chain;
  }
}
