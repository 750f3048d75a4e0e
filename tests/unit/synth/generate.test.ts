import { DEFINED_JOINTS } from '../../../src/core/skeleton/joint-definition.js';
import { describe, expect, it } from 'vitest';
import { boneLengthsOf } from '../../../src/core/features/bone-lengths.js';
import { J, JOINT_COUNT, PARENT, PART_NAMES } from '../../../src/core/skeleton/joints.js';
import { partMask, validateLabelFile } from '../../../src/labels/label-file.js';
import type { SynthResult } from '../../../src/synth/generate.js';
import { generate } from '../../../src/synth/generate.js';
import { SCENARIOS } from '../../../src/synth/scenarios.js';
import { readLabanotation } from '../../../src/training/node/labanotation-files.js';

const at = (p: Float32Array, f: number, j: number): [number, number, number] => {
  const k = (f * JOINT_COUNT + j) * 3;
  return [p[k]!, p[k + 1]!, p[k + 2]!];
};
const dist = (a: number[], b: number[]) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);

/** Frames labelled for `part` (PART_NAMES name). */
function labelled(r: SynthResult, part: string): Uint8Array {
  const m = partMask(r.labels);
  const p = PART_NAMES.indexOf(part as (typeof PART_NAMES)[number]);
  return Uint8Array.from({ length: r.labels.frameCount }, (_, f) => m[f * PART_NAMES.length + p]!);
}

describe('synth: determinism', () => {
  it('same options and seed give the same bytes; another seed does not', () => {
    const a = generate({ scenario: 'day', seconds: 20, seed: 42 });
    const b = generate({ scenario: 'day', seconds: 20, seed: 42 });
    expect(Buffer.from(a.recording.positions.buffer).equals(Buffer.from(b.recording.positions.buffer))).toBe(true);
    expect(Buffer.from(a.recording.confidence.buffer).equals(Buffer.from(b.recording.confidence.buffer))).toBe(true);
    expect([...a.recording.present]).toEqual([...b.recording.present]);
    expect(JSON.stringify(a.labels)).toBe(JSON.stringify(b.labels));
    const c = generate({ scenario: 'day', seconds: 20, seed: 43 });
    expect(Buffer.from(a.recording.positions.buffer).equals(Buffer.from(c.recording.positions.buffer))).toBe(false);
  });

  it('rejects bad options with the field named', () => {
    expect(() => generate({ scenario: 'nope', seconds: 10, seed: 1 })).toThrow(/unknown scenario "nope".*nose-scratch/);
    expect(() => generate({ scenario: 'idle', seconds: -1, seed: 1 })).toThrow(/seconds/);
    expect(() => generate({ scenario: 'idle', seconds: 5, seed: 1.5 })).toThrow(/seed/);
    expect(() => generate({ scenario: 'nose-scratch', seconds: 2, seed: 1 })).toThrow(/too short/);
  });
});

