import { DecorumError } from '../core/index.js';

/**
 * Blending for a live display, where the input is a webcam's pose estimates and people come and go.
 * Off (recordings, the CLI) the pipeline's blends are never faster than the motions they join and its
 * live joints are the input exactly. On:
 * - a live joint whose input turns more than `inputJump` (rad) in one frame has jumped (a tracking
 *   glitch): it is inertialized like a switch of source, so the shown joint never jumps with the
 *   tracking; scores and flags still see the raw input;
 * - the blends at a presence edge (someone steps in, or leaves for the idle motion) and out of a jump
 *   are timed: they may go as fast as their offset / `frames` per frame, so they end in about `frames`
 *   frames even when the person and the idle motion stand still (the motions' own speed would take
 *   seconds).
 */
export interface LiveBlend {
  inputJump: number;
  frames: number;
}

/**
 * The live view's blending. inputJump 0.35 rad a frame (10.5 rad/s) is faster than a person at a store
 * counter turns a joint; webcam pose estimation jumps by more (a wrist flipped from one estimate to the
 * next, the first estimates of someone stepping in half out of view, a held estimate catching up after
 * a stall). 15 frames: a step-in blend takes about half a second; a full turn (pi) then moves at most
 * 0.21 rad a frame, under inputJump.
 */
export const LIVE_BLEND: Readonly<LiveBlend> = Object.freeze({ inputJump: 0.35, frames: 15 });

/** A copy of the option, checked (null: off). */
export function checkLiveBlend(b: LiveBlend | undefined): LiveBlend | null {
  if (b === undefined) return null;
  if (!(b.inputJump > 0))
    throw new DecorumError('must be a positive number of radians per frame', { field: 'liveBlend.inputJump' });
  if (!(b.frames >= 1)) throw new DecorumError('must be at least 1', { field: 'liveBlend.frames' });
  return { inputJump: b.inputJump, frames: b.frames };
}
