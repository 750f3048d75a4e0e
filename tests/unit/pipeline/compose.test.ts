import { describe, expect, it } from 'vitest';
import { angleBetween, conjugate, fromRotationVector, toRotationVector } from '../../../src/core/math/quat.js';
import { FEATURE_SIZE, J, JOINT_COUNT, JOINT_PART, PART_NAMES } from '../../../src/core/skeleton/joints.js';
import {
  BLEND_MIN_SPEED,
  Inertializer,
  LimbRoots,
  RootBlender,
  composeEq1,
  decaySpring,
  segmentStepAsShown,
} from '../../../src/pipeline/compose.js';
import { decodePose, DEFAULT_BONE_LENGTH, multiply, PART_COUNT } from '../../../src/core/index.js';

const DT = 1 / 30;
const HL = 0.1;
const Y = (2 * Math.LN2) / HL;
const q = (f: ArrayLike<number>, j: number) => fromRotationVector([f[j * 3]!, f[j * 3 + 1]!, f[j * 3 + 2]!]);
const filled = (v: number) => new Float64Array(FEATURE_SIZE).fill(v);

describe('eq. 1: composition per part', () => {
  it('live parts follow the input, flagged parts follow the segment', () => {
    const input = filled(1);
    const seg = filled(2);
    const mask = new Uint8Array(6);
    mask[PART_NAMES.indexOf('right_arm')] = 1;
    mask[PART_NAMES.indexOf('torso')] = 1;
    const out = composeEq1(input, seg, mask, new Float64Array(FEATURE_SIZE));
    for (let j = 0; j < JOINT_COUNT; j++) {
      const want = ['right_arm', 'torso'].includes(PART_NAMES[JOINT_PART[j]!]!) ? 2 : 1;
      expect([out[j * 3], out[j * 3 + 1], out[j * 3 + 2]]).toEqual([want, want, want]);
    }
    // The root tilt (slot SpineBase) is the torso's; without a segment everything is live.
    expect(out[J.SpineBase * 3]).toBe(2);
    expect(Array.from(composeEq1(input, null, mask, new Float64Array(FEATURE_SIZE)))).toEqual(Array.from(input));
  });
});