describe('synth: every scenario gives plausible skeletons', () => {
  for (const s of SCENARIOS) {
    it(s.name, () => {
      const seconds = Math.max(16, s.minSeconds + 4);
      const r = generate({ scenario: s.name, seconds, seed: 5, noise: false });
      const { recording: rec, truth } = r;
      const L0 = truth.performer.boneLength;
      const H = truth.performer.height;
      // Aggregated per frame (expect() in the inner loop would dominate the run time).
      let maxBoneError = 0;
      let nonFinite = 0;
      let lowestJoint = Infinity;
      let highestStandingFoot = -Infinity;
      let lowestHead = Infinity;
      let root = [Infinity, -Infinity];
      for (let f = 0; f < rec.frameCount; f++) {
        const pos = rec.positions.subarray(f * 75, (f + 1) * 75);
        for (const v of pos) if (!Number.isFinite(v)) nonFinite++;
        const L = boneLengthsOf(pos);
        for (let j = 1; j < JOINT_COUNT; j++) {
          // The trunk points follow the joint definition (placed from the pelvis and shoulders), so the
          // bones between them and those hanging off them are not the rig's; every limb bone is.
          if (DEFINED_JOINTS.includes(j) || DEFINED_JOINTS.includes(PARENT[j]!)) continue;
          maxBoneError = Math.max(maxBoneError, Math.abs(L[j]! - L0[j]!));
        }
        for (let j = 0; j < JOINT_COUNT; j++) lowestJoint = Math.min(lowestJoint, pos[j * 3 + 1]!);
        highestStandingFoot = Math.max(
          highestStandingFoot,
          Math.min(pos[J.FootLeft * 3 + 1]!, pos[J.FootRight * 3 + 1]!),
        );
        lowestHead = Math.min(lowestHead, pos[J.Head * 3 + 1]!);
        root = [Math.min(root[0]!, pos[1]! / H), Math.max(root[1]!, pos[1]! / H)];
      }
      expect(nonFinite).toBe(0);
      expect(maxBoneError).toBeLessThan(1e-5);
      // The floor is y = 0: one foot is always on it (Foot joints sit ~3.5 cm up), none goes through it.
      expect(highestStandingFoot).toBeLessThan(0.06);
      expect(lowestJoint).toBeGreaterThan(-0.01);
      expect(lowestHead).toBeGreaterThan(0.6 * H);
      // SpineBase about 0.53 of the height above the floor (a little lower in a bow or a crossed stance).
      expect(root[0]).toBeGreaterThan(0.46);
      expect(root[1]).toBeLessThan(0.56);
      expect(rec.present.every((p) => p === 1)).toBe(true);

      const labels = validateLabelFile(JSON.parse(JSON.stringify(r.labels)));
      expect(labels.frameCount).toBe(rec.frameCount);
      const mask = new Uint8Array(rec.frameCount);
      for (const seg of labels.segments) {
        expect(seg.annotator).toBe('synth');
        for (const p of seg.parts ?? []) expect(s.parts).toContain(p);
        mask.fill(1, seg.start, seg.end);
      }
      const positives = mask.reduce((a, b) => a + b, 0);
      if (s.appropriate) expect(positives).toBe(0);
      else {
        // Both classes in every inappropriate run.
        expect(positives).toBeGreaterThan(0.1 * rec.frameCount);
        expect(positives).toBeLessThan(0.85 * rec.frameCount);
      }
    });
  }
});

describe('synth: labels cover exactly the frames a behaviour moves', () => {
  it("outside every behaviour the motion is the idle scenario's; inside a habit the arm has left it", () => {
    for (const scenario of ['nose-scratch', 'arms-crossed', 'cross-legs', 'phone']) {
      const r = generate({ scenario, seconds: 30, seed: 9, noise: false });
      const idle = generate({ scenario: 'idle', seconds: 30, seed: 9, noise: false });
      const busy = new Uint8Array(r.recording.frameCount);
      for (const e of r.truth.events) busy.fill(1, e.startFrame, e.endFrame);
      let compared = 0;
      let worst = 0;
      for (let f = 0; f < r.recording.frameCount; f++) {
        if (busy[f]) continue;
        compared++;
        for (let k = f * 75; k < (f + 1) * 75; k++)
          worst = Math.max(worst, Math.abs(r.recording.positions[k]! - idle.recording.positions[k]!));
      }
      expect(compared).toBeGreaterThan(100);
      expect(worst, scenario).toBeLessThan(1e-6);
      // Each habit's labelled span is its whole excursion: it starts on the first frame it moves
      // the labelled joints and ends on the frame they are back.
      for (const e of r.truth.events.filter((x) => !x.appropriate)) {
        for (const part of e.parts) {
          const m = labelled(r, part);
          const first = m.indexOf(1, Math.max(0, e.startFrame - 2));
          expect(first, `${scenario} ${part}`).toBeGreaterThanOrEqual(e.startFrame);
          const joints = part.endsWith('arm')
            ? [part.startsWith('left') ? J.HandLeft : J.HandRight]
            : part.endsWith('leg')
              ? [J.AnkleLeft, J.AnkleRight]
              : [J.Head];
          const moved = (f: number) =>
            joints.some((j) => dist(at(r.recording.positions, f, j), at(idle.recording.positions, f, j)) > 1e-6);
          // Minimum-jerk easing starts flat: a behaviour that begins a hair before a frame moves it by less than
          // float precision there (the same allowance as for the last frame below).
          expect(moved(first) || moved(first + 1), `${scenario} ${part} frame ${first}`).toBe(true);
          let last = first;
          while (last + 1 < m.length && m[last + 1]) last++;
          // Minimum-jerk easing ends flat, so the very last frame can be within float precision of idle.
          expect(
            moved(last) || moved(last - 1),
            `${scenario} ${part} last frame ${last} of ${e.startFrame}-${e.endFrame}`,
          ).toBe(true);
        }
      }
    }
  });
});

