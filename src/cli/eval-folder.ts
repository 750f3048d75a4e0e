import { open, readdir } from 'node:fs/promises';
import { join, relative } from 'node:path';
import { DecorumError, type Recording } from '../core/index.js';
import { flaggedShare, type FlaggedShare, type FlaggedShareSummary, summarizeFlaggedShares } from '../eval/index.js';
import { readRecordingFile } from '../io/node/read-recording-file.js';
import { asSource, type SourceView, type SourceViewOptions } from '../io/index.js';
import type { Models } from '../models/index.js';
import type { PipelineSettings, ScoreOptions } from '../pipeline/index.js';

/** The recording as read (no re-expression). */
export const AS_IS = 'as-is';
/** How many of the most flagged joints each view lists. */
export const TOP_JOINTS = 5;

type ViewStats = Omit<FlaggedShare, 'joints'> & { topJoints: FlaggedShare['joints'] };

export interface FolderEval {
  folder: string;
  method: PipelineSettings['method'];
  views: string[];
  recordings: { file: string; format: string; views: Record<string, ViewStats | { error: string }> }[];
  /** Files that are not recordings (or could not be read), with why. */
  errors: { file: string; error: string }[];
  /** Label files left out. */
  skipped: string[];
  /** Per view, over the recordings it was scored on. */
  summary: Record<string, Omit<FlaggedShareSummary, 'joints'> & { topJoints: FlaggedShareSummary['joints'] }>;
}

/** Every file under `dir` (recursively, sorted, hidden files and folders left out). */
export async function listFiles(dir: string): Promise<string[]> {
  const out: string[] = [];
  const walk = async (d: string): Promise<void> => {
    const entries = await readdir(d, { withFileTypes: true });
    entries.sort((a, b) => (a.name < b.name ? -1 : a.name > b.name ? 1 : 0));
    for (const e of entries) {
      if (e.name.startsWith('.')) continue;
      const p = join(d, e.name);
      if (e.isDirectory()) await walk(p);
      else if (e.isFile()) out.push(p);
    }
  };
  await walk(dir);
  return out;
}

/** Label files (README, "Label files"): *.labels.json / *.eaf by name, label CSV and JSON by their start. */
export async function isLabelFile(path: string): Promise<boolean> {
  if (/\.labels\.(json|csv|eaf)$/i.test(path) || /\.eaf$/i.test(path)) return true;
  if (!/\.(csv|json)$/i.test(path)) return false;
  let head = '';
  try {
    const fh = await open(path, 'r');
    try {
      const buf = Buffer.alloc(4096);
      const { bytesRead } = await fh.read(buf, 0, buf.length, 0);
      head = buf
        .subarray(0, bytesRead)
        .toString('utf8')
        .replace(/^\uFEFF/, '');
    } finally {
      await fh.close();
    }
  } catch {
    return false; // readRecording names the problem
  }
  if (/\.csv$/i.test(path)) {
    const cells = head
      .split(/\r?\n/, 1)[0]!
      .split(',')
      .map((c) => c.trim().toLowerCase());
    return cells.includes('frame') && cells.includes('label');
  }
  return /^\s*\{\s*"version"\s*:/.test(head) && /"segments"\s*:/.test(head) && !/"frames"\s*:/.test(head);
}

const message = (e: unknown): string => (e instanceof Error ? e.message : String(e)).split('\n')[0]!;

/**
 * `decorum eval <folder>`: every recording under the folder scored as read and as each view, with
 * the pipeline's default settings (or `settings`). A file that is not a recording is listed in
 * `errors`; a view that fails on a recording gets {error} there; neither stops the run.
 */
export async function evaluateFolder(
  folder: string,
  models: Models,
  settings: PipelineSettings,
  views: readonly SourceView[],
  options: { score?: ScoreOptions; view?: SourceViewOptions } = {},
): Promise<FolderEval> {
  const files = await listFiles(folder);
  const names = [AS_IS, ...views];
  const result: FolderEval = {
    folder,
    method: settings.method,
    views: names,
    recordings: [],
    errors: [],
    skipped: [],
    summary: {},
  };
  const shares = new Map<string, FlaggedShare[]>(names.map((n) => [n, []]));
  for (const path of files) {
    const file = relative(folder, path);
    if (await isLabelFile(path)) {
      result.skipped.push(file);
      continue;
    }
    let rec: Recording;
    try {
      rec = await readRecordingFile(path);
    } catch (e) {
      // Whatever stops a file from being read (bad content, unreadable) is listed, never fatal.
      result.errors.push({ file, error: message(e) });
      continue;
    }
    const entry: FolderEval['recordings'][number] = { file, format: rec.info.format, views: {} };
    for (const name of names) {
      try {
        const r = name === AS_IS ? rec : await asSource(rec, name as SourceView, options.view);
        const s = await flaggedShare(r, models, settings, options.score);
        shares.get(name)!.push(s);
        const { joints, ...rest } = s;
        entry.views[name] = { ...rest, topJoints: joints.slice(0, TOP_JOINTS) };
      } catch (e) {
        if (!(e instanceof DecorumError) && !(e instanceof RangeError)) throw e;
        entry.views[name] = { error: message(e) };
      }
    }
    result.recordings.push(entry);
  }
  for (const name of names) {
    const { joints, ...rest } = summarizeFlaggedShares(shares.get(name)!);
    result.summary[name] = { ...rest, topJoints: joints.slice(0, TOP_JOINTS) };
  }
  return result;
}
