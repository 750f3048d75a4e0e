import { add, J, normalize, rotate, scale, type Vec3 } from '../core/index.js';
import type { ArmTarget, Behaviour } from './behaviour.js';
import { ArmTrack, BodyTrack, TrackBehaviour } from './behaviour.js';
import { bump, ramp, smoother, Wobble } from './curves.js';
import type { PlanCtx, Timing } from './plan.js';
import { DEG, dur, mir, phases, pickHand } from './plan.js';
import type { BodyState, Side } from './rig.js';
import { ARM_SLOTS, SIDE_NAME, sideSign } from './rig.js';

/**
 * Appropriate behaviours: what a receptionist does in front of a customer. None of them is labelled;
 * they are here so that the models learn the full range of polite motion (a deep bow or a wave is not an
 * anomaly) and so that inappropriate behaviours sit between realistic appropriate ones.
 */

const both: Side[] = [0, 1];

/** Hands lightly clasped in front of the lower belly (the receptionist's standing pose). */
function claspTarget(side: Side, top: Side, height: number, depth: number): ArmTarget {
  const m = sideSign(side);
  return (_t, rig) => ({
    point: rig.at(J.SpineBase, [m * 0.028, height, depth + (side === top ? 0.018 : 0)]),
    effector: 'hand',
    hand: rig.dir(J.SpineBase, mir([-0.8, -0.45, 0.25], m)),
    palm: rig.dir(J.SpineBase, [0, 0.1, -1]),
    pole: rig.dir(J.SpineBase, mir([0.3, -1, -0.3], m)),
    curl: 0.5,
  });
}

export function bow(ctx: PlanCtx, t0: number, degrees: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const manner = ctx.performer.manner;
  // A tired or elderly performer bows less deeply, an energetic one a little more.
  const A = (degrees + rng.uniform(-3, 3)) * DEG * manner.bowDepth;
  const ph = phases(ctx, { reach: 0.45 + 0.6 * A, hold: [0.25, 0.9], back: 0.65 + 0.6 * A, minHold: 0.15 }, timing);
  if (!ph) return null;
  const t1 = t0 + ph.reach;
  const t2 = t1 + ph.hold;
  const t3 = t2 + ph.back;
  const s = ctx.performer.height / 1.78;
  const down = {
    pelvisPitch: 0.55 * A,
    spineLowPitch: 0.25 * A,
    spineHighPitch: 0.15 * A,
    neckPitch: 0.05 * A,
    rootZ: -0.2 * Math.sin(A) * s,
    rootY: -0.012 * A * s,
  };
  const arms: ArmTrack[] = [];
  if (rng.chance(manner.claspBow)) {
    // Hands come together in front for the bow (common for receptionists), then go back down.
    const top: Side = rng.chance(0.7) ? 1 : 0;
    const hi = rng.uniform(0.02, 0.08) + manner.handHeight;
    const dp = rng.uniform(0.14, 0.19);
    for (const side of both) {
      const c = claspTarget(side, top, hi, dp);
      arms.push(
        new ArmTrack(side, [
          { t: t0, target: null },
          { t: t1, target: c },
          { t: t2 + 0.3 * ph.back, target: c },
          { t: t3 + 0.35, target: null },
        ]),
      );
    }
  }
  return new TrackBehaviour({
    kind: `bow-${degrees}`,
    note: `bow, about ${degrees} degrees`,
    appropriate: true,
    body: [
      new BodyTrack([
        { t: t0, v: {} },
        { t: t1, v: down },
        { t: t2, v: { ...down, pelvisPitch: down.pelvisPitch * 1.02 } },
        { t: t3, v: {} },
      ]),
    ],
    arms,
    quiet: [t0, t1, t2, t3],
  });
}

