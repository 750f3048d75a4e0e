import { describe, expect, it } from 'vitest';
import { CONTACT_CHANNELS, contactChannelRows, contactChannels } from '../../src/core/features/contact-channels.js';
import { faceProximityRows } from '../../src/core/features/face-proximity.js';
import { decodePose, encodePose } from '../../src/core/features/pose-features.js';
import { FEATURE_SIZE, J } from '../../src/core/skeleton/joints.js';
import { DEFAULT_BONE_LENGTH } from '../../src/core/skeleton/rest.js';
import { generate } from '../../src/synth/generate.js';
import { mirrorRecording } from '../../src/training/dataset-plan.js';
import { recordingFeatures } from '../../src/training/recording-features.js';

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

describe('contact channels (the reliability model\'s second input)', () => {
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
      for (const [l, rr] of [[0, 1], [2, 3]] as const) {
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
  const hip = 2 * DEFAULT_BONE_LENGTH[J.HipLeft]! / Math.hypot(1, 0.6); // rest hip width, 0.154 m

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