describe('synth: nose scratching', () => {
  for (const hand of ['left', 'right'] as const) {
    it(`brings the ${hand} fingertip within 6 cm of the nose while labelled, and keeps it away otherwise`, () => {
      for (const seed of [1, 2, 3]) {
        const r = generate({ scenario: 'nose-scratch', seconds: 30, seed, noise: false, hand });
        const tip = hand === 'left' ? J.HandTipLeft : J.HandTipRight;
        const other = hand === 'left' ? J.HandTipRight : J.HandTipLeft;
        const arm = labelled(r, `${hand}_arm`);
        const otherArm = labelled(r, `${hand === 'left' ? 'right' : 'left'}_arm`);
        expect(otherArm.every((v) => v === 0)).toBe(true);
        const nose = (f: number) => [r.truth.nose[f * 3]!, r.truth.nose[f * 3 + 1]!, r.truth.nose[f * 3 + 2]!];
        const scratches = r.truth.events.filter((e) => e.kind === 'nose-scratch');
        expect(scratches.length).toBeGreaterThan(0);
        let held = 0;
        for (const e of scratches) {
          expect(e.contact?.side).toBe(hand);
          for (let f = Math.ceil(e.contact!.start * 30); f <= Math.floor(e.contact!.end * 30); f++) {
            expect(arm[f], `frame ${f} labelled`).toBe(1);
            expect(dist(at(r.recording.positions, f, tip), nose(f)), `frame ${f}`).toBeLessThan(0.06);
            held++;
          }
        }
        expect(held).toBeGreaterThan(30);
        for (let f = 0; f < arm.length; f++) {
          if (!arm[f]) expect(dist(at(r.recording.positions, f, tip), nose(f)), `frame ${f}`).toBeGreaterThan(0.15);
          expect(dist(at(r.recording.positions, f, other), nose(f))).toBeGreaterThan(0.15);
        }
      }
    });
  }

  it('every face habit puts the hand on its landmark (within 2.5 cm) during the contact', () => {
    for (const scenario of ['face-touch', 'head-scratch', 'yawn']) {
      for (const seed of [1, 2]) {
        const r = generate({ scenario, seconds: 30, seed, noise: false });
        let n = 0;
        for (const e of r.truth.events.filter((x) => x.contact)) {
          const c = e.contact!;
          const j =
            c.side === 'left'
              ? c.effector === 'tip'
                ? J.HandTipLeft
                : J.HandLeft
              : c.effector === 'tip'
                ? J.HandTipRight
                : J.HandRight;
          for (let f = Math.ceil(c.start * 30); f <= Math.floor(c.end * 30); f++) {
            const t = [r.truth.touch[f * 3]!, r.truth.touch[f * 3 + 1]!, r.truth.touch[f * 3 + 2]!];
            expect(dist(at(r.recording.positions, f, j), t), `${scenario} ${e.note} frame ${f}`).toBeLessThan(0.025);
            n++;
          }
        }
        expect(n).toBeGreaterThan(20);
      }
    }
  });
});

