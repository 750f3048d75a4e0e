import { describe, expect, it } from 'vitest';
import {
  CONTACT_CHANNELS,
  contactChannelRows,
  contactChannels,
} from '../../../../src/core/features/contact-channels.js';
import { faceProximityRows } from '../../../../src/core/features/face-proximity.js';
import { decodePose, encodePose } from '../../../../src/core/features/pose-features.js';
import { FEATURE_SIZE, J } from '../../../../src/core/skeleton/joints.js';
import { DEFAULT_BONE_LENGTH } from '../../../../src/core/skeleton/rest.js';
import { generate } from '../../../../src/synth/generate.js';
import { mirrorRecording } from '../../../../src/training/dataset-plan.js';
import { recordingFeatures } from '../../../../src/training/recording-features.js';

const C = CONTACT_CHANNELS;

/** Channel values of a generated recording, split into the middle of its labelled events and the rest. */
function channelsOf(scenario: string, seed: number): { during: Float32Array[]; calm: Float32Array[] } {
  const r = generate({ scenario, seconds: 30, seed, noise: false });
  const rows = recordingFeatures(r.recording);
  const ch = contactChannelRows(rows.features, rows.frames);
  const state = new Uint8Array(rows.frames); // 1: near an event, 2: the middle half of one
  for (const e of r.truth.events) {
    state.fill(1, Math.max(0, e.startFrame - 30), Math.min(rows.frames, e.endFrame + 30));
    const q = (e.endFrame - e.startFrame) / 4;
    state.fill(2, Math.round(e.startFrame + q), Math.round(e.endFrame - q));
  }
  const during: Float32Array[] = [];
  const calm: Float32Array[] = [];
  for (let f = 0; f < rows.frames; f++) {
    const v = ch.slice(f * C, (f + 1) * C);
    if (state[f] === 2) during.push(v);
    else if (state[f] === 0) calm.push(v);
  }
  return { during, calm };
}

describe("contact channels (the reliability model's second input)", () => {
  it('rise for crossed arms (both hands), crossed legs (both feet) and hands in pockets, and stay low at rest', () => {
    const cases: [string, (v: Float32Array) => number][] = [
      ['arms-crossed', (v) => Math.min(v[2]!, v[3]!)],
      ['cross-legs', (v) => Math.min(v[4]!, v[5]!)],
      ['pockets', (v) => Math.max(v[2]!, v[3]!)],
    ];
    for (const [scenario, pick] of cases) {
      const { during, calm } = channelsOf(scenario, 3);
      expect(during.length, scenario).toBeGreaterThan(30);
      const high = during.filter((v) => pick(v) > 0.5).length / during.length;
      expect(high, scenario).toBeGreaterThan(0.8);
      expect(calm.filter((v) => pick(v) > 0.5).length, scenario).toBe(0);
    }
  });

  it('stay low through appropriate motion: bows, clasped hands, a step to the side, guiding', () => {
    for (const scenario of ['bow-30', 'clasp', 'step', 'guide', 'idle']) {
      const r = generate({ scenario, seconds: 20, seed: 5, noise: false });
      const rows = recordingFeatures(r.recording);
      const ch = contactChannelRows(rows.features, rows.frames);
      let worst = 0;
      for (let f = 0; f < rows.frames; f++) for (let c = 2; c < C; c++) worst = Math.max(worst, ch[f * C + c]!);
      expect(worst, scenario).toBeLessThan(0.5);
    }
  });

  it('begin with the face proximity, swap left and right for the mirror image, and read 2 channels for older models', () => {
    const r = generate({ scenario: 'arms-crossed', seconds: 20, seed: 2, noise: false });
    const a = recordingFeatures(r.recording);
    const b = recordingFeatures(mirrorRecording(r.recording));
    const pa = contactChannelRows(a.features, a.frames);
    const pb = contactChannelRows(b.features, b.frames);
    const face = faceProximityRows(a.features, a.frames);
    let worst = 0;
    let faceDiff = 0;
    for (let f = 0; f < a.frames; f++) {
      for (const [l, rr] of [
        [0, 1],
        [2, 3],
      ] as const) {
        worst = Math.max(worst, Math.abs(pa[f * C + l]! - pb[f * C + rr]!), Math.abs(pa[f * C + rr]! - pb[f * C + l]!));
      }
      // Crossed legs are one relation of both feet: the same value on both, and in the mirror image.
      expect(pa[f * C + 4]).toBe(pa[f * C + 5]);
      worst = Math.max(worst, Math.abs(pa[f * C + 4]! - pb[f * C + 4]!));
      faceDiff = Math.max(faceDiff, Math.abs(pa[f * C]! - face[f * 2]!), Math.abs(pa[f * C + 1]! - face[f * 2 + 1]!));
    }
    expect(worst).toBeLessThan(1e-3);
    expect(faceDiff).toBe(0);
    const two = new Float64Array(3).fill(-1);
    contactChannels(Array.from(a.features), 75 * 7, two, 0, 2);
    expect(two[0]).toBeCloseTo(pa[7 * C]!, 6);
    expect(two[1]).toBeCloseTo(pa[7 * C + 1]!, 6);
    expect(two[2]).toBe(-1);
  });
});