export function wave(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const side = pickHand(ctx);
  const m = sideSign(side);
  const hz = rng.uniform(1.8, 3.0) * Math.sqrt(ctx.performer.speed);
  const cycles = rng.int(2, 5);
  const ph = phases(ctx, { reach: 0.55, hold: [cycles / hz, cycles / hz], back: 0.65, minHold: 1 / hz }, timing);
  if (!ph) return null;
  const t1 = t0 + ph.reach;
  const t2 = t1 + ph.hold;
  const t3 = t2 + ph.back;
  const amp = ctx.performer.amplitude;
  const spread = ctx.performer.manner.spread;
  // Bigger movers hold the hand higher and further out.
  const base: Vec3 = [
    m * rng.uniform(0.27, 0.38) * Math.sqrt(spread),
    rng.uniform(0.08, 0.32) + 0.2 * (amp - 1),
    rng.uniform(0.08, 0.2),
  ];
  const swingAngle = rng.uniform(0.25, 0.45) * amp;
  const target: ArmTarget = (t, rig) => {
    const w = Math.sin(2 * Math.PI * hz * (t - t1)) * ramp(t, t1 - 0.15, t1 + 0.1) * (1 - ramp(t, t2 - 0.1, t2 + 0.2));
    const th = m * 0.12 + swingAngle * w;
    return {
      point: rig.at(J.SpineShoulder, [base[0] + 0.05 * amp * w, base[1], base[2]]),
      effector: 'hand',
      hand: rig.dir(J.SpineShoulder, [Math.sin(th), Math.cos(th), 0.08]),
      palm: rig.dir(J.SpineShoulder, [0, 0, 1]),
      pole: rig.dir(J.SpineShoulder, mir([1, -0.7, -0.1], m)),
      curl: 0.08,
    };
  };
  return new TrackBehaviour({
    kind: 'wave',
    note: `greeting wave, ${SIDE_NAME[side]} hand`,
    appropriate: true,
    arms: [
      new ArmTrack(side, [
        { t: t0, target: null },
        { t: t1, target },
        { t: t2, target },
        { t: t3, target: null },
      ]),
    ],
    body: [
      new BodyTrack([
        { t: t0, v: {} },
        { t: t1, v: { headRoll: -m * 0.04, headPitch: -0.03, spineHighRoll: -m * 0.02 } },
        { t: t2, v: { headRoll: -m * 0.04 } },
        { t: t3, v: {} },
      ]),
    ],
    quiet: [t0, t1, t2, t3],
  });
}

export function guide(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const side = pickHand(ctx);
  const m = sideSign(side);
  const ph = phases(ctx, { reach: 0.7, hold: [0.8, 2.0], back: 0.8, minHold: 0.4 }, timing);
  if (!ph) return null;
  const t1 = t0 + ph.reach;
  const t2 = t1 + ph.hold;
  const t3 = t2 + ph.back;
  const { amplitude: amp, manner } = ctx.performer;
  const p: Vec3 = [
    m * rng.uniform(0.36, 0.5) * Math.sqrt(manner.spread),
    rng.uniform(0.12, 0.35) + 0.1 * (amp - 1),
    rng.uniform(0.22, 0.4) * Math.sqrt(amp),
  ];
  const dirOut = rng.uniform(0.45, 0.8);
  const sweep = rng.uniform(0, 0.06) * amp;
  const target: ArmTarget = (t, rig) => ({
    point: rig.at(J.SpineBase, [p[0] + m * sweep * smoother((t - t1) / (t2 - t1)), p[1], p[2]]),
    effector: 'hand',
    hand: rig.dir(J.SpineBase, [m * dirOut, 0.05, 1 - dirOut * 0.6]),
    palm: rig.dir(J.SpineBase, [0, 1, 0]),
    pole: rig.dir(J.SpineBase, mir([0.5, -1, -0.3], m)),
    curl: 0.05,
  });
  const look = m * rng.uniform(0.2, 0.45);
  return new TrackBehaviour({
    kind: 'guide',
    note: `palm-up guiding, ${SIDE_NAME[side]} hand`,
    appropriate: true,
    arms: [
      new ArmTrack(side, [
        { t: t0, target: null },
        { t: t1, target },
        { t: t2, target },
        { t: t3, target: null },
      ]),
    ],
    body: [
      new BodyTrack([
        { t: t0, v: {} },
        { t: t1, v: { spineHighYaw: 0.3 * look, headYaw: 0.7 * look, neckYaw: 0.2 * look } },
        { t: t2, v: { spineHighYaw: 0.3 * look, headYaw: 0.5 * look, headPitch: 0.06, neckYaw: 0.15 * look } },
        { t: t3, v: {} },
      ]),
    ],
    quiet: [t0, t1, t2, t3],
  });
}

