import { describe, expect, it } from 'vitest';
import { J, JOINT_COUNT, PART_NAMES } from '../../../src/core/skeleton/joints.js';
import { partMask } from '../../../src/labels/label-file.js';
import type { SynthResult } from '../../../src/synth/generate.js';
import { generate } from '../../../src/synth/generate.js';
import { MOVEMENT_STYLES } from '../../../src/synth/performer.js';

/**
 * The generator's people must be as varied as real ones (the autoencoder learns "polite" from them):
 * head tilts split between the Neck and Head joints, slouched and upright trunks, feet together, wide,
 * staggered or resting on one leg (never crossed), and named movement styles that reach every behaviour.
 * Each test here fails if that variety goes away.
 */

const DEG = Math.PI / 180;
type V = [number, number, number];

/** Joint j at frame f in the performer's own frame (placement undone: x to their left, z forward). */
function performerFrame(r: SynthResult): (f: number, j: number) => V {
  const { distance, lateral, yaw } = r.truth.placement;
  const c = r.truth.clean;
  const cs = Math.cos(yaw);
  const sn = Math.sin(yaw);
  return (f, j) => {
    const k = (f * JOINT_COUNT + j) * 3;
    const x = c[k]! - lateral;
    const z = c[k + 2]! + distance;
    return [cs * x - sn * z, c[k + 1]!, sn * x + cs * z];
  };
}
const sub = (a: V, b: V): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
/** Sideways lean of a segment from vertical, radians (+: top towards the performer's left). */
const lateral = (a: V, b: V) => Math.atan2(b[0] - a[0], b[1] - a[1]);
/** Forward lean of a segment from vertical, radians. */
const sagittal = (a: V, b: V) => Math.atan2(b[2] - a[2], b[1] - a[1]);
const angle = (u: V, v: V) =>
  Math.acos(Math.min(1, Math.max(-1, (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / Math.hypot(...u) / Math.hypot(...v))));
const sd = (a: number[]) => {
  const m = a.reduce((x, y) => x + y, 0) / a.length;
  return Math.sqrt(a.reduce((x, y) => x + (y - m) ** 2, 0) / a.length);
};
const quantile = (a: number[], q: number) => [...a].sort((x, y) => x - y)[Math.floor(q * (a.length - 1))]!;

const SEEDS = Array.from({ length: 36 }, (_, i) => 100 + i);
const idle = SEEDS.map((seed) => generate({ scenario: 'idle', seconds: 40, seed, noise: false }));

describe('synth variety: head', () => {
  it('tilts the head sideways, held for seconds and changing (in the Head slot, by the joint definition)', () => {
    const withinHead: number[] = [];
    const withinNeck: number[] = [];
    let worst = 0;
    for (const r of idle) {
      const P = performerFrame(r);
      const head: number[] = [];
      const neck: number[] = [];
      for (let f = 0; f < r.recording.frameCount; f += 3) {
        const trunk = lateral(P(f, J.SpineMid), P(f, J.SpineShoulder));
        neck.push(lateral(P(f, J.SpineShoulder), P(f, J.Neck)) - trunk);
        head.push(lateral(P(f, J.Neck), P(f, J.Head)) - trunk);
        worst = Math.max(worst, Math.abs(head[head.length - 1]!), Math.abs(neck[neck.length - 1]!));
      }
      withinHead.push(sd(head));
      withinNeck.push(sd(neck));
    }
    // Within one recording the tilt changes (the old generator held one tilt: ~1.4 degrees sd). The rig
    // splits it between its Neck and Head joints, as real sensors show it; the joint definition then
    // puts Neck on the trunk line (src/core/skeleton/joint-definition.ts), so all of it is the Head's.
    expect(quantile(withinHead, 0.5)).toBeGreaterThan(3.5 * DEG);
    expect(Math.max(...withinNeck)).toBeLessThan(0.01 * DEG);
    // ... and stays human.
    expect(worst).toBeLessThan(32 * DEG);
  });

  it('pitches and turns the head differently from performer to performer', () => {
    const pitch = idle.map((r) => {
      const P = performerFrame(r);
      return sagittal(P(0, J.Neck), P(0, J.Head)) - sagittal(P(0, J.SpineMid), P(0, J.SpineShoulder));
    });
    expect(sd(pitch)).toBeGreaterThan(4 * DEG);
    expect(sd(idle.map((r) => r.truth.performer.style.headYaw))).toBeGreaterThan(3 * DEG);
  });
});

describe('synth variety: trunk', () => {
  it('slouches some performers (> 0.15 rad), keeps others upright, and leans some sideways', () => {
    // The joint definition keeps the trunk points on one line, so a slouch shows as where the base of
    // the neck sits over the pelvis: the trunk line's forward lean, which differs from person to person.
    const lean = idle.map((r) => {
      const P = performerFrame(r);
      const b: number[] = [];
      for (let f = 0; f < r.recording.frameCount; f += 15) b.push(sagittal(P(f, J.SpineBase), P(f, J.SpineShoulder)));
      return b.reduce((x, y) => x + y, 0) / b.length;
    });
    const slouch = idle.map((r) => r.truth.performer.style.slouch);
    expect(slouch.filter((s) => s > 0.15).length).toBeGreaterThanOrEqual(3);
    expect(Math.max(...slouch)).toBeLessThanOrEqual(0.25);
    expect(slouch.filter((s) => s < 0.03).length).toBeGreaterThanOrEqual(5);
    expect(sd(lean)).toBeGreaterThan(0.04);
    expect(Math.max(...lean) - Math.min(...lean)).toBeGreaterThan(0.15);
    // The trunk stays straight between its placed points (no second bend for the autoencoder to learn).
    const P = performerFrame(idle[0]!);
    expect(angle(sub(P(0, J.SpineMid), P(0, J.SpineBase)), sub(P(0, J.SpineShoulder), P(0, J.SpineMid)))).toBeLessThan(
      1e-4,
    );
    const roll = idle.map((r) => Math.abs(r.truth.performer.style.trunkRoll));
    expect(roll.filter((l) => l > 0.025).length).toBeGreaterThanOrEqual(5);
  });
});

describe('synth variety: stance', () => {
  /** Left ankle x minus right ankle x, performer frame, for the frames whose legs are not labelled. */
  function gaps(r: SynthResult): { lateral: number[]; ahead: number[] } {
    const P = performerFrame(r);
    const mask = partMask(r.labels);
    const leg = PART_NAMES.indexOf('left_leg');
    const out = { lateral: [] as number[], ahead: [] as number[] };
    for (let f = 0; f < r.recording.frameCount; f++) {
      if (mask[f * PART_NAMES.length + leg]) continue;
      const l = P(f, J.AnkleLeft);
      const rr = P(f, J.AnkleRight);
      out.lateral.push(l[0] - rr[0]);
      out.ahead.push(Math.abs(l[2] - rr[2]));
    }
    return out;
  }

  it('stands with the feet together, at hip width, wide and staggered, never crossed', () => {
    let together = 0;
    let wide = 0;
    let staggered = 0;
    let narrowest = Infinity;
    for (const r of idle) {
      const g = gaps(r);
      if (g.lateral.some((x) => x < 0.12)) together++;
      if (g.lateral.some((x) => x > 0.3)) wide++;
      if (g.ahead.some((z) => z > 0.1)) staggered++;
      narrowest = Math.min(narrowest, ...g.lateral);
    }
    expect(together).toBeGreaterThanOrEqual(8);
    expect(wide).toBeGreaterThanOrEqual(5);
    expect(staggered).toBeGreaterThanOrEqual(8);
    expect(narrowest).toBeGreaterThanOrEqual(0.02);
  });

  it("never crosses the legs in polite motion, steps and the habits' unlabelled frames included", () => {
    for (const scenario of ['step', 'day', 'cross-legs', 'bow-45']) {
      for (const seed of [1, 2, 3]) {
        const r = generate({ scenario, seconds: 40, seed, noise: false });
        const g = gaps(r);
        expect(Math.min(...g.lateral), `${scenario} ${seed}`).toBeGreaterThanOrEqual(0.02);
      }
    }
  });

  it('changes stance now and then, with a foot lifted while it moves', () => {
    let changed = 0;
    for (const r of idle) {
      const P = performerFrame(r);
      const start = [P(0, J.AnkleLeft), P(0, J.AnkleRight)];
      let moved = false;
      for (let f = 0; f < r.recording.frameCount && !moved; f += 5) {
        if (
          Math.hypot(...sub(P(f, J.AnkleLeft), start[0]!)) > 0.04 ||
          Math.hypot(...sub(P(f, J.AnkleRight), start[1]!)) > 0.04
        )
          moved = true;
      }
      if (moved) changed++;
    }
    expect(changed).toBeGreaterThanOrEqual(idle.length / 3);
    expect(changed).toBeLessThan(idle.length);
  });

  it('rests on one leg: the hip drops on the other side and that knee bends', () => {
    let recordings = 0;
    let frames = 0;
    let sampled = 0;
    for (const r of idle) {
      const P = performerFrame(r);
      let any = false;
      for (let f = 0; f < r.recording.frameCount; f += 10) {
        sampled++;
        const hl = P(f, J.HipLeft);
        const hr = P(f, J.HipRight);
        const drop = Math.atan2(hl[1] - hr[1], Math.hypot(hl[0] - hr[0], hl[2] - hr[2]));
        const [h, k, a] = drop > 0 ? [J.HipRight, J.KneeRight, J.AnkleRight] : [J.HipLeft, J.KneeLeft, J.AnkleLeft];
        const knee = angle(sub(P(f, k), P(f, h)), sub(P(f, a), P(f, k)));
        if (Math.abs(drop) > 6 * DEG && knee > 20 * DEG) {
          any = true;
          frames++;
        }
      }
      if (any) recordings++;
    }
    // The old generator: 4 of 36 recordings, 1.7% of the frames.
    expect(recordings).toBeGreaterThanOrEqual(9);
    expect(frames / sampled).toBeGreaterThan(0.04);
  });
});

describe('synth variety: movement styles', () => {
  it('draws every style, records it in the recording, and keeps the joints human', () => {
    const seen = new Set(idle.map((r) => r.truth.performer.movement));
    for (const s of MOVEMENT_STYLES) expect(seen, s).toContain(s);
    for (const r of idle) expect(r.recording.info.source).toContain(`style=${r.truth.performer.movement}`);
    let knee = 0;
    for (const r of idle) {
      const P = performerFrame(r);
      for (let f = 0; f < r.recording.frameCount; f += 7) {
        for (const [h, k, a] of [
          [J.HipLeft, J.KneeLeft, J.AnkleLeft],
          [J.HipRight, J.KneeRight, J.AnkleRight],
        ] as const) {
          knee = Math.max(knee, angle(sub(P(f, k), P(f, h)), sub(P(f, a), P(f, k))));
        }
      }
    }
    expect(knee).toBeLessThan(60 * DEG);
  });

  it('a style reaches the behaviours: energetic bows deeper and waves faster than elderly and tired', () => {
    const bowDepth = (movement: 'energetic' | 'elderly' | 'tired', seed: number) => {
      const r = generate({ scenario: 'bow-30', seconds: 16, seed, noise: false, movement });
      const P = performerFrame(r);
      const rest = sagittal(P(0, J.SpineBase), P(0, J.SpineShoulder));
      let most = 0;
      for (let f = 0; f < r.recording.frameCount; f++)
        most = Math.max(most, sagittal(P(f, J.SpineBase), P(f, J.SpineShoulder)) - rest);
      return most;
    };
    /** Mean seconds a wave takes, and how far the hand swings from side to side (performer frame). */
    const waves = (movement: 'energetic' | 'elderly' | 'tired', seed: number) => {
      const r = generate({ scenario: 'wave', seconds: 24, seed, noise: false, movement, hand: 'right' });
      const P = performerFrame(r);
      const w = r.truth.events.filter((e) => e.kind === 'wave');
      let swing = 0;
      for (const e of w) {
        const x: number[] = [];
        for (let f = e.startFrame; f < e.endFrame; f++) x.push(sub(P(f, J.HandTipRight), P(f, J.SpineShoulder))[0]);
        swing +=
          Math.max(...x.slice(x.length / 3, (2 * x.length) / 3)) -
          Math.min(...x.slice(x.length / 3, (2 * x.length) / 3));
      }
      return { time: w.reduce((a, e) => a + e.end - e.start, 0) / w.length, swing: swing / w.length };
    };
    for (const seed of [1, 2, 3]) {
      expect(bowDepth('energetic', seed)).toBeGreaterThan(bowDepth('elderly', seed));
      const e = waves('energetic', seed);
      for (const slow of ['elderly', 'tired'] as const) {
        const o = waves(slow, seed);
        expect(e.time, `${slow} ${seed}`).toBeLessThan(o.time);
        expect(e.swing, `${slow} ${seed}`).toBeGreaterThan(o.swing);
      }
    }
    const perf = (movement: (typeof MOVEMENT_STYLES)[number]) =>
      [1, 2, 3, 4].map((seed) => generate({ scenario: 'idle', seconds: 1, seed, movement }).truth.performer);
    for (const p of perf('elderly')) expect(p.style.slouch).toBeGreaterThan(0.14);
    for (const p of perf('energetic')) expect(p.style.slouch).toBeLessThan(0.06);
    // Feminine stances are narrower than masculine ones, with more hip sway.
    const fem = perf('feminine');
    const masc = perf('masculine');
    expect(Math.min(...fem.map((p) => p.manner.hipSway))).toBeGreaterThan(
      Math.max(...masc.map((p) => p.manner.hipSway)),
    );
    expect(fem.reduce((a, p) => a + p.stanceHalfWidth, 0)).toBeLessThan(
      masc.reduce((a, p) => a + p.stanceHalfWidth, 0),
    );
  });

  it('is deterministic: the same seed gives the same style, posture and bits; noise never changes them', () => {
    const a = generate({ scenario: 'day', seconds: 30, seed: 77 });
    const b = generate({ scenario: 'day', seconds: 30, seed: 77 });
    expect(a.truth.performer.movement).toBe(b.truth.performer.movement);
    expect(JSON.stringify(a.truth.performer.style)).toBe(JSON.stringify(b.truth.performer.style));
    expect(Buffer.from(a.recording.positions.buffer).equals(Buffer.from(b.recording.positions.buffer))).toBe(true);
    const quiet = generate({ scenario: 'day', seconds: 30, seed: 77, noise: false });
    expect(Buffer.from(quiet.truth.clean.buffer).equals(Buffer.from(a.truth.clean.buffer))).toBe(true);
    expect(quiet.truth.performer.movement).toBe(a.truth.performer.movement);
  });
});
