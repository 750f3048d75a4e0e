import type { Random, Vec3 } from '../core/index.js';
import { clamp } from './curves.js';
import type { Performer } from './performer.js';
import type { Side } from './rig.js';

/** What a behaviour factory knows when it is placed in a timeline. */
export interface PlanCtx {
  rng: Random;
  performer: Performer;
  /** Forces the hand of one-handed behaviours (otherwise the dominant hand, mostly). */
  hand?: Side;
  /** Lateral offset the steps so far have moved the performer (steps head back towards the middle). */
  stanceX: number;
  /** Longest the behaviour may last, seconds (holds shrink to fit). */
  budget: number;
}

/** Phase durations a caller may fix (the built-in sample does, to land a behaviour at set times). */
export interface Timing {
  /** Seconds from rest to the held pose. */
  reach?: number;
  /** Seconds held. */
  hold?: number;
  /** Seconds back to rest. */
  back?: number;
}

/** A duration for a typical person, scaled by the performer's speed with a little per-instance spread. */
export function dur(ctx: PlanCtx, seconds: number): number {
  return (seconds / ctx.performer.speed) * ctx.rng.uniform(0.87, 1.15);
}

/** The hand for a one-handed behaviour: forced, else the dominant one about 3 times in 4. */
export function pickHand(ctx: PlanCtx): Side {
  if (ctx.hand !== undefined) return ctx.hand;
  const dominant: Side = ctx.performer.handedness === 'left' ? 0 : 1;
  return ctx.rng.chance(0.74) ? dominant : ((1 - dominant) as Side);
}

/**
 * Reach / hold / back durations that fit the budget: fixed ones are taken as given, the hold shrinks
 * first, then the moves (never below 60%). Returns null when even that does not fit.
 */
export function phases(
  ctx: PlanCtx,
  typical: { reach: number; hold: [number, number]; back: number; minHold: number },
  fixed: Timing = {},
): { reach: number; hold: number; back: number } | null {
  let reach = fixed.reach ?? dur(ctx, typical.reach);
  let back = fixed.back ?? dur(ctx, typical.back);
  let hold = fixed.hold ?? ctx.rng.uniform(typical.hold[0], typical.hold[1]) / Math.sqrt(ctx.performer.speed);
  const total = () => reach + hold + back;
  if (total() > ctx.budget && fixed.hold === undefined) hold = Math.max(typical.minHold, ctx.budget - reach - back);
  if (total() > ctx.budget && fixed.reach === undefined && fixed.back === undefined) {
    const k = clamp((ctx.budget - hold) / (reach + back), 0.6, 1);
    reach *= k;
    back *= k;
  }
  if (total() > ctx.budget + 1e-9) return null;
  return { reach, hold, back };
}

/** Mirrors an offset authored for the left side onto `side` (x flips for the right). */
export const mir = (v: Vec3, m: number): Vec3 => [v[0] * m, v[1], v[2]];

export const DEG = Math.PI / 180;
