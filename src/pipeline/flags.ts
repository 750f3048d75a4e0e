import { JOINT_COUNT, PART_COUNT, PART_JOINTS, PART_NAMES } from '../core/index.js';
import { LIMB_ROOTS } from './compose.js';

/** Which method raised a flag (bits; the app's score track uses the same values). */
export const FLAG_PROPOSED = 1;
export const FLAG_BASELINE = 2;
/**
 * Not a method: a part replaced for the sensor's guess, both legs while it would bring them together and
 * what is shown is nearly crossed (legs-guard.ts), an arm while the guess as shown would be flagged
 * (shown-guard.ts). Only a part's bits carry it, never a joint's.
 */
export const FLAG_GUESS = 4;
/** The methods' bits: a part these hold is flagged by a detector, not only replaced for a guess. */
export const FLAG_METHODS = FLAG_PROPOSED | FLAG_BASELINE;

/**
 * A limb root (the pelvis or clavicle bone: HipLeft, HipRight, ShoulderLeft, ShoulderRight) flags nothing.
 * A replaced limb keeps the operator's own limb root (compose.ts LimbRoots), so replacing the limb for it
 * cannot change what was scored, and only swaps the rest of the limb for no reason. The pelvis bone is
 * read in the body frame, whose up is the spine: a lean of the upper body turns it, and during a nose
 * scratch the hips' scores flagged both legs, whose replacement slid a foot 408 mm (validation 200026).
 * Their scores are still computed and shown.
 */
const FLAGS_NOTHING: ReadonlySet<number> = new Set(LIMB_ROOTS.map((r) => r.root));
/** Whether joint j's score can flag its part (every evaluation's frame score reads the same joints). */
export const flagsItsPart = (j: number): boolean => !FLAGS_NOTHING.has(j);
/** Per part, the joints whose scores flag it. */
const PART_JOINT_LIST: readonly (readonly number[])[] = PART_NAMES.map((p) =>
  PART_JOINTS[p].filter((j) => !FLAGS_NOTHING.has(j)),
);

export interface FlagSettings {
  hysteresisEnter: number;
  hysteresisExit: number;
  minDwellFrames: number;
}

/**
 * Scores -> flagged joints -> flagged parts, exactly:
 * - a joint is flagged by a method when its score / threshold >= enter (never a limb root: FLAGS_NOTHING);
 * - a live part becomes flagged when any of its joints is flagged by a method in use, once it has been
 *   live for at least minDwell frames;
 * - a flagged part becomes live when every joint's score / threshold is below exit for every method in
 *   use, once it has been flagged for at least minDwell frames.
 * A part remembers which methods hold it: those at or over enter when it was flagged, then those still at
 * or over exit (unchanged while only the dwell holds it).
 */
export class PartFlagger {
  /** Per part: 0 = live, else FLAG_* bits of the methods holding it. */
  readonly state = new Uint8Array(PART_COUNT);
  /** Per part: 1 when it became flagged on the last update. */
  readonly entered = new Uint8Array(PART_COUNT);
  /** Per joint: FLAG_* bits of the methods flagging it on the last update. */
  readonly jointFlags = new Uint8Array(JOINT_COUNT);
  private readonly dwell = new Int32Array(PART_COUNT);

  constructor() {
    this.reset();
  }

  /** Everything live, free to change at once (a new performer or the return of one). */
  reset(): void {
    this.state.fill(0);
    this.entered.fill(0);
    this.jointFlags.fill(0);
    this.dwell.fill(1 << 30);
  }

  /**
   * ratios: score / threshold per joint for each method in use (null = method not in use).
   */
  update(proposed: ArrayLike<number> | null, baseline: ArrayLike<number> | null, s: FlagSettings): void {
    const enter = s.hysteresisEnter;
    const exit = s.hysteresisExit;
    for (let j = 0; j < JOINT_COUNT; j++) {
      let bits = 0;
      if (FLAGS_NOTHING.has(j)) {
        this.jointFlags[j] = 0;
        continue;
      }
      if (proposed && proposed[j]! >= enter) bits |= FLAG_PROPOSED;
      if (baseline && baseline[j]! >= enter) bits |= FLAG_BASELINE;
      this.jointFlags[j] = bits;
    }
    for (let p = 0; p < PART_COUNT; p++) {
      const joints = PART_JOINT_LIST[p]!;
      let over = 0; // methods at or over enter
      let held = 0; // methods at or over exit
      for (const j of joints) {
        over |= this.jointFlags[j]!;
        if (proposed && proposed[j]! >= exit) held |= FLAG_PROPOSED;
        if (baseline && baseline[j]! >= exit) held |= FLAG_BASELINE;
      }
      this.entered[p] = 0;
      const canChange = this.dwell[p]! >= s.minDwellFrames;
      if (this.state[p] === 0) {
        if (over && canChange) {
          this.state[p] = over;
          this.entered[p] = 1;
          this.dwell[p] = 0;
        }
      } else if (!held && canChange) {
        this.state[p] = 0;
        this.dwell[p] = 0;
      } else if (held) {
        this.state[p] = held;
      }
      this.dwell[p] = Math.min(1 << 30, this.dwell[p]! + 1);
    }
  }

  anyFlagged(): boolean {
    return this.state.some((b) => b !== 0);
  }

  allFlagged(): boolean {
    return this.state.every((b) => b !== 0);
  }
}

/**
 * What holds a replaced part (its FLAG_* bits, not 0): 'proposed' | 'baseline' | 'both' for the methods
 * flagging it, whether or not the guess holds it too; 'guess' for the sensor's guess alone.
 */
export function methodsOf(bits: number): 'proposed' | 'baseline' | 'both' | 'guess' {
  const m = bits & FLAG_METHODS;
  if (m === FLAG_METHODS) return 'both';
  if (m === FLAG_BASELINE) return 'baseline';
  return m === FLAG_PROPOSED ? 'proposed' : 'guess';
}
