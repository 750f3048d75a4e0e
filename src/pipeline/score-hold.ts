import { JOINT_COUNT } from '../core/skeleton/joints.js';

/**
 * Peak hold of the autoencoder's per-joint scores: a joint's score is the highest it had over the last
 * `frames` frames (this one included). The autoencoder rates each frame from the 30 frames before it, so
 * the error of a hand at the face fades a few frames after the hand leaves; the hold keeps the joint
 * unsuitable through the way back, which a customer should not see either. The calibration applies the
 * same hold (models/train/reliability.py, `hold_scores`), so thresholds and scores agree. A gap in
 * tracking restarts it, as it restarts the autoencoder's window.
 */
export class ScoreHold {
  private readonly ring: Float32Array;
  private head = 0;
  private count = 0;

  constructor(readonly frames: number) {
    if (!Number.isInteger(frames) || frames < 1) throw new RangeError(`score hold: ${frames} is not a positive whole number of frames`);
    this.ring = new Float32Array(frames * JOINT_COUNT);
  }

  reset(): void {
    this.count = 0;
    this.head = 0;
  }

  /** Replaces `scores` (25) in place by the highest of the last `frames` frames' scores, joint by joint. */
  apply(scores: Float32Array): void {
    if (this.frames === 1) return;
    this.ring.set(scores.subarray(0, JOINT_COUNT), this.head * JOINT_COUNT);
    this.head = (this.head + 1) % this.frames;
    if (this.count < this.frames) this.count++;
    for (let k = 0; k < this.count; k++) {
      const o = k * JOINT_COUNT;
      for (let j = 0; j < JOINT_COUNT; j++) {
        const v = this.ring[o + j]!;
        if (v > scores[j]!) scores[j] = v;
      }
    }
  }
}