export function point(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const side = pickHand(ctx);
  const m = sideSign(side);
  const ph = phases(ctx, { reach: 0.6, hold: [0.7, 1.8], back: 0.7, minHold: 0.4 }, timing);
  if (!ph) return null;
  const t1 = t0 + ph.reach;
  const t2 = t1 + ph.hold;
  const t3 = t2 + ph.back;
  const amp = ctx.performer.amplitude;
  const az = rng.uniform(0.25, 1.15) * Math.sqrt(ctx.performer.manner.spread);
  const el = rng.uniform(-0.3, 0.25) + 0.15 * (amp - 1);
  const aim: Vec3 = [m * Math.sin(az) * Math.cos(el), Math.sin(el), Math.cos(az) * Math.cos(el)];
  const [jS] = ARM_SLOTS[side]!;
  const reach = Math.min(1, rng.uniform(0.95, 1.0) * (0.92 + 0.08 * amp));
  const target: ArmTarget = (_t, rig) => {
    const L = rig.L;
    const len =
      (L[ARM_SLOTS[side]![1]!]! + L[ARM_SLOTS[side]![2]!]! + L[ARM_SLOTS[side]![3]!]! + L[ARM_SLOTS[side]![4]!]!) *
      reach;
    const d = rotate(rig.headingFrame(), aim);
    return {
      point: add(rig.point(jS!), scale(d, len)),
      effector: 'tip',
      hand: d,
      palm: rotate(rig.headingFrame(), normalize(mir([-0.4, -1, 0], m))),
      pole: rotate(rig.headingFrame(), normalize(mir([0.3, -1, -0.3], m))),
      curl: 0,
    };
  };
  const look = m * az * 0.6;
  return new TrackBehaviour({
    kind: 'point',
    note: `pointing, ${SIDE_NAME[side]} hand`,
    appropriate: true,
    arms: [
      new ArmTrack(side, [
        { t: t0, target: null },
        { t: t1, target },
        { t: t2, target },
        { t: t3, target: null },
      ]),
    ],
    body: [
      new BodyTrack([
        { t: t0, v: {} },
        { t: t1, v: { spineHighYaw: 0.15 * look, headYaw: 0.7 * look, headPitch: -0.5 * el } },
        { t: t2, v: { spineHighYaw: 0.15 * look, headYaw: 0.6 * look, headPitch: -0.4 * el } },
        { t: t3, v: {} },
      ]),
    ],
    quiet: [t0, t1, t2, t3],
  });
}

export function nod(ctx: PlanCtx, t0: number): Behaviour | null {
  const { rng } = ctx;
  const n = rng.int(1, 4);
  const keys: { t: number; v: { headPitch?: number; neckPitch?: number } }[] = [{ t: t0, v: {} }];
  let t = t0;
  for (let i = 0; i < n; i++) {
    const depth = rng.uniform(0.1, 0.28) * ctx.performer.amplitude * (i === 0 ? 1 : 0.75);
    t += dur(ctx, 0.26);
    keys.push({ t, v: { headPitch: 0.7 * depth, neckPitch: 0.3 * depth } });
    t += dur(ctx, 0.3);
    keys.push({ t, v: { headPitch: i === n - 1 ? 0 : 0.1 * depth } });
  }
  keys[keys.length - 1]!.v = {};
  if (t - t0 > ctx.budget) return null;
  return new TrackBehaviour({
    kind: 'nod',
    note: `nodding (${n})`,
    appropriate: true,
    body: [new BodyTrack(keys)],
    quiet: [t0, t0 + 0.2, t - 0.2, t],
  });
}

export function talk(ctx: PlanCtx, t0: number): Behaviour | null {
  const { rng } = ctx;
  const hands: Side[] = rng.chance(0.65) ? both : [pickHand(ctx)];
  const raise = dur(ctx, 0.55);
  const lower = dur(ctx, 0.6);
  const hold = Math.min(rng.uniform(2.5, 6.5), ctx.budget - raise - lower);
  if (hold < 1) return null;
  const t1 = t0 + raise;
  const t2 = t1 + hold;
  const t3 = t2 + lower;
  // Beats: quick downward strokes at a speaking rhythm.
  const beats: { t: number; a: number }[] = [];
  for (let b = t1 + rng.uniform(0, 0.4); b < t2 - 0.3; b += rng.uniform(0.35, 0.85) / Math.sqrt(ctx.performer.speed)) {
    beats.push({ t: b, a: rng.uniform(0.025, 0.06) * ctx.performer.amplitude });
  }
  const beat = (t: number) => beats.reduce((acc, b) => acc + b.a * bump(t, b.t, b.t + 0.28), 0);
  const spread = new Wobble(rng, rng.uniform(0.2, 0.45));
  const depthWob = new Wobble(rng, rng.uniform(0.15, 0.35));
  const { amplitude: amp, manner } = ctx.performer;
  const high = rng.uniform(-0.36, -0.22) + manner.handHeight;
  const out = Math.sqrt(manner.spread);
  const depth = 0.25 * Math.sqrt(amp);
  const arms = hands.map((side) => {
    const m = sideSign(side);
    const lagged = side === 1 ? 0 : 0.04;
    const target: ArmTarget = (t, rig) => ({
      point: rig.at(J.SpineShoulder, [
        m * (0.15 + 0.05 * spread.at(t)) * out,
        high - beat(t - lagged),
        depth + 0.04 * amp * depthWob.at(t),
      ]),
      effector: 'hand',
      hand: rig.dir(J.SpineShoulder, mir([-0.3, 0.2, 1], m)),
      palm: rig.dir(J.SpineShoulder, mir([-0.7, 0.6, 0], m)),
      pole: rig.dir(J.SpineShoulder, mir([0.3, -1, -0.25], m)),
      curl: 0.3,
    });
    return new ArmTrack(side, [
      { t: t0, target: null },
      { t: t1, target },
      { t: t2, target },
      { t: t3, target: null },
    ]);
  });
  const yawWob = new Wobble(rng, 0.3);
  return new TrackBehaviour({
    kind: 'talk',
    note: `talking with beat gestures (${hands.length === 2 ? 'both hands' : SIDE_NAME[hands[0]!] + ' hand'})`,
    appropriate: true,
    arms,
    extraBody: (t: number, st: BodyState) => {
      if (t <= t0 || t >= t3) return;
      st.head.pitch += 0.5 * beat(t - 0.05);
      st.head.yaw += 0.08 * yawWob.at(t) * bump(t, t0, t3);
    },
  });
}