describe('a replaced limb on the operator’s build', () => {
  const LEG = PART_NAMES.indexOf('left_leg');
  const legMask = (): Uint8Array => {
    const m = new Uint8Array(PART_COUNT);
    m[LEG] = 1;
    return m;
  };
  /** The operator: hip slot straight (SpineBase placed between the hips); the segment's turned 0.24 rad. */
  const operator = (jitter = 0): Float64Array => {
    const f = filled(0);
    f[J.HipLeft * 3 + 2] = jitter;
    f[J.KneeLeft * 3] = 0.1;
    return f;
  };
  const segment = (t: number): Float64Array => {
    const f = filled(0);
    f[J.HipLeft * 3 + 2] = -0.24;
    f[J.KneeLeft * 3] = 0.3 * Math.sin(t / 5);
    f[J.KneeLeft * 3 + 2] = 0.24;
    f[J.AnkleLeft * 3] = -0.2;
    return f;
  };
  const compose = (roots: LimbRoots, input: Float64Array | null, seg: Float64Array, mask = legMask()): Float64Array => {
    const out = new Float64Array(FEATURE_SIZE);
    composeEq1(input ?? seg, seg, mask, out);
    roots.apply(out, input, seg, mask);
    return out;
  };
  const close = (a: ReturnType<typeof q>, b: ReturnType<typeof q>): number => angleBetween(a, b);

  it('keeps the operator’s pelvis bone and turns the thigh so the leg points as the segment’s does', () => {
    const roots = new LimbRoots();
    for (let t = 0; t < 20; t++) {
      const seg = segment(t);
      const out = compose(roots, operator(t ? 0.03 * Math.sin(t) : 0), seg);
      expect(out[J.HipLeft * 3 + 2]).toBe(0); // held as it was when the replacement began, jitter and all left out
      // The thigh's frame relative to the body is the segment's, and the limb below it is the segment's.
      expect(
        close(multiply(q(out, J.HipLeft), q(out, J.KneeLeft)), multiply(q(seg, J.HipLeft), q(seg, J.KneeLeft))),
      ).toBeLessThan(1e-6);
      expect(out[J.AnkleLeft * 3]).toBe(seg[J.AnkleLeft * 3]);
      // In positions: the knee and the ankle sit where the segment puts them, from the operator's hip.
      const mine = decodePose(out, { position: [0, 1, 0], heading: 0 }, DEFAULT_BONE_LENGTH);
      const theirs = decodePose(seg, { position: [0, 1, 0], heading: 0 }, DEFAULT_BONE_LENGTH);
      const rel = (pos: ArrayLike<number>, j: number): number[] =>
        [0, 1, 2].map((a) => pos[j * 3 + a]! - pos[J.HipLeft * 3 + a]!);
      for (const j of [J.KneeLeft, J.AnkleLeft, J.FootLeft])
        for (let a = 0; a < 3; a++) expect(rel(mine, j)[a]).toBeCloseTo(rel(theirs, j)[a]!, 9);
    }
    // A part that plays the input is left alone.
    const none = new Uint8Array(PART_COUNT);
    expect(Array.from(compose(roots, operator(), segment(0), none))).toEqual(Array.from(operator()));
  });

  it('plays a replacement begun without anyone as it is, with no jump when someone comes', () => {
    const roots = new LimbRoots();
    const a = compose(roots, null, segment(0));
    expect(a[J.HipLeft * 3 + 2]).toBeCloseTo(-0.24, 12);
    const b = compose(roots, operator(), segment(1));
    expect(b[J.HipLeft * 3 + 2]).toBeCloseTo(-0.24, 12);
    // Once that replacement ends, the next one holds the operator's build again.
    compose(roots, operator(), segment(2), new Uint8Array(PART_COUNT));
    expect(compose(roots, operator(), segment(3))[J.HipLeft * 3 + 2]).toBe(0);
  });

  it('stands a replaced leg as the segment’s stands in the room while its pelvis tips (a bow under an upright operator)', () => {
    const roots = new LimbRoots();
    const hipAt = (pos: ArrayLike<number>, j: number): number[] =>
      [0, 1, 2].map((a) => pos[j * 3 + a]! - pos[J.HipLeft * 3 + a]!);
    const ankles: number[][] = [];
    for (let t = 0; t < 20; t++) {
      // The segment bows (its pelvis tips forward up to 0.4 rad) over legs that stay upright in its room:
      // each frame its thigh's rotation in the body undoes the tilt.
      const seg = segment(0);
      seg[J.SpineBase * 3] = 0.4 * Math.sin(t / 6);
      const tiltHip = multiply(q(seg, J.SpineBase), q(seg, J.HipLeft));
      const knee = toRotationVector(conjugate(tiltHip));
      for (let a = 0; a < 3; a++) seg[J.KneeLeft * 3 + a] = knee[a]!;
      const out = compose(roots, operator(), seg);
      expect(out[J.SpineBase * 3]).toBe(0); // the torso is the operator's, upright
      expect(out[J.HipLeft * 3 + 2]).toBe(0); // the operator's pelvis bone, as before
      // The thigh's frame in the room is the segment's in its room.
      expect(
        close(
          multiply(multiply(q(out, J.SpineBase), q(out, J.HipLeft)), q(out, J.KneeLeft)),
          multiply(tiltHip, q(seg, J.KneeLeft)),
        ),
      ).toBeLessThan(1e-6);
      ankles.push(hipAt(decodePose(out, { position: [0, 1, 0], heading: 0 }, DEFAULT_BONE_LENGTH), J.AnkleLeft));
    }
    // So the foot does not swing under the hip with every bow (in the body's frame it swung 0.4 rad).
    for (const a of ankles) for (let k = 0; k < 3; k++) expect(a[k]).toBeCloseTo(ankles[0]![k]!, 9);
  });

  it('reads a segment’s step as it is shown: a bow’s standing legs do not move, its arms go with the body', () => {
    const rows = 10;
    const frames = new Float64Array(rows * FEATURE_SIZE);
    for (let t = 0; t < rows; t++) {
      const f = frames.subarray(t * FEATURE_SIZE, (t + 1) * FEATURE_SIZE);
      f[J.SpineBase * 3] = 0.04 * t; // the pelvis tips 0.04 rad a frame
      f[J.HipLeft * 3 + 2] = -0.24;
      // The thigh undoes the tilt (the leg stands still in the room) and the arm hangs still in the body.
      const knee = toRotationVector(conjugate(multiply(q(f, J.SpineBase), q(f, J.HipLeft))));
      for (let a = 0; a < 3; a++) f[J.KneeLeft * 3 + a] = knee[a]!;
      f[J.ElbowLeft * 3] = 0.3;
    }
    expect(segmentStepAsShown(frames, J.KneeLeft, 5, 4)).toBeLessThan(1e-6); // stands in the room
    expect(segmentStepAsShown(frames, J.HipLeft, 5, 4)).toBe(0); // a limb root is the operator's
    expect(segmentStepAsShown(frames, J.ElbowLeft, 5, 4)).toBeLessThan(1e-6); // still in the body's frame
    expect(segmentStepAsShown(frames, J.SpineBase, 5, 4)).toBeCloseTo(0.04, 6); // any other joint: its own turn
    // Under the operator's pelvis (the torso live), tipping 0.03 rad a frame in a bow: the leg standing in
    // the room turns against it by as much; the arm and the limb root are as before.
    const pelvis = { a: fromRotationVector([0.15, 0, 0]), b: fromRotationVector([0.12, 0, 0]) };
    expect(segmentStepAsShown(frames, J.KneeLeft, 5, 4, pelvis)).toBeCloseTo(0.03, 6);
    expect(segmentStepAsShown(frames, J.HipLeft, 5, 4, pelvis)).toBe(0);
    expect(segmentStepAsShown(frames, J.ElbowLeft, 5, 4, pelvis)).toBeLessThan(1e-6);
    // The same pelvis both frames: nothing but the segment's own stillness.
    expect(segmentStepAsShown(frames, J.KneeLeft, 5, 4, { a: pelvis.a, b: pelvis.a })).toBeLessThan(1e-6);
  });

  it('takes a new connection’s blend against the pose as shown (no jump by the build difference)', () => {
    const roots = new LimbRoots();
    compose(roots, operator(), segment(0));
    const prev = segment(7);
    const switched = new Uint8Array(JOINT_COUNT);
    for (const j of [J.HipLeft, J.KneeLeft, J.AnkleLeft, J.FootLeft]) switched[j] = 1;
    const held: number[] = [];
    roots.applyToPrevious(prev, switched, (j) => held.push(j));
    expect(held).toEqual([J.HipLeft]);
    const shown = compose(roots, operator(), segment(7));
    for (const j of [J.HipLeft, J.KneeLeft, J.AnkleLeft]) expect(close(q(prev, j), q(shown, j))).toBeLessThan(1e-6);
  });
});

