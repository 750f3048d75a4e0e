import { describe, expect, it } from 'vitest';
import { FEATURE_SIZE, J, JOINT_COUNT } from '../../../src/core/index.js';
import type { PreparedFrame } from '../../../src/pipeline/input-check.js';
import { STEP_IN_HOLD_FRAMES, StepInHold } from '../../../src/pipeline/step-in-hold.js';

/** A tracked frame whose features are all `v`, the joints in `guessed` only inferred (confidence 0.5). */
function frame(v: number, guessed: readonly number[] = []): PreparedFrame {
  const confidence = new Float32Array(JOINT_COUNT).fill(1);
  for (const j of guessed) confidence[j] = 0.5;
  return {
    features: new Float32Array(FEATURE_SIZE).fill(v),
    root: { position: [0, 0, 0], heading: 0 },
    positions: new Float32Array(FEATURE_SIZE),
    confidence,
  };
}
const shown = new Float64Array(FEATURE_SIZE).fill(0.25);
const wrist = (f: ArrayLike<number>): number[] => [0, 1, 2].map((a) => f[J.WristRight * 3 + a]!);

describe('StepInHold: a joint guessed as someone steps in keeps what the idle motion showed', () => {
  it('holds the guessed joint (and the bone it ends) at the shown rotation, and lets go once measured', () => {
    const h = new StepInHold();
    h.reset();
    const first = h.apply(frame(1, [J.WristRight]), shown);
    // The wrist's rotation and the hand's (its bone starts at the wrist) rest on the guess.
    expect(wrist(first)).toEqual([0.25, 0.25, 0.25]);
    expect(first[J.HandRight * 3]).toBe(0.25);
    expect(first[J.ElbowRight * 3]).toBe(1);
    expect(Array.from(h.released).some((r) => r)).toBe(false);
    // Still guessed: still held.
    expect(wrist(h.apply(frame(2, [J.WristRight]), shown))).toEqual([0.25, 0.25, 0.25]);
    // Measured: the input, and marked for a blend from what was shown.
    const back = h.apply(frame(3), shown);
    expect(wrist(back)).toEqual([3, 3, 3]);
    expect(h.released[J.WristRight]).toBe(1);
    expect(h.released[J.HandRight]).toBe(1);
    expect(h.released[J.ElbowRight]).toBe(0);
    h.apply(frame(4), shown);
    expect(h.released[J.WristRight]).toBe(0);
  });

  it('holds no longer than STEP_IN_HOLD_FRAMES: a lasting guess is the sensor’s estimate of a hidden limb', () => {
    const h = new StepInHold();
    h.reset();
    const held: number[] = [];
    for (let t = 0; t < STEP_IN_HOLD_FRAMES + 3; t++)
      held.push(h.apply(frame(1, [J.WristRight]), shown)[J.WristRight * 3]!);
    expect(held.slice(0, STEP_IN_HOLD_FRAMES)).toEqual(Array(STEP_IN_HOLD_FRAMES).fill(0.25));
    expect(held.slice(STEP_IN_HOLD_FRAMES)).toEqual([1, 1, 1]);
  });

  it('holds nothing mid-session, nor before anything was shown', () => {
    const h = new StepInHold();
    h.reset();
    h.apply(frame(1), shown);
    expect(wrist(h.apply(frame(2, [J.WristRight]), shown))).toEqual([2, 2, 2]);
    const fresh = new StepInHold();
    expect(wrist(fresh.apply(frame(1, [J.WristRight]), null))).toEqual([1, 1, 1]);
  });

  it('returns each frame in its own buffer, so the frame before stays as it was', () => {
    const h = new StepInHold();
    const a = h.apply(frame(1), shown);
    const b = h.apply(frame(2), shown);
    expect(a[0]).toBe(1);
    expect(b[0]).toBe(2);
  });
});