describe('synth: crossing the legs', () => {
  it('crosses the ankles over while labelled and not otherwise', () => {
    for (const seed of [1, 2, 3, 4]) {
      const r = generate({ scenario: 'cross-legs', seconds: 30, seed, noise: false });
      const legs = labelled(r, 'left_leg');
      expect([...legs]).toEqual([...labelled(r, 'right_leg')]);
      const p = r.recording.positions;
      // Lateral axis of the body from the hips: the left ankle should be on the left (+) unless crossed.
      const side = (f: number) => {
        const hl = at(p, f, J.HipLeft),
          hr = at(p, f, J.HipRight);
        const ax = [hl[0] - hr[0], hl[2] - hr[2]];
        const al = at(p, f, J.AnkleLeft),
          ar = at(p, f, J.AnkleRight);
        return (al[0] - ar[0]) * ax[0]! + (al[2] - ar[2]) * ax[1]!;
      };
      for (const e of r.truth.events.filter((x) => x.kind === 'cross-legs')) {
        let crossed = 0;
        const a = e.startFrame + Math.round(0.4 * (e.endFrame - e.startFrame));
        const b = e.startFrame + Math.round(0.6 * (e.endFrame - e.startFrame));
        for (let f = a; f < b; f++) if (side(f) < 0) crossed++;
        expect(crossed, `seed ${seed}`).toBe(b - a);
      }
      for (let f = 0; f < legs.length; f++) if (!legs[f]) expect(side(f), `frame ${f}`).toBeGreaterThan(0);
    }
  });
});

describe('synth: sensor', () => {
  it('noise options change the output but never the motion', () => {
    const base = { scenario: 'arms-crossed', seconds: 60, seed: 3, distance: 3.2 } as const;
    const exact = generate({ ...base, noise: false });
    const noisy = generate(base);
    const jitterOnly = generate({ ...base, noise: { inferred: false, flicker: false, dropouts: false } });
    expect(Buffer.from(exact.truth.clean.buffer).equals(Buffer.from(noisy.truth.clean.buffer))).toBe(true);
    expect(Buffer.from(exact.recording.positions.buffer).equals(Buffer.from(exact.truth.clean.buffer))).toBe(true);
    expect(Buffer.from(noisy.recording.positions.buffer).equals(Buffer.from(exact.recording.positions.buffer))).toBe(
      false,
    );
    expect(JSON.stringify(noisy.labels)).toBe(JSON.stringify(exact.labels));
    // Exact: all tracked. Noisy: inferred joints (crossed arms hide the hands), dropouts.
    expect(exact.recording.confidence.every((c) => c === 1)).toBe(true);
    expect(noisy.recording.confidence.some((c) => c === 0.5)).toBe(true);
    expect(noisy.recording.present.some((p) => p === 0)).toBe(true);
    expect(jitterOnly.recording.present.every((p) => p === 1)).toBe(true);
    expect(jitterOnly.recording.confidence.every((c) => c === 1)).toBe(true);
    // Hands hidden behind the crossed arms are inferred far more often than when the arms are down.
    const hands = [J.HandLeft, J.HandRight, J.HandTipLeft, J.HandTipRight];
    const arms = labelled(exact, 'left_arm');
    let inHold = 0,
      inHoldN = 0,
      rest = 0,
      restN = 0;
    for (let f = 0; f < arms.length; f++) {
      if (!noisy.recording.present[f]) continue;
      for (const j of hands) {
        const low = noisy.recording.confidence[f * JOINT_COUNT + j]! < 1 ? 1 : 0;
        if (arms[f]) {
          inHold += low;
          inHoldN++;
        } else {
          rest += low;
          restN++;
        }
      }
    }
    expect(inHold / inHoldN).toBeGreaterThan(2 * (rest / restN));
  });

  it('jitter grows with distance', () => {
    const spread = (distance: number) => {
      const a = generate({
        scenario: 'idle',
        seconds: 20,
        seed: 8,
        distance,
        noise: { inferred: false, flicker: false, dropouts: false },
      });
      let s = 0;
      for (let k = 0; k < a.recording.positions.length; k++) s += (a.recording.positions[k]! - a.truth.clean[k]!) ** 2;
      return Math.sqrt(s / a.recording.positions.length);
    };
    const near = spread(1.5);
    const far = spread(3.5);
    expect(near).toBeGreaterThan(0.0004);
    expect(near).toBeLessThan(0.004);
    expect(far).toBeGreaterThan(2 * near);
  });

  it('jitter matches the real Kinect v2 recordings (median second difference per joint group)', () => {
    // Frame-to-frame roughness: |p(t) - (p(t-1) + p(t+1)) / 2|, median over frames and the group's joints.
    const roughness = (rec: { frameCount: number; positions: Float32Array; present: Uint8Array }, joints: number[]) => {
      const v: number[] = [];
      for (let f = 1; f + 1 < rec.frameCount; f++) {
        if (!rec.present[f - 1] || !rec.present[f] || !rec.present[f + 1]) continue;
        for (const j of joints) {
          let q = 0;
          for (let a = 0; a < 3; a++) {
            const k = j * 3 + a;
            q +=
              (rec.positions[f * 75 + k]! -
                (rec.positions[(f - 1) * 75 + k]! + rec.positions[(f + 1) * 75 + k]!) / 2) **
              2;
          }
          v.push(Math.sqrt(q));
        }
      }
      v.sort((a, b) => a - b);
      return v[v.length >> 1]!;
    };
    const groups: Record<string, number[]> = {
      trunk: [J.SpineBase, J.SpineMid, J.SpineShoulder, J.Neck, J.Head, J.HipLeft, J.HipRight],
      hands: [J.HandLeft, J.HandRight],
      tips: [J.HandTipLeft, J.HandTipRight],
      thumbs: [J.ThumbLeft, J.ThumbRight],
    };
    const real = readLabanotation('KinectReader_sample_joints.csv');
    const synth = generate({
      scenario: 'idle',
      seconds: 20,
      seed: 8,
      distance: 2.5,
      noise: { flicker: false, dropouts: false },
    }).recording;
    for (const [name, joints] of Object.entries(groups)) {
      const r = roughness(real, joints);
      const g = roughness(synth, joints);
      expect(g, name).toBeGreaterThan(r / 2.5);
      expect(g, name).toBeLessThan(r * 2.5);
    }
  });

  it('places the performer 1.5-3.5 m from the camera, turned up to 35 degrees, heights 1.50-1.95 m', () => {
    for (let seed = 0; seed < 30; seed++) {
      const { truth } = generate({ scenario: 'idle', seconds: 1, seed });
      expect(truth.placement.distance).toBeGreaterThanOrEqual(1.5);
      expect(truth.placement.distance).toBeLessThanOrEqual(3.5);
      expect(Math.abs(truth.placement.yaw)).toBeLessThanOrEqual((35 * Math.PI) / 180);
      expect(truth.performer.height).toBeGreaterThanOrEqual(1.5);
      expect(truth.performer.height).toBeLessThanOrEqual(1.95);
    }
  });
});