export function clasp(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const ph = phases(ctx, { reach: 0.8, hold: [2.5, 8], back: 0.8, minHold: 1 }, timing);
  if (!ph) return null;
  const top: Side = rng.chance(0.75) ? 1 : 0;
  // Feminine styles clasp at the waist, masculine ones lower (the "fig leaf").
  const hi = rng.uniform(0.0, 0.1) + ctx.performer.manner.handHeight;
  const dp = rng.uniform(0.14, 0.2);
  const t1 = t0 + ph.reach;
  const t2 = t1 + ph.hold;
  const t3 = t2 + ph.back;
  const arms = both.map((side) => {
    const c = claspTarget(side, top, hi, dp);
    const lag = side === top ? 0.08 : 0;
    return new ArmTrack(side, [
      { t: t0, target: null },
      { t: t1 + lag, target: c },
      { t: t2 - lag, target: c },
      { t: t3, target: null },
    ]);
  });
  return new TrackBehaviour({ kind: 'clasp', note: 'hands clasped in front', appropriate: true, arms });
}

export function step(ctx: PlanCtx, t0: number): Behaviour | null {
  const { rng, performer: p } = ctx;
  const D = dur(ctx, 1.15);
  if (D > ctx.budget) return null;
  const s = p.height / 1.78;
  let dir = rng.pick([-1, 1]);
  if (Math.abs(ctx.stanceX) > 0.22) dir = -Math.sign(ctx.stanceX);
  const dx = dir * rng.uniform(0.18, 0.38) * s * Math.sqrt(p.amplitude);
  ctx.stanceX += dx;
  const lead: Side = dx > 0 ? 0 : 1;
  const lift = rng.uniform(0.04, 0.08) * s;
  const t3 = t0 + D;
  const phase = (t: number, a: number, b: number) => smoother((t - (t0 + a * D)) / ((b - a) * D));
  const lifted = (t: number, a: number, b: number) => lift * bump(t, t0 + a * D, t0 + b * D);
  return new TrackBehaviour({
    kind: 'step',
    note: `step to the ${dx > 0 ? 'left' : 'right'}`,
    appropriate: true,
    persistent: true,
    span: [t0, t3],
    // The idle layer's own stance changes wait while this step moves the feet.
    stance: (t: number) =>
      t < t3 + 0.5 ? { ref: t0, hold: ramp(t, t0, t0 + 0.15) * (1 - ramp(t, t3, t3 + 0.5)), level: 0 } : null,
    extraBody: (t: number, st: BodyState) => {
      if (t <= t0) return;
      const fLead = phase(t, 0, 0.55);
      const fRoot = phase(t, 0.1, 0.88);
      const fTrail = phase(t, 0.42, 1);
      st.root[0] += dx * fRoot;
      st.root[1] -= 0.012 * s * bump(t, t0, t3);
      st.feet[lead].pos[0] += dx * fLead;
      st.feet[lead].pos[1] += lifted(t, 0, 0.55);
      st.feet[lead].pitch += 0.25 * bump(t, t0, t0 + 0.55 * D);
      const trail = (1 - lead) as Side;
      st.feet[trail].pos[0] += dx * fTrail;
      st.feet[trail].pos[1] += lifted(t, 0.42, 1);
      st.feet[trail].pitch += 0.25 * bump(t, t0 + 0.42 * D, t3);
      // Weight on the standing foot lifts that side of the pelvis a little.
      st.pelvis.roll +=
        0.035 * (sideSign(trail) * bump(t, t0, t0 + 0.55 * D) + sideSign(lead) * bump(t, t0 + 0.42 * D, t3));
    },
  });
}
