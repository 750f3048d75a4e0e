import { FEATURE_SIZE, J, PART_COUNT, PART_NAMES } from '../../core/index.js';
import type { InputTrack, OutputTrack } from './tracks.js';

/**
 * "Calm, not a new gesture": while an arm is replaced, how far its hand rises and how fast it moves,
 * against the operator's own motion of the seconds before the replacement began. Heights and speeds are
 * of the hand relative to SpineBase, so a bow or a step does not count as the hand's doing.
 */

/** Seconds of the operator's motion before a replacement that it is compared with. */
export const CALM_BEFORE_S = 3;
/** Hand speed (m/s) under which the operator counts as still: speeds are compared with at least this. */
export const CALM_MIN_SPEED = 0.2;

export interface CalmEpisode {
  part: 'left_arm' | 'right_arm';
  /** First and last frame of the replacement. */
  start: number;
  end: number;
  /** How much higher (m) the shown hand rose than the operator's did in the seconds before (0: not higher). */
  handRiseM: number;
  /** The shown hand's peak speed over the operator's peak of the seconds before (at least CALM_MIN_SPEED). */
  speedRatio: number;
  /** Frame of the shown hand's peak speed. */
  peakFrame: number;
}

const ARMS = [
  { part: 'left_arm', hand: J.HandLeft },
  { part: 'right_arm', hand: J.HandRight },
] as const;

/** Every run of frames where an arm follows a segment while someone is tracked, judged for calm. */
export function calmEpisodes(input: InputTrack, out: OutputTrack): CalmEpisode[] {
  const episodes: CalmEpisode[] = [];
  const before = Math.round(CALM_BEFORE_S * out.fps);
  for (const { part, hand } of ARMS) {
    const q = PART_NAMES.indexOf(part);
    let t = 0;
    while (t < out.frames) {
      if (!replacedLive(out, t, q)) {
        t++;
        continue;
      }
      const start = t;
      while (t < out.frames && replacedLive(out, t, q)) t++;
      const end = t - 1;
      const op = handMotion(input.positions, input.present, hand, Math.max(0, start - before), start - 1, out.fps);
      const shown = handMotion(out.positions, null, hand, start, end, out.fps);
      episodes.push({
        part,
        start,
        end,
        handRiseM: op.frames ? Math.max(0, shown.rise - op.rise) : 0,
        speedRatio: shown.peakSpeed / Math.max(CALM_MIN_SPEED, op.peakSpeed),
        peakFrame: shown.peakFrame,
      });
    }
  }
  return episodes.sort((a, b) => a.start - b.start || a.part.localeCompare(b.part));
}

function replacedLive(out: OutputTrack, t: number, q: number): boolean {
  return out.present[t] === 1 && out.idle[t] === 0 && out.replaced[t * PART_COUNT + q] === 1;
}

/**
 * Over frames [from, to] (those present, when a mask is given): the hand's highest point above SpineBase
 * (m) and its peak speed relative to SpineBase (m/s, between consecutive frames both there).
 */
export function handMotion(
  pos: ArrayLike<number>,
  present: ArrayLike<number> | null,
  hand: number,
  from: number,
  to: number,
  fps: number,
): { rise: number; peakSpeed: number; peakFrame: number; frames: number } {
  let rise = -Infinity;
  let peakSpeed = 0;
  let peakFrame = -1;
  let frames = 0;
  const rel = (t: number, a: number): number => pos[t * FEATURE_SIZE + hand * 3 + a]! - pos[t * FEATURE_SIZE + a]!;
  for (let t = from; t <= to; t++) {
    if (present && !present[t]) continue;
    frames++;
    rise = Math.max(rise, rel(t, 1));
    if (t > from && (!present || present[t - 1])) {
      const v = Math.hypot(rel(t, 0) - rel(t - 1, 0), rel(t, 1) - rel(t - 1, 1), rel(t, 2) - rel(t - 1, 2)) * fps;
      if (v > peakSpeed) {
        peakSpeed = v;
        peakFrame = t;
      }
    }
  }
  return { rise, peakSpeed, peakFrame, frames };
}
