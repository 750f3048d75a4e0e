import { JOINT_COUNT, JOINT_NAMES, type JointName, PART_NAMES, type PartName, type Recording } from '../core/index.js';
import type { Models } from '../models/index.js';
import { DEFAULT_SETTINGS, type PipelineSettings, type ScoreOptions, scoreRecording } from '../pipeline/index.js';

/**
 * How much of a recording the pipeline replaces: on recordings of ordinary polite motion every
 * replaced frame is a false alarm, so this is the false-alarm share (issue #15, "How it is measured";
 * `decorum eval <folder>` and the training evaluation use it).
 */
export interface FlaggedShare {
  frames: number;
  /** Frames with a body tracked. */
  present: number;
  /** Frames where the pipeline replaced any part (flaggedParts non-empty, after hysteresis and dwell). */
  flagged: number;
  /** flagged / present; null without a present frame. */
  share: number | null;
  /** Frames each part was replaced. */
  parts: Record<PartName, number>;
  /** Frames each joint was over its threshold (the pipeline's flaggedJoints), every joint seen at least
   * once, most first (ties in joint order). */
  joints: { joint: JointName; frames: number }[];
}

/** One recording through scoreRecording (default settings unless given) -> its FlaggedShare. */
export async function flaggedShare(
  rec: Recording,
  models: Models,
  settings: PipelineSettings = DEFAULT_SETTINGS,
  options: ScoreOptions = {},
): Promise<FlaggedShare> {
  const joints = new Array<number>(JOINT_COUNT).fill(0);
  const parts = Object.fromEntries(PART_NAMES.map((p) => [p, 0])) as Record<PartName, number>;
  let present = 0;
  let flagged = 0;
  await scoreRecording(
    rec,
    models,
    settings,
    (f) => {
      if (f.present) present++;
      if (f.flaggedParts.length) flagged++;
      for (const p of f.flaggedParts) parts[p]++;
      for (const j of f.flaggedJoints) joints[j]!++;
    },
    options,
  );
  return {
    frames: rec.frameCount,
    present,
    flagged,
    share: present ? flagged / present : null,
    parts,
    joints: jointCounts(joints),
  };
}

/** Per-joint counts (25) -> the non-zero ones, most first, ties in joint order. */
export function jointCounts(counts: ArrayLike<number>): { joint: JointName; frames: number }[] {
  return JOINT_NAMES.map((joint, j) => ({ joint, frames: counts[j]! }))
    .filter((c) => c.frames > 0)
    .sort((a, b) => b.frames - a.frames || JOINT_NAMES.indexOf(a.joint) - JOINT_NAMES.indexOf(b.joint));
}

export interface FlaggedShareSummary {
  /** Recordings with a share (at least one present frame). */
  recordings: number;
  /** Mean of the recordings' shares (each recording counts once); null without any. */
  meanShare: number | null;
  frames: number;
  present: number;
  flagged: number;
  /** Frames-weighted: total flagged / total present; null without a present frame. */
  pooledShare: number | null;
  /** Per joint, summed over the recordings, most first. */
  joints: { joint: JointName; frames: number }[];
}

/** Several recordings' shares (one source view) -> the summary. */
export function summarizeFlaggedShares(shares: readonly FlaggedShare[]): FlaggedShareSummary {
  const withShare = shares.filter((s) => s.share !== null);
  const sum = (f: (s: FlaggedShare) => number): number => shares.reduce((a, s) => a + f(s), 0);
  const present = sum((s) => s.present);
  const flagged = sum((s) => s.flagged);
  const joints = new Array<number>(JOINT_COUNT).fill(0);
  for (const s of shares) for (const c of s.joints) joints[JOINT_NAMES.indexOf(c.joint)]! += c.frames;
  return {
    recordings: withShare.length,
    meanShare: withShare.length ? withShare.reduce((a, s) => a + s.share!, 0) / withShare.length : null,
    frames: sum((s) => s.frames),
    present,
    flagged,
    pooledShare: present ? flagged / present : null,
    joints: jointCounts(joints),
  };
}
