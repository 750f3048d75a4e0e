import { describe, expect, it } from 'vitest';
import {
  FACE_PROXIMITY_CHANNELS,
  faceProximity,
  faceProximityRows,
} from '../../../../src/core/features/face-proximity.js';
import { generate } from '../../../../src/synth/generate.js';
import { mirrorRecording } from '../../../../src/training/dataset-plan.js';
import { recordingFeatures } from '../../../../src/training/recording-features.js';

describe("face proximity (the reliability model's second input)", () => {
  it('is high while a hand scratches the nose and near zero with the hands at rest', () => {
    const r = generate({ scenario: 'nose-scratch', seconds: 30, seed: 4, noise: false, hand: 'right' });
    const rows = recordingFeatures(r.recording);
    const prox = faceProximityRows(rows.features, rows.frames);
    expect(r.truth.events.some((e) => e.kind === 'nose-scratch')).toBe(true);
    const moving = new Uint8Array(rows.frames);
    for (const e of r.truth.events) moving.fill(1, e.startFrame, e.endFrame);
    // truth.touch holds the touched point on the face while the fingertip is on it, NaN otherwise
    const inContact = (f: number) => !Number.isNaN(r.truth.touch[f * 3]!);
    let held = 0;
    let heldHigh = 0;
    let rest = 0;
    let restHigh = 0;
    for (let f = 0; f < rows.frames; f++) {
      const right = prox[f * FACE_PROXIMITY_CHANNELS + 1]!;
      if (inContact(f)) {
        held++;
        if (right > 0.3) heldHigh++;
      } else if (!moving[f]) {
        rest++;
        if (Math.max(right, prox[f * FACE_PROXIMITY_CHANNELS]!) > 0.01) restHigh++;
      }
    }
    expect(held).toBeGreaterThan(30);
    expect(heldHigh / held).toBeGreaterThan(0.95);
    expect(rest).toBeGreaterThan(100);
    expect(restHigh).toBe(0);
  });

  it('swaps its channels for the mirror image and reads a pose at any offset', () => {
    const r = generate({ scenario: 'face-touch', seconds: 20, seed: 2, noise: false });
    const a = recordingFeatures(r.recording);
    const b = recordingFeatures(mirrorRecording(r.recording));
    const pa = faceProximityRows(a.features, a.frames);
    const pb = faceProximityRows(b.features, b.frames);
    let worst = 0;
    for (let f = 0; f < a.frames; f++) {
      worst = Math.max(worst, Math.abs(pa[f * 2]! - pb[f * 2 + 1]!), Math.abs(pa[f * 2 + 1]! - pb[f * 2]!));
    }
    expect(worst).toBeLessThan(1e-4);
    const one = new Float64Array(2);
    faceProximity(Array.from(a.features), 75 * 7, one, 0);
    expect(one[0]).toBeCloseTo(pa[14]!, 6);
    expect(one[1]).toBeCloseTo(pa[15]!, 6);
  });
});
