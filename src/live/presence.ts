/**
 * Whether the person is still there, from the pose estimates. One estimate that finds nobody is not a
 * person who left: MediaPipe misses a frame now and then (a blurred arm, a turn), and on a busy machine
 * an estimate can take a second or more. The rule:
 *
 *   The person counts as present from the first estimate that finds a body until BOTH
 *     - at least `misses` estimates in a row have found nobody, AND
 *     - at least `seconds` have passed since the last estimate that found a body
 *   (whichever comes later). While the camera sends nothing at all (no estimate to count), only the
 *   time counts: `seconds` after the last body seen.
 *
 * Meanwhile the estimates that found nobody are held: the worker feeds them to nothing, so the
 * resampler moves the avatar from the last body seen to the next one (as across a stall in pose
 * estimation) and the pipeline never sees a "nobody" frame. Pure: times come from the caller (seconds,
 * any clock that only goes forward).
 */
export interface PresenceRule {
  /** Estimates in a row that find nobody before the person may count as gone. */
  misses: number;
  /** Seconds since the last body seen before the person may count as gone. */
  seconds: number;
}

/** 4 estimates and 1 s: a few missed frames at 15-30 fps, or one or two slow estimates, never idle. */
export const PRESENCE_RULE: PresenceRule = { misses: 4, seconds: 1 };

/**
 * 'person': this estimate found a body; 'hold': it found nobody, but the person still counts as present
 * (skip it); 'gone': nobody (the pipeline gets an empty frame: idle motion).
 */
export type PresenceVerdict = 'person' | 'hold' | 'gone';

export class PresenceHold {
  private readonly rule: PresenceRule;
  private present = false;
  private lastSeen = Number.NEGATIVE_INFINITY;
  private missed = 0;

  constructor(rule: Partial<PresenceRule> = {}) {
    this.rule = { ...PRESENCE_RULE, ...rule };
  }

  /** The person counts as present (what the display says). */
  get person(): boolean {
    return this.present;
  }

  /** An estimate of the frame taken at `time` (s) finished; `found`: it found a body. */
  estimate(time: number, found: boolean): PresenceVerdict {
    if (found) {
      this.present = true;
      this.missed = 0;
      this.lastSeen = Math.max(this.lastSeen, time);
      return 'person';
    }
    this.missed++;
    if (this.present && (this.missed < this.rule.misses || time - this.lastSeen < this.rule.seconds)) return 'hold';
    this.present = false;
    return 'gone';
  }

  /** No estimate came for a while (camera silent); `time` is now (s). */
  silence(time: number): Exclude<PresenceVerdict, 'person'> {
    if (this.present && time - this.lastSeen < this.rule.seconds) return 'hold';
    this.present = false;
    return 'gone';
  }

  /** A new camera session: nobody yet. */
  reset(): void {
    this.present = false;
    this.lastSeen = Number.NEGATIVE_INFINITY;
    this.missed = 0;
  }
}
