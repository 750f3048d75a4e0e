import {
  applyJointDefinitionToFrames,
  CANONICAL_FPS,
  emptyRecording,
  JOINT_COUNT,
  longestMeasuredGap,
  MEASURED_GAP_SECONDS,
  PLACED_CONFIDENCE,
  type Recording,
  type RecordingInfo,
} from '../core/index.js';
import { placeCollapsedJoints } from './place-missing-joints.js';
import type { WarningLog } from './warnings.js';
import { plural } from './warnings.js';

/** A reader's frames in world metres and 25 joints, at the source's own times. */
export interface SourceFrames {
  /** Seconds, any origin; NaN where a frame's timestamp was unusable (filled in from its neighbours). */
  times: Float64Array;
  present: Uint8Array;
  /** frames * 75 */
  positions: Float32Array;
  /** frames * 25 */
  confidence: Float32Array;
}

/** What a reader's note on gaps left as no body adds: where they go next. */
const BRIDGED_WHEN_SCORED = ' (up to 1 s between two bodies, scoring bridges them as placed joints)';

/** A frame counts as on the 30 fps grid when it is this close to a multiple of 1/30 s. */
const GRID_TOLERANCE_S = 0.002;

/**
 * Every reader ends here: frames at source times -> the canonical 30 fps Recording.
 * - Timestamps on the 30 fps grid (within 2 ms) are kept as they are. Grid slots with no frame (the
 *   sensor dropped it) are interpolated between the tracked frames around them, up to 0.1 s
 *   (MEASURED_GAP_SECONDS), and the recording is then marked resampled; longer gaps stay "no body" (scoring
 *   bridges them up to 1 s, placed).
 * - Anything else (15 fps, even on the grid, or 60 fps, Kinect v2's 33/34 ms jitter, irregular clocks) is resampled to 30 fps
 *   by linear interpolation of positions and confidence; gaps longer than 0.1 s, or than one and a half
 *   of the source's own frame steps where those are longer (an 8 fps source), are not interpolated.
 * - SpineBase, SpineShoulder, SpineMid and Neck are then placed by the one joint definition (joint-definition.ts),
 *   so every reader's output follows it, and hand, tip, thumb and foot points collapsed onto their
 *   parent are placed from the limb and marked placed (place-missing-joints.ts).
 * Throws the "no body in any frame" error when nothing is usable.
 */
export function buildRecording(
  src: SourceFrames,
  meta: Pick<RecordingInfo, 'format' | 'bodiesSeen' | 'bodyChosen'>,
  log: WarningLog,
): Recording {
  const rec = buildTimeline(src, meta, log);
  const collapsed = applyReaderDefinition(rec);
  if (collapsed) {
    log.note(
      `${plural(collapsed, 'hand, tip, thumb or foot point')} on top of its parent joint placed from the limb (confidence ${PLACED_CONFIDENCE})`,
    );
    rec.info.warnings = log.list();
  }
  return rec;
}

/**
 * What every reader does to its frames, in place: the joint definition, then collapsed extremities
 * placed. The generator's sensor view applies it too, so generated recordings are what a reader would
 * make of them. Returns how many collapsed points were placed.
 */
export function applyReaderDefinition(
  rec: Pick<Recording, 'positions' | 'confidence' | 'present' | 'frameCount'>,
): number {
  applyJointDefinitionToFrames(rec.positions, rec.confidence, rec.present, rec.frameCount);
  return placeCollapsedJoints(rec.positions, rec.confidence, rec.present, rec.frameCount, PLACED_CONFIDENCE);
}

/** buildRecording's timeline alone (the grid, drops and resampling), positions as the source gave them. */
export function buildTimeline(
  src: SourceFrames,
  meta: Pick<RecordingInfo, 'format' | 'bodiesSeen' | 'bodyChosen'>,
  log: WarningLog,
): Recording {
  if (!src.present.some((p) => p === 1)) throw log.noBodyError();
  const times = fillMissingTimes(src.times, log);
  const keep = increasingFrames(times, log);
  const t0 = times[keep[0]!]!;
  const rel = Float64Array.from(keep, (i) => times[i]! - t0);

  const info: RecordingInfo = { ...meta, source: log.file, sourceFps: CANONICAL_FPS, resampled: false, warnings: [] };
  let rec: Recording;
  const slots = gridSlots(rel);
  if (slots && medianStep(slots) === 1) {
    const count = slots[slots.length - 1]! + 1;
    rec = emptyRecording(count, info);
    keep.forEach((src_i, k) => copyFrame(src, src_i, rec, slots[k]!));
    const { bridged, left } = bridgeDrops(src, keep, slots, rec);
    if (bridged) {
      info.resampled = true;
      log.note(`${plural(bridged, 'frame')} dropped by the sensor filled by interpolating positions`);
    }
    if (left) {
      const why = `gaps over ${MEASURED_GAP_SECONDS} s or next to no body`;
      log.note(`${plural(left, 'frame')} missing from the timestamps (${why}) left as no body${BRIDGED_WHEN_SCORED}`);
    }
  } else {
    info.sourceFps = round2(estimateFps(rel));
    info.resampled = true;
    rec = resample(src, keep, rel, info, log);
  }
  if (!rec.present.some((p) => p === 1)) throw log.noBodyError();
  info.warnings = log.list();
  return rec;
}