describe('legs crossed: the shins cross, not feet that are merely close', () => {
  /** A neutral standing pose with the ankles (and feet) moved to the given sideways and forward offsets. */
  function legsChannel(left: { x: number; z: number }, right: { x: number; z: number }): number {
    const pos = decodePose(new Float64Array(FEATURE_SIZE), { position: [0, 0.95, 0], heading: 0 }, DEFAULT_BONE_LENGTH);
    const put = (ankle: number, foot: number, hip: number, at: { x: number; z: number }): void => {
      const dx = pos[hip * 3]! + at.x - pos[ankle * 3]!;
      for (const j of [ankle, foot]) {
        pos[j * 3] = pos[j * 3]! + dx;
        pos[j * 3 + 2] = pos[j * 3 + 2]! + at.z;
      }
    };
    // Offsets are from each ankle's own hip, sideways towards the performer's left (+x), and forward.
    put(J.AnkleLeft, J.FootLeft, J.HipLeft, left);
    put(J.AnkleRight, J.FootRight, J.HipRight, right);
    const f = new Float64Array(FEATURE_SIZE);
    encodePose(pos, f);
    const out = new Float64Array(C);
    contactChannels(f, 0, out, 0);
    expect(out[4]).toBe(out[5]);
    return out[4]!;
  }
  const hip = (2 * DEFAULT_BONE_LENGTH[J.HipLeft]!) / Math.hypot(1, 0.6); // rest hip width, 0.154 m

  it('stays near 0 standing apart, feet together, one foot ahead or toes on a line', () => {
    expect(legsChannel({ x: 0, z: 0 }, { x: 0, z: 0 })).toBeLessThan(0.01);
    // Feet together: ankles 6 cm apart.
    expect(legsChannel({ x: -(hip - 0.06) / 2, z: 0 }, { x: (hip - 0.06) / 2, z: 0 })).toBeLessThan(0.01);
    // Feet touching (2 cm between ankle centres), the old fixed-margin rule's false alarm.
    expect(legsChannel({ x: -(hip - 0.02) / 2, z: 0 }, { x: (hip - 0.02) / 2, z: 0 })).toBeLessThan(0.05);
    // One foot 20 cm ahead of the other, heel to toe on one line.
    expect(legsChannel({ x: -hip / 2, z: 0.2 }, { x: hip / 2, z: 0 })).toBeLessThan(0.15);
  });

  it('is near 1 when one shin crosses over the other', () => {
    // The left ankle 10 cm to the right of the right ankle (about 0.65 hip widths past it), either in front.
    expect(legsChannel({ x: -hip / 2 - 0.05, z: 0.05 }, { x: hip / 2 + 0.05, z: 0 })).toBeGreaterThan(0.9);
    expect(legsChannel({ x: -hip / 2 - 0.05, z: -0.05 }, { x: hip / 2 + 0.05, z: 0 })).toBeGreaterThan(0.9);
    // Barely past each other (1.5 cm, 0.1 hip widths): not yet crossed, as webcam depth noise can do that.
    expect(legsChannel({ x: -hip / 2 - 0.0075, z: 0 }, { x: hip / 2 + 0.0075, z: 0 })).toBeLessThan(0.05);
  });
});

