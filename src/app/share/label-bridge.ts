import type { LabelFile } from '../../labels/index.js';
import type { LabelMode } from '../label/label-mode.js';

/**
 * What sharing needs from label mode, so the two stay decoupled: the labels on screen (they go into
 * the link), and a way to show a link's labels for its clip.
 */
export interface LabelBridge {
  /** The labels the user sees for the current recording, or null. */
  current(): LabelFile | null;
  /**
   * Makes `labels` the labels of recording `key`, before it opens, unless the user already saved labels
   * for it (reopening a link never overwrites their edits). True when it wrote them.
   */
  seed(key: string, labels: LabelFile): Promise<boolean>;
}

/** The bridge onto label mode: seeded labels land in its autosave store under the link's key. */
export function labelModeBridge(mode: LabelMode): LabelBridge {
  return {
    current: () => mode.labels(),
    async seed(key, labels) {
      let saved: LabelFile | null;
      try {
        saved = await mode.labelStore.load(key, mode.annotator);
      } catch {
        return false; // a damaged record stays as it is (label mode reports it)
      }
      if (saved) return false;
      await mode.labelStore.save(key, mode.annotator, labels);
      return true;
    },
  };
}

/** Label mode starts asynchronously (IndexedDB); sharing works without it and uses it once it is there. */
export class LabelBridgeSlot {
  private value: LabelBridge | null = null;
  private settled = false;
  readonly ready: Promise<LabelBridge | null>;

  constructor(source: LabelBridge | null | Promise<LabelBridge | null>) {
    if (!(source instanceof Promise)) {
      this.value = source;
      this.settled = true;
    }
    this.ready = Promise.resolve(source)
      .catch(() => null)
      .then((v) => {
        this.settled = true;
        return (this.value = v);
      });
  }

  /** The bridge, null while label mode is still starting (see `settled`) or when there is none. */
  get now(): LabelBridge | null {
    return this.value;
  }

  get isSettled(): boolean {
    return this.settled;
  }
}