/**
 * Fills grid slots the source skipped, between two tracked frames at most MEASURED_GAP_SECONDS apart (the
 * 30 fps grid's own step is shorter): only frames between measured ones this close count as measured. A
 * longer gap stays "no body" here, and scoring bridges it as placed joints up to BRIDGE_SECONDS
 * (src/core/recording/gap-bridge.ts), the one bridge of files and the live camera.
 */
function bridgeDrops(
  src: SourceFrames,
  keep: number[],
  slots: Int32Array,
  rec: Recording,
): { bridged: number; left: number } {
  let bridged = 0;
  let left = 0;
  const P = JOINT_COUNT * 3;
  for (let k = 1; k < keep.length; k++) {
    const s0 = slots[k - 1]!;
    const s1 = slots[k]!;
    if (s1 - s0 < 2) continue;
    const a = keep[k - 1]!;
    const b = keep[k]!;
    if (!src.present[a] || !src.present[b] || (s1 - s0) / CANONICAL_FPS > MEASURED_GAP_SECONDS + 1e-9) {
      left += s1 - s0 - 1;
      continue;
    }
    for (let s = s0 + 1; s < s1; s++) {
      const w = (s - s0) / (s1 - s0);
      for (let i = 0; i < P; i++)
        rec.positions[s * P + i] = src.positions[a * P + i]! * (1 - w) + src.positions[b * P + i]! * w;
      for (let j = 0; j < JOINT_COUNT; j++) {
        const ca = src.confidence[a * JOINT_COUNT + j]!;
        rec.confidence[s * JOINT_COUNT + j] = ca + (src.confidence[b * JOINT_COUNT + j]! - ca) * w;
      }
      rec.present[s] = 1;
      bridged++;
    }
  }
  return { bridged, left };
}

/** Frames whose time is NaN get one by linear interpolation over frame indices (or the median step). */
function fillMissingTimes(times: Float64Array, log: WarningLog): Float64Array {
  const out = Float64Array.from(times);
  const known: number[] = [];
  out.forEach((t, i) => {
    if (Number.isFinite(t)) known.push(i);
  });
  if (known.length === out.length) return out;
  const steps: number[] = [];
  for (let k = 1; k < known.length; k++)
    steps.push((out[known[k]!]! - out[known[k - 1]!]!) / (known[k]! - known[k - 1]!));
  steps.sort((a, b) => a - b);
  const step = steps.length ? steps[steps.length >> 1]! : 1 / CANONICAL_FPS;
  if (!known.length) {
    out.forEach((_, i) => (out[i] = i * step));
    return out;
  }
  // Nearest known frame on each side, in one pass each way.
  const before = new Int32Array(out.length).fill(-1);
  const after = new Int32Array(out.length).fill(-1);
  for (let i = 0, last = -1; i < out.length; i++) {
    if (Number.isFinite(out[i]!)) last = i;
    before[i] = last;
  }
  for (let i = out.length - 1, next = -1; i >= 0; i--) {
    if (Number.isFinite(out[i]!)) next = i;
    after[i] = next;
  }
  let filled = 0;
  for (let i = 0; i < out.length; i++) {
    if (Number.isFinite(out[i]!)) continue;
    filled++;
    const b = before[i]!;
    const a = after[i]!;
    if (b >= 0 && a >= 0) out[i] = out[b]! + ((out[a]! - out[b]!) * (i - b)) / (a - b);
    else if (b >= 0) out[i] = out[b]! + (i - b) * step;
    else out[i] = out[a]! - (a - i) * step;
  }
  log.note(`${plural(filled, 'frame')} without a usable timestamp placed in time between their neighbours`);
  return out;
}

/** Indices of frames whose time increases; a frame that goes back in time is dropped. */
function increasingFrames(times: Float64Array, log: WarningLog): number[] {
  const keep: number[] = [];
  let dropped = 0;
  for (let i = 0; i < times.length; i++) {
    if (keep.length && times[i]! <= times[keep[keep.length - 1]!]!) dropped++;
    else keep.push(i);
  }
  if (dropped) log.note(`${plural(dropped, 'frame')} with a timestamp not after the previous frame's dropped`);
  return keep;
}

/** The 30 fps slot of every frame, or null when the timestamps are not on that grid. */
function gridSlots(rel: Float64Array): Int32Array | null {
  const slots = new Int32Array(rel.length);
  for (let k = 0; k < rel.length; k++) {
    const s = Math.round(rel[k]! * CANONICAL_FPS);
    if (Math.abs(rel[k]! - s / CANONICAL_FPS) > GRID_TOLERANCE_S) return null;
    if (k > 0 && s <= slots[k - 1]!) return null;
    slots[k] = s;
  }
  return slots;
}