describe('contacts come from measured hand points only', () => {
  /** The canonical pose of a generated nose scratch at the frame where the left tip is nearest the head. */
  function scratchFrame(): { f: Float64Array; p: ArrayLike<number> } {
    const r = generate({ scenario: 'nose-scratch', seconds: 20, seed: 5, noise: false });
    const rows = recordingFeatures(r.recording);
    const ch = contactChannelRows(rows.features, rows.frames);
    let best = 0;
    for (let f = 0; f < rows.frames; f++)
      if (Math.max(ch[f * C]!, ch[f * C + 1]!) > Math.max(ch[best * C]!, ch[best * C + 1]!)) best = f;
    const f = Float64Array.from(rows.features.subarray(best * FEATURE_SIZE, (best + 1) * FEATURE_SIZE));
    return { f, p: decodePose(f, { position: [0, 0, 0], heading: 0 }, DEFAULT_BONE_LENGTH) };
  }
  const dist = (p: ArrayLike<number>, a: number, b: number): number =>
    Math.hypot(p[a * 3]! - p[b * 3]!, p[a * 3 + 1]! - p[b * 3 + 1]!, p[a * 3 + 2]! - p[b * 3 + 2]!);
  const near = (p: ArrayLike<number>, joints: number[]): number =>
    Math.exp(-((Math.min(...joints.map((j) => dist(p, j, J.Head))) / 0.15) ** 2));

  it('leaves a placed tip and thumb out of the face channel, never the Hand', () => {
    const { f, p } = scratchFrame();
    const flags = new Uint8Array(25).fill(1);
    const all = new Float64Array(C);
    contactChannels(f, 0, all, 0, C, undefined, { flags, offset: 0 });
    const side = all[0]! > all[1]! ? 'Left' : 'Right';
    const ch = side === 'Left' ? 0 : 1;
    const [hand, tip, thumb] = [J[`Hand${side}`], J[`HandTip${side}`], J[`Thumb${side}`]];
    expect(all[ch]).toBeCloseTo(near(p, [hand, tip, thumb]), 6);
    // The scratching finger is nearer the face than the palm: guessing it changes the channel.
    expect(near(p, [hand, tip, thumb])).toBeGreaterThan(near(p, [hand]) + 0.05);
    flags[tip] = 0;
    flags[thumb] = 0;
    const guessed = new Float64Array(C);
    contactChannels(f, 0, guessed, 0, C, undefined, { flags, offset: 0 });
    expect(guessed[ch]).toBeCloseTo(near(p, [hand]), 6);
    // A Hand the sensor did not measure still counts: the face channel always has a point to read.
    flags[hand] = 0;
    const noHand = new Float64Array(C);
    contactChannels(f, 0, noHand, 0, C, undefined, { flags, offset: 0 });
    expect(noHand[ch]).toBe(guessed[ch]);
    // Without a mask every point counts (models and callers that have none).
    const plain = new Float64Array(C);
    contactChannels(f, 0, plain, 0);
    expect(plain[ch]).toBe(all[ch]);
  });

  it('reads a hand at the hip from the Wrist when the Hand was placed', () => {
    // A generated hand in a pocket, at the frame where the left channel is highest.
    const r = generate({ scenario: 'pockets', seconds: 20, seed: 3, noise: false });
    const rows = recordingFeatures(r.recording);
    const ch = contactChannelRows(rows.features, rows.frames);
    let best = 0;
    for (let f = 0; f < rows.frames; f++) if (ch[f * C + 2]! > ch[best * C + 2]!) best = f;
    const f = Float64Array.from(rows.features.subarray(best * FEATURE_SIZE, (best + 1) * FEATURE_SIZE));
    const p = decodePose(f, { position: [0, 0, 0], heading: 0 }, DEFAULT_BONE_LENGTH);
    const flags = new Uint8Array(25).fill(1);
    const measured = new Float64Array(C);
    contactChannels(f, 0, measured, 0, C, undefined, { flags, offset: 0 });
    expect(measured[2]).toBeGreaterThan(0.5);
    flags[J.HandLeft] = 0;
    const placed = new Float64Array(C);
    contactChannels(f, 0, placed, 0, C, undefined, { flags, offset: 0 });
    // Only the wrist's distance to the hip is left (the arms are not crossed in a pocket).
    const wrist = 1 / (1 + Math.exp(-(0.1 - dist(p, J.WristLeft, J.HipLeft)) / 0.01));
    expect(placed[2]).toBeCloseTo(
      Math.max(
        wrist,
        1 /
          (1 +
            Math.exp(
              -(-Math.max(
                p[J.WristLeft * 3]! - p[J.SpineShoulder * 3]!,
                p[J.SpineShoulder * 3]! - p[J.WristRight * 3]!,
              )) / 0.02,
            )),
      ),
      6,
    );
    expect(placed[2]).toBeLessThan(measured[2]!);
    // The other hand and the other channels do not depend on the left Hand's flag.
    for (const c of [0, 1, 3, 4, 5]) expect(placed[c]).toBe(measured[c]);
  });

  it('takes the mask row by row over a recording', () => {
    const r = generate({ scenario: 'nose-scratch', seconds: 10, seed: 5, noise: false });
    const rows = recordingFeatures(r.recording);
    const flags = new Uint8Array(rows.frames * 25).fill(1);
    expect(contactChannelRows(rows.features, rows.frames, C, flags)).toEqual(
      contactChannelRows(rows.features, rows.frames),
    );
    for (let f = 0; f < rows.frames; f++)
      for (const j of [J.HandTipLeft, J.HandTipRight, J.ThumbLeft, J.ThumbRight]) flags[f * 25 + j] = 0;
    const masked = contactChannelRows(rows.features, rows.frames, C, flags);
    const scratch = new Float64Array(FEATURE_SIZE);
    for (const f of [0, Math.floor(rows.frames / 2), rows.frames - 1]) {
      const one = new Float64Array(C);
      contactChannels(rows.features, f * FEATURE_SIZE, one, 0, C, scratch, { flags, offset: f * 25 });
      for (let c = 0; c < C; c++) expect(masked[f * C + c]).toBeCloseTo(one[c]!, 6);
    }
  });
});
