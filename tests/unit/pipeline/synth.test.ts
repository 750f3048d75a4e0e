import { describe, expect, it } from 'vitest';
import type { Recording } from '../../../src/core/recording/recording.js';
import { JOINT_COUNT, PART_NAMES } from '../../../src/core/skeleton/joints.js';
import { BaselineScorer } from '../../../src/pipeline/baseline.js';
import { PartFlagger } from '../../../src/pipeline/flags.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';
import { generate } from '../../../src/synth/generate.js';
import { injectElbowFlip } from './pipeline-fixtures.js';

/** The baseline method's part flags (rules -> hysteresis and dwell) per frame, as the pipeline runs them. */
function baselineParts(rec: Recording): Uint8Array[] {
  const b = new BaselineScorer(rec.fps);
  const flags = new PartFlagger();
  const scores = new Float64Array(JOINT_COUNT);
  const out: Uint8Array[] = [];
  for (let i = 0; i < rec.frameCount; i++) {
    if (rec.present[i]) {
      b.score(rec.positions.subarray(i * 75, (i + 1) * 75), rec.confidence.subarray(i * 25, (i + 1) * 25), scores);
      flags.update(null, scores, DEFAULT_SETTINGS);
    } else {
      b.resetMotion();
      flags.reset();
    }
    out.push(flags.state.slice());
  }
  return out;
}

const WELL_TRACKED = { inferred: false, flicker: false, dropouts: false } as const;

describe('baseline on generated motion', () => {
  for (const seed of [1, 2, 3]) {
    it(`does not flag a well-tracked nose scratch (seed ${seed})`, () => {
      for (const noise of [false, WELL_TRACKED]) {
        const { recording, truth } = generate({ scenario: 'nose-scratch', seconds: 30, seed, noise });
        const parts = baselineParts(recording);
        const scratches = truth.events.filter((e) => e.kind === 'nose-scratch' && e.contact);
        expect(scratches.length).toBeGreaterThan(0);
        let contact = 0;
        let flagged = 0;
        for (const e of scratches) {
          const arm = PART_NAMES.indexOf(e.contact!.side === 'left' ? 'left_arm' : 'right_arm');
          for (let i = Math.ceil(e.contact!.start * 30); i < e.contact!.end * 30; i++) {
            contact++;
            if (parts[i]![arm]) flagged++;
          }
        }
        // Exact motion: never. With the sensor's jitter: almost never (a hand-joint wobble over a limit).
        if (noise === false) expect(flagged).toBe(0);
        else expect(flagged / contact).toBeLessThan(0.05);
      }
    });
  }

  it('flags an elbow flip injected into generated motion, on that arm only', () => {
    const { recording, truth } = generate({
      scenario: 'guide',
      seconds: 20,
      seed: 4,
      noise: WELL_TRACKED,
      hand: 'right',
    });
    const g = truth.events.find((e) => e.kind === 'guide')!;
    // Flip in the middle of the gesture, while the forearm is held out.
    const mid = Math.round(((g.start + g.end) / 2) * 30);
    injectElbowFlip(recording, mid - 10, mid + 10, 'Right');
    const parts = baselineParts(recording);
    const ra = PART_NAMES.indexOf('right_arm');
    for (let i = mid - 10; i < mid + 10; i++) expect(parts[i]![ra], `frame ${i}`).not.toBe(0);
    const left = PART_NAMES.indexOf('left_arm');
    expect(parts.slice(mid - 10, mid + 10).every((p) => p[left] === 0)).toBe(true);
  });
});