/** The typical number of grid slots between frames: 1 at 30 fps, 2 at 15 fps. */
function medianStep(slots: Int32Array): number {
  if (slots.length < 2) return 1;
  const d: number[] = [];
  for (let k = 1; k < slots.length; k++) d.push(slots[k]! - slots[k - 1]!);
  return d.sort((a, b) => a - b)[d.length >> 1]!;
}

/** Mean frame step, leaving out steps over 1.5x the median (dropped frames), as frames per second. */
function estimateFps(rel: Float64Array): number {
  if (rel.length < 2) return CANONICAL_FPS;
  const dt: number[] = [];
  for (let k = 1; k < rel.length; k++) dt.push(rel[k]! - rel[k - 1]!);
  const sorted = [...dt].sort((a, b) => a - b);
  const median = sorted[sorted.length >> 1]!;
  const regular = dt.filter((d) => d <= 1.5 * median);
  return regular.length / regular.reduce((a, b) => a + b, 0);
}

function resample(
  src: SourceFrames,
  keep: number[],
  rel: Float64Array,
  info: RecordingInfo,
  log: WarningLog,
): Recording {
  const last = rel[rel.length - 1]!;
  const count = Math.floor(last * CANONICAL_FPS + 1e-6) + 1;
  const rec = emptyRecording(count, info);
  const half = 0.5 / CANONICAL_FPS;
  // A source slower than 10 fps is still interpolated between its own frames; only a dropout is not.
  const maxSpan = longestMeasuredGap(1 / info.sourceFps) + 1e-9;
  let a = 0;
  let longGaps = 0;
  const P = JOINT_COUNT * 3;
  for (let k = 0; k < count; k++) {
    const t = k / CANONICAL_FPS;
    while (a + 1 < rel.length && rel[a + 1]! <= t + 1e-9) a++;
    const ia = keep[a]!;
    if (Math.abs(rel[a]! - t) < 1e-9 || a + 1 >= rel.length) {
      if (Math.abs(rel[a]! - t) <= half) copyFrame(src, ia, rec, k);
      continue;
    }
    const ib = keep[a + 1]!;
    const span = rel[a + 1]! - rel[a]!;
    const w = (t - rel[a]!) / span;
    if (src.present[ia] && src.present[ib] && span <= maxSpan) {
      for (let i = 0; i < P; i++) {
        rec.positions[k * P + i] = src.positions[ia * P + i]! * (1 - w) + src.positions[ib * P + i]! * w;
      }
      for (let j = 0; j < JOINT_COUNT; j++) {
        const ca = src.confidence[ia * JOINT_COUNT + j]!;
        rec.confidence[k * JOINT_COUNT + j] = ca + (src.confidence[ib * JOINT_COUNT + j]! - ca) * w;
      }
      rec.present[k] = 1;
      continue;
    }
    if (src.present[ia] && src.present[ib]) longGaps++;
    const [near, dist] = w < 0.5 ? [ia, t - rel[a]!] : [ib, rel[a + 1]! - t];
    if (src.present[near] && dist <= half) copyFrame(src, near, rec, k);
  }
  log.note(
    `resampled from ${round2(info.sourceFps)} fps${irregular(rel) ? ' (irregular timestamps)' : ''} ` +
      'to 30 fps by linear interpolation of positions',
  );
  if (longGaps)
    log.note(
      `${plural(longGaps, 'frame')} in gaps longer than ${round2(maxSpan)} s left as no body${BRIDGED_WHEN_SCORED}`,
    );
  return rec;
}

function irregular(rel: Float64Array): boolean {
  if (rel.length < 3) return false;
  const mean = rel[rel.length - 1]! / (rel.length - 1);
  for (let k = 1; k < rel.length; k++) if (Math.abs(rel[k]! - rel[k - 1]! - mean) > 0.1 * mean) return true;
  return false;
}

function copyFrame(src: SourceFrames, from: number, rec: Recording, to: number): void {
  if (!src.present[from]) return;
  const P = JOINT_COUNT * 3;
  rec.positions.set(src.positions.subarray(from * P, from * P + P), to * P);
  rec.confidence.set(src.confidence.subarray(from * JOINT_COUNT, (from + 1) * JOINT_COUNT), to * JOINT_COUNT);
  rec.present[to] = 1;
}

const round2 = (x: number): number => Math.round(x * 100) / 100;

/** SourceFrames for n frames, zeroed (no body anywhere yet). */
export function sourceFrames(n: number): SourceFrames {
  return {
    times: new Float64Array(n),
    present: new Uint8Array(n),
    positions: new Float32Array(n * JOINT_COUNT * 3),
    confidence: new Float32Array(n * JOINT_COUNT),
  };
}
