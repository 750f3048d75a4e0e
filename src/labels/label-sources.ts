import { annotators, type LabelFile } from './label-file.js';

/**
 * The labels of one recording label mode knows besides yours: other annotators' saved labels (shown as
 * read-only lanes) and the labels a built-in sample ships with (the generator's truth), and which labels
 * the evaluation view scores against. The store is a parameter, so this is unit-tested in Node.
 */
export interface NamedLabels {
  /** The annotator's name ('' = unnamed). */
  name: string;
  labels: LabelFile;
}

export interface LabelReader {
  annotators(recording: string): Promise<string[]>;
  load(recording: string, annotator: string): Promise<LabelFile | null>;
}

/**
 * Everyone but `me` with saved labels of `recording` that `fits` (checked as each is read: the recording
 * may have changed meanwhile). A damaged record is left out: it is reported when that annotator's labels
 * are opened, and a lane is not worth a second message. Null when the store cannot list them.
 */
export async function othersOf(
  store: LabelReader,
  recording: string,
  me: string,
  fits: (labels: LabelFile) => boolean,
): Promise<NamedLabels[] | null> {
  const out: NamedLabels[] = [];
  try {
    for (const name of await store.annotators(recording)) {
      if (name === me) continue;
      try {
        const labels = await store.load(recording, name);
        if (labels && fits(labels)) out.push({ name, labels });
      } catch {
        // Left out (see above).
      }
    }
  } catch {
    return null;
  }
  return out;
}

/** A sample's shipped labels are named after their one annotator; several (or none) leave the name empty. */
export function shippedName(labels: LabelFile): string {
  const names = annotators(labels);
  return names.length === 1 ? names[0]! : '';
}

/**
 * The labels to evaluate against: yours once you have marked a range, else the labels the sample ships
 * with (so a built-in sample can be evaluated at once); null before a recording is open.
 */
export function evalTarget(
  mine: LabelFile | null,
  me: string,
  shipped: NamedLabels | null,
): { labels: LabelFile; name: string; shipped: boolean } | null {
  if (!mine) return null;
  if (mine.segments.length || !shipped) return { labels: mine, name: me, shipped: false };
  return { labels: shipped.labels, name: shipped.name, shipped: true };
}