describe('synth: free gestures', () => {
  it('move the arms widely but never hold a hand at the face or head', () => {
    let gestureFrames = 0;
    let near = 0;
    let longestNear = 0;
    let highest = -Infinity;
    for (const seed of [1, 2, 3, 4, 5, 6]) {
      const r = generate({ scenario: 'gesture', seconds: 40, seed, noise: false });
      const c = r.truth.clean;
      for (const e of r.truth.events) {
        expect(e.kind).toBe('gesture');
        expect(e.appropriate).toBe(true);
        let run = 0;
        for (let f = e.startFrame; f < e.endFrame; f++) {
          gestureFrames++;
          const head = at(c, f, J.Head);
          let close = false;
          for (const h of [J.HandLeft, J.HandRight, J.HandTipLeft, J.HandTipRight]) {
            // A nose scratch holds the fingertip about 10 cm from the head joint; a wave beside the head is ~27 cm.
            if (dist(at(c, f, h), head) < 0.17) close = true;
            highest = Math.max(highest, at(c, f, h)[1] - at(c, f, J.SpineShoulder)[1]);
          }
          run = close ? run + 1 : 0;
          if (close) near++;
          longestNear = Math.max(longestNear, run);
        }
      }
      expect(r.labels.segments).toEqual([]);
    }
    expect(gestureFrames).toBeGreaterThan(2000);
    // Moving from one pose to the next may sweep past the head for a frame or two, never stay there.
    expect(near / gestureFrames).toBeLessThan(0.005);
    expect(longestNear).toBeLessThanOrEqual(3);
    // ... and the hands do get up to shoulder height and above (the variety is the point).
    expect(highest).toBeGreaterThan(0.1);
  });
});