describe('inertialization', () => {
  it('decays a critically damped offset as the closed form says', () => {
    let x = 1;
    let v = 0.5;
    for (let k = 1; k <= 10; k++) {
      [x, v] = decaySpring(x, v, HL, DT);
      const t = k * DT;
      expect(x).toBeCloseTo((1 + (0.5 + Y) * t) * Math.exp(-Y * t), 12);
    }
  });

  /** Runs a switch of every joint from pose A to pose B at frame `at`; returns each frame's output. */
  function run(
    a: (t: number) => Float64Array,
    b: (t: number) => Float64Array,
    at: number,
    frames: number,
    envelope: number,
  ) {
    const inert = new Inertializer();
    const outs: Float64Array[] = [];
    const none = new Uint8Array(JOINT_COUNT);
    const all = new Uint8Array(JOINT_COUNT).fill(1);
    const env = new Float64Array(JOINT_COUNT).fill(envelope);
    for (let t = 0; t < frames; t++) {
      const target = t < at ? a(t) : b(t);
      const out = new Float64Array(FEATURE_SIZE);
      inert.step(target, t === at ? all : none, b(t - 1), env, DT, HL, out);
      outs.push(out);
    }
    return { outs, inert };
  }

  it('continues from the shown pose and fades the offset into the new source', () => {
    const A = () => filled(0.2);
    const B = () => filled(-0.3);
    const { outs, inert } = run(A, B, 10, 80, 10);
    const x0 = angleBetween(q(A(), J.ElbowLeft), q(B(), J.ElbowLeft));
    for (let t = 10; t < 40; t++) {
      // Both sources still: the offset is the closed-form decay of the starting offset, no jump.
      const off = angleBetween(q(outs[t]!, J.ElbowLeft), q(B(), J.ElbowLeft));
      const k = t - 9;
      expect(off).toBeCloseTo(x0 * (1 + Y * k * DT) * Math.exp(-Y * k * DT), 6);
    }
    expect(angleBetween(q(outs[9]!, 5), q(A(), 5))).toBe(0);
    expect(angleBetween(q(outs[79]!, 5), q(B(), 5))).toBeLessThan(1e-5);
    expect(inert.blending()).toBe(false);
  });

  it('keeps the velocity it had when the switch came (no kink)', () => {
    // A turns joint 5 about x at 0.05 rad/frame; B stands still where A was at the switch.
    const A = (t: number) => {
      const f = filled(0);
      f[15] = 0.05 * t;
      return f;
    };
    const B = () => {
      const f = filled(0);
      f[15] = 0.05 * 9;
      return f;
    };
    const { outs } = run(A, B, 10, 40, 10);
    const step = (t: number) => outs[t]![15]! - outs[t - 1]![15]!;
    expect(step(9)).toBeCloseTo(0.05, 9);
    // The first blended frame carries on in A's direction (critically damped: e^(-y dt) = 63% of its
    // speed), then the offset settles back onto B; no later step is larger.
    expect(step(10)).toBeCloseTo(0.05 * Math.exp(-Y * DT), 9);
    for (let t = 11; t < 40; t++) expect(Math.abs(step(t))).toBeLessThan(step(10));
    expect(Math.abs(outs[39]![15]! - 0.45)).toBeLessThan(1e-4);
  });

  it('never moves a joint faster than the joined motions allow', () => {
    const A = () => filled(0.6);
    const B = () => filled(-0.6);
    const cap = 0.02;
    const { outs } = run(A, B, 5, 200, cap);
    let reached = -1;
    for (let t = 1; t < 200; t++) {
      for (let j = 0; j < JOINT_COUNT; j++)
        expect(angleBetween(q(outs[t]!, j), q(outs[t - 1]!, j))).toBeLessThanOrEqual(cap + 1e-9);
      if (reached < 0 && angleBetween(q(outs[t]!, 5), q(B(), 5)) < 1e-5) reached = t;
    }
    expect(reached).toBeGreaterThan(0);
    expect(BLEND_MIN_SPEED).toBeLessThan(cap);
  });

  it('lets joints that did not switch pass through untouched', () => {
    const inert = new Inertializer();
    const target = Float64Array.from({ length: FEATURE_SIZE }, (_, c) => Math.sin(c) * 0.7);
    const out = new Float64Array(FEATURE_SIZE);
    inert.step(target, new Uint8Array(JOINT_COUNT), target, new Float64Array(JOINT_COUNT), DT, HL, out);
    expect(Array.from(out)).toEqual(Array.from(target));
  });
});

describe('root blending', () => {
  it('follows the input, holds without a body, and walks back rather than jumping', () => {
    const r = new RootBlender();
    const a = r.step({ position: [0, 1, 2], heading: 0.1 }, DT, HL);
    expect(a.position).toEqual([0, 1, 2]);
    expect(r.step(null, DT, HL).position).toEqual([0, 1, 2]);
    let prev = r.step({ position: [1, 1, 2], heading: 0.1 }, DT, HL);
    expect(prev.position[0]).toBeLessThan(0.05);
    for (let k = 0; k < 120; k++) {
      const next = r.step({ position: [1, 1, 2], heading: 0.1 }, DT, HL);
      expect(next.position[0] - prev.position[0]).toBeLessThanOrEqual(1.2 * DT + 1e-12);
      prev = next;
    }
    expect(prev.position[0]).toBeCloseTo(1, 5);
  });
});
