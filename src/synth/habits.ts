import { add, J, normalize, type PartName, REST_DIRECTION, scale, type Vec3 } from '../core/index.js';
import type { ArmTarget, Behaviour, Contact } from './behaviour.js';
import { ArmTrack, BodyTrack, TrackBehaviour } from './behaviour.js';
import { bump, ramp } from './curves.js';
import type { PlanCtx, Timing } from './plan.js';
import { phases, pickHand, mir } from './plan.js';
import type { BodyState, Landmark, Side } from './rig.js';
import { LEG_SLOTS, SIDE_NAME, sideSign } from './rig.js';

/**
 * Inappropriate behaviours: habits that are fine in private and wrong in front of a customer. Each one
 * labels the parts it moves over exactly the span in which it moves them: from the first frame the limb
 * leaves the idle pose until it is back.
 */

/** Rest pitch of the foot bone below horizontal (from the rest pose). */
const FOOT_PITCH = Math.atan2(-REST_DIRECTION[J.FootLeft]![1], REST_DIRECTION[J.FootLeft]![2]);
const ARM_PART: readonly PartName[] = ['left_arm', 'right_arm'];
const LEG_PART: readonly PartName[] = ['left_leg', 'right_leg'];
const both: Side[] = [0, 1];

interface FaceTouchSpec {
  landmark: Landmark;
  effector: 'tip' | 'hand';
  /** Offset from the landmark, head frame, left-side authored (x mirrors), metres. */
  offset: Vec3;
  /** Hand direction, head frame, left-side authored. */
  hand: Vec3;
  palm: Vec3;
  /** Elbow direction, chest frame, left-side authored. */
  pole: Vec3;
  curl: number;
  /** Rubbing / scratching: Hz and amplitude (m) along `axis` (head frame, left authored). */
  hz: number;
  amp: number;
  axis: Vec3;
}

/** A hand held on (or rubbing) one spot of the face or head, re-aimed every frame at the live head. */
function faceTarget(side: Side, spec: FaceTouchSpec, from: number, to: number): ArmTarget {
  const m = sideSign(side);
  const off = mir(spec.offset, m);
  const axis = normalize(mir(spec.axis, m));
  return (t, rig) => {
    const wob =
      spec.amp *
      Math.sin(2 * Math.PI * spec.hz * (t - from)) *
      ramp(t, from, from + 0.25) *
      (1 - ramp(t, to - 0.25, to));
    return {
      point: rig.landmark(spec.landmark, side, add(off, scale(axis, wob))),
      effector: spec.effector,
      hand: rig.dir(J.Head, mir(spec.hand, m)),
      palm: rig.dir(J.Head, mir(spec.palm, m)),
      pole: rig.dir(J.SpineShoulder, mir(spec.pole, m)),
      curl: spec.curl,
    };
  };
}

/** Reach the face, hold (rubbing/scratching), come back; the arm is labelled for the whole excursion. */
function faceHabit(
  ctx: PlanCtx,
  t0: number,
  kind: string,
  label: string,
  spec: FaceTouchSpec,
  typical: { reach: number; hold: [number, number]; back: number; minHold: number },
  timing: Timing,
  side: Side,
  head?: { pitch: number; roll: number; yaw: number },
): Behaviour | null {
  const ph = phases(ctx, typical, timing);
  if (!ph) return null;
  const t1 = t0 + ph.reach;
  const t2 = t1 + ph.hold;
  const t3 = t2 + ph.back;
  const target = faceTarget(side, spec, t1, t2);
  const contact: Contact = {
    side: SIDE_NAME[side],
    landmark: spec.landmark,
    effector: spec.effector,
    offset: mir(spec.offset, sideSign(side)),
    start: t1,
    end: t2,
  };
  const h = head ?? { pitch: 0, roll: 0, yaw: 0 };
  return new TrackBehaviour({
    kind,
    note: `${label}, ${SIDE_NAME[side]} hand`,
    appropriate: false,
    arms: [
      new ArmTrack(side, [
        { t: t0, target: null },
        { t: t1, target },
        { t: t2, target },
        { t: t3, target: null },
      ]),
    ],
    // The head leans a little into the hand (a few degrees; the arm carries the behaviour).
    body: [
      new BodyTrack([
        { t: t0, v: {} },
        { t: t1, v: { headPitch: h.pitch, headRoll: h.roll, headYaw: h.yaw } },
        { t: t2, v: { headPitch: h.pitch, headRoll: h.roll, headYaw: h.yaw } },
        { t: t3, v: {} },
      ]),
    ],
    inappropriate: [{ parts: [ARM_PART[side]!], start: t0, end: t3 }],
    contact,
    quiet: [t0, t1, t2, t3],
  });
}

/** Nose scratching (the paper's case): a fingertip rubs the side or underside of the nose. */
export function noseScratch(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const side = pickHand(ctx);
  const m = sideSign(side);
  // 0: fingertip from below (hand pointing up), 1: index finger from the side (hand across the face).
  const v = rng.next();
  const hand = normalize(add(scale([-0.3, 0.88, -0.3], 1 - v), scale([-0.85, 0.35, -0.35], v)));
  return faceHabit(
    ctx,
    t0,
    'nose-scratch',
    'nose scratching',
    {
      landmark: 'nose',
      effector: 'tip',
      offset: [0.011, -0.01, 0.008],
      hand,
      palm: [0.15, -0.35, -0.9],
      pole: [0.3, -1, rng.uniform(-0.1, 0.15)],
      curl: 0.15,
      hz: rng.uniform(2.8, 5.5),
      amp: rng.uniform(0.004, 0.011) * ctx.performer.amplitude,
      axis: [rng.uniform(-0.3, 0.5), 1, 0.2],
    },
    { reach: 0.75, hold: [0.9, 2.8], back: 0.85, minHold: 0.6 },
    timing,
    side,
    { pitch: rng.uniform(0, 0.06), roll: -m * rng.uniform(0, 0.05), yaw: m * rng.uniform(0, 0.06) },
  );
}

/** Touching the face: palm on the cheek, fingers on the chin or lips, stroking the chin. */
export function faceTouch(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const side = pickHand(ctx);
  const m = sideSign(side);
  const variant = rng.pick(['cheek-palm', 'cheek-fingers', 'chin', 'chin-stroke', 'mouth'] as const);
  const pole: Vec3 = [0.3, -1, 0.1];
  const specs: Record<typeof variant, FaceTouchSpec> = {
    'cheek-palm': {
      landmark: 'cheek',
      effector: 'hand',
      offset: [0.03, -0.01, 0],
      hand: [-0.15, 1, -0.05],
      palm: [-1, 0, 0.1],
      pole,
      curl: 0.3,
      hz: 0.8,
      amp: 0.006,
      axis: [0, 1, 0],
    },
    'cheek-fingers': {
      landmark: 'cheek',
      effector: 'tip',
      offset: [0.012, 0, 0.004],
      hand: [-0.2, 1, 0.1],
      palm: [-1, 0, 0.2],
      pole,
      curl: 0.2,
      hz: 1.5,
      amp: 0.008,
      axis: [0, 1, 0.2],
    },
    chin: {
      landmark: 'chin',
      effector: 'tip',
      offset: [0.012, -0.012, 0.012],
      hand: [-0.25, 0.7, -0.5],
      palm: [0, 0.3, -1],
      pole,
      curl: 0.35,
      hz: 0.6,
      amp: 0.004,
      axis: [0, 1, 0],
    },
    'chin-stroke': {
      landmark: 'chin',
      effector: 'tip',
      offset: [0.01, -0.015, 0.01],
      hand: [-0.25, 0.75, -0.45],
      palm: [0, 0.3, -1],
      pole,
      curl: 0.35,
      hz: 1.4,
      amp: 0.014,
      axis: [0, 1, 0.3],
    },
    mouth: {
      landmark: 'mouth',
      effector: 'tip',
      offset: [0.01, -0.004, 0.012],
      hand: [-0.35, 0.8, -0.35],
      palm: [0.1, -0.2, -1],
      pole,
      curl: 0.2,
      hz: 1.0,
      amp: 0.004,
      axis: [1, 0, 0],
    },
  };
  const label = {
    'cheek-palm': 'hand on the cheek',
    'cheek-fingers': 'touching the cheek',
    chin: 'hand on the chin',
    'chin-stroke': 'stroking the chin',
    mouth: 'touching the lips',
  }[variant];
  return faceHabit(
    ctx,
    t0,
    'face-touch',
    label,
    specs[variant],
    { reach: 0.7, hold: [1.0, 3.5], back: 0.8, minHold: 0.6 },
    timing,
    side,
    { pitch: rng.uniform(0, 0.08), roll: -m * rng.uniform(0, 0.08), yaw: 0 },
  );
}

/** Scratching the top or side of the head. */
export function headScratch(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const side = pickHand(ctx);
  const m = sideSign(side);
  const top = rng.chance(0.5);
  const spec: FaceTouchSpec = top
    ? {
        landmark: 'crown',
        effector: 'tip',
        offset: [0.03, 0.012, rng.uniform(-0.03, 0.03)],
        hand: [-0.75, 0.45, -0.1],
        palm: [-0.3, -1, 0],
        pole: [1, 0.25, 0.25],
        curl: 0.5,
        hz: rng.uniform(3.5, 6),
        amp: rng.uniform(0.01, 0.02),
        axis: [0, 0.2, 1],
      }
    : {
        landmark: 'temple',
        effector: 'tip',
        offset: [0.014, 0.045, -0.035],
        hand: [-0.45, 0.85, -0.15],
        palm: [-1, 0.15, 0],
        pole: [1, -0.1, 0.3],
        curl: 0.5,
        hz: rng.uniform(3.5, 6),
        amp: rng.uniform(0.01, 0.018),
        axis: [0, 1, 0.4],
      };
  return faceHabit(
    ctx,
    t0,
    'head-scratch',
    top ? 'scratching the top of the head' : 'scratching the side of the head',
    spec,
    { reach: 0.8, hold: [1.0, 3.0], back: 0.85, minHold: 0.6 },
    timing,
    side,
    { pitch: rng.uniform(0.02, 0.1), roll: -m * rng.uniform(0, 0.06), yaw: 0 },
  );
}

/** Touching the hair: tucking it behind the ear, or running the hand back through it. */
export function hairTouch(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const side = pickHand(ctx);
  const m = sideSign(side);
  const tuck = rng.chance(0.55);
  const reps = rng.int(1, 3);
  const reach = timing.reach ?? (0.7 / ctx.performer.speed) * rng.uniform(0.87, 1.15);
  const back = timing.back ?? (0.8 / ctx.performer.speed) * rng.uniform(0.87, 1.15);
  const pass = rng.uniform(0.45, 0.7) / ctx.performer.speed;
  const total = reach + back + pass * (2 * reps - 1);
  if (total > ctx.budget) return null;
  const a: FaceTouchSpec = tuck
    ? {
        landmark: 'temple',
        effector: 'tip',
        offset: [0.015, 0.0, 0.03],
        hand: [-0.35, 0.45, -0.8],
        palm: [-1, 0, 0],
        pole: [1, -0.4, 0.35],
        curl: 0.3,
        hz: 0,
        amp: 0,
        axis: [0, 1, 0],
      }
    : {
        landmark: 'forehead',
        effector: 'tip',
        offset: [0.03, 0.04, 0.0],
        hand: [-0.1, 0.35, -1],
        palm: [0, -1, 0],
        pole: [1, 0.1, 0.3],
        curl: 0.4,
        hz: 0,
        amp: 0,
        axis: [0, 1, 0],
      };
  const b: FaceTouchSpec = tuck
    ? { ...a, landmark: 'ear', offset: [0.018, 0.03, -0.05], hand: [-0.3, 0.2, -1] }
    : { ...a, landmark: 'back', offset: [0.0, 0.03, -0.012], hand: [-0.1, -0.4, -1] };
  const ta = faceTarget(side, a, 0, 1);
  const tb = faceTarget(side, b, 0, 1);
  const keys: { t: number; target: ArmTarget }[] = [{ t: t0, target: null }];
  let t = t0 + reach;
  keys.push({ t, target: ta });
  for (let i = 0; i < reps; i++) {
    t += pass;
    keys.push({ t, target: tb });
    if (i < reps - 1) {
      t += pass;
      keys.push({ t, target: ta });
    }
  }
  const tEnd = t + back;
  keys.push({ t: tEnd, target: null });
  return new TrackBehaviour({
    kind: 'hair-touch',
    note: `${tuck ? 'tucking hair behind the ear' : 'running a hand through the hair'}, ${SIDE_NAME[side]} hand`,
    appropriate: false,
    arms: [new ArmTrack(side, keys)],
    body: [
      new BodyTrack([
        { t: t0, v: {} },
        { t: t0 + reach, v: { headRoll: m * 0.05, headPitch: tuck ? 0 : -0.05 } },
        { t: tEnd - back, v: { headRoll: m * 0.03 } },
        { t: tEnd, v: {} },
      ]),
    ],
    inappropriate: [{ parts: [ARM_PART[side]!], start: t0, end: tEnd }],
    quiet: [t0, t0 + reach, tEnd - back, tEnd],
  });
}

/** A yawn behind the hand: the head tips back, shoulders rise, a palm covers the mouth. */
export function yawn(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const side = pickHand(ctx);
  const ph = phases(ctx, { reach: 0.7, hold: [1.3, 2.8], back: 0.9, minHold: 0.8 }, timing);
  if (!ph) return null;
  const lead = rng.uniform(0.15, 0.4) / ctx.performer.speed;
  const h0 = t0 + lead;
  const t1 = t0 + ph.reach;
  const t2 = t1 + ph.hold;
  const t3 = t2 + ph.back;
  const hEnd = t3 - rng.uniform(0.1, 0.3);
  const cover: FaceTouchSpec = {
    landmark: 'mouth',
    effector: 'hand',
    offset: [0.012, -0.005, 0.045],
    hand: [-0.85, 0.45, 0.1],
    palm: [0, 0, -1],
    pole: [0.3, -1, 0.05],
    curl: 0.25,
    hz: 0,
    amp: 0,
    axis: [1, 0, 0],
  };
  const target = faceTarget(side, cover, t1, t2);
  const back = rng.uniform(0.16, 0.32) * ctx.performer.amplitude;
  const up = { headPitch: -0.7 * back, neckPitch: -0.3 * back, spineHighPitch: -0.03, shrugL: 0.07, shrugR: 0.07 };
  return new TrackBehaviour({
    kind: 'yawn',
    note: `yawning behind the ${SIDE_NAME[side]} hand`,
    appropriate: false,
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
        { t: h0, v: {} },
        { t: t1 + 0.3, v: up },
        { t: t2 - 0.2, v: { ...up, headPitch: up.headPitch * 0.8 } },
        { t: hEnd, v: {} },
      ]),
    ],
    inappropriate: [
      { parts: [ARM_PART[side]!], start: t0, end: t3 },
      { parts: ['head'], start: h0, end: hEnd },
    ],
    contact: {
      side: SIDE_NAME[side],
      landmark: 'mouth',
      effector: 'hand',
      offset: mir(cover.offset, sideSign(side)),
      start: t1,
      end: t2,
    },
    quiet: [t0, t1, t2, t3],
  });
}

/** Arms folded across the chest, one forearm over the other. */
export function armsCrossed(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const ph = phases(ctx, { reach: 1.0, hold: [2.5, 8], back: 0.95, minHold: 1 }, timing);
  if (!ph) return null;
  const topSide: Side = rng.chance(0.5) ? 0 : 1;
  const lag = rng.uniform(0.05, 0.18);
  const t1 = t0 + ph.reach;
  const t2 = t1 + ph.hold;
  const t3 = t2 + ph.back;
  const lowY = rng.uniform(-0.27, -0.2);
  const arms = both.map((side) => {
    const m = sideSign(side);
    const top = side === topSide;
    const target: ArmTarget = (_t, rig) => ({
      point: rig.at(J.SpineShoulder, top ? [-m * 0.1, lowY + 0.04, 0.175] : [-m * 0.12, lowY, 0.13]),
      effector: 'wrist',
      hand: rig.dir(J.SpineShoulder, top ? [-m * 0.45, 0.55, -0.7] : [-m * 0.35, 0.15, -0.92]),
      palm: rig.dir(J.SpineShoulder, mir([-0.3, 0.2, -1], m)),
      pole: rig.dir(J.SpineShoulder, mir([0.35, -0.8, 0.45], m)),
      curl: top ? 0.6 : 0.2,
      shrug: 0.03,
    });
    const l = top ? lag : 0;
    return new ArmTrack(side, [
      { t: t0 + l, target: null },
      { t: t1 + l, target },
      { t: t2 - l, target },
      { t: t3 - l, target: null },
    ]);
  });
  return new TrackBehaviour({
    kind: 'arms-crossed',
    note: `arms crossed (${SIDE_NAME[topSide]} forearm on top)`,
    appropriate: false,
    arms,
    body: [
      new BodyTrack([
        { t: t0, v: {} },
        { t: t1, v: { spineHighPitch: 0.02, headPitch: -0.02 } },
        { t: t2, v: { spineHighPitch: 0.02 } },
        { t: t3, v: {} },
      ]),
    ],
    inappropriate: arms.map((a) => ({ parts: [ARM_PART[a.side]!], start: a.start, end: a.end })),
  });
}

/** Hands in the front trouser pockets (one or both). */
export function pockets(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const ph = phases(ctx, { reach: 0.8, hold: [2, 7], back: 0.8, minHold: 1 }, timing);
  if (!ph) return null;
  const hands: Side[] = rng.chance(0.6) ? both : [pickHand(ctx)];
  const t1 = t0 + ph.reach;
  const t2 = t1 + ph.hold;
  const t3 = t2 + ph.back;
  const arms = hands.map((side, i) => {
    const m = sideSign(side);
    const hip = LEG_SLOTS[side]![0]!;
    const depth = rng.uniform(0.05, 0.08);
    const target: ArmTarget = (_t, rig) => ({
      point: rig.at(hip, [m * 0.035, -0.03, depth]),
      effector: 'hand',
      hand: rig.dir(J.SpineBase, mir([-0.25, -0.9, 0.3], m)),
      palm: rig.dir(J.SpineBase, mir([-0.6, 0, -0.8], m)),
      pole: rig.dir(J.SpineBase, mir([0.5, -0.3, -0.8], m)),
      curl: 0.15,
    });
    const l = i * rng.uniform(0, 0.2);
    return new ArmTrack(side, [
      { t: t0 + l, target: null },
      { t: t1 + l, target },
      { t: t2, target },
      { t: t3, target: null },
    ]);
  });
  return new TrackBehaviour({
    kind: 'pockets',
    note: `hands in pockets (${hands.length === 2 ? 'both' : SIDE_NAME[hands[0]!]})`,
    appropriate: false,
    arms,
    inappropriate: arms.map((a) => ({ parts: [ARM_PART[a.side]!], start: a.start, end: a.end })),
  });
}

/** Hands on the hips, elbows out (one or both). */
export function handsOnHips(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const ph = phases(ctx, { reach: 0.8, hold: [2, 6], back: 0.8, minHold: 1 }, timing);
  if (!ph) return null;
  const hands: Side[] = rng.chance(0.7) ? both : [pickHand(ctx)];
  const t1 = t0 + ph.reach;
  const t2 = t1 + ph.hold;
  const t3 = t2 + ph.back;
  const arms = hands.map((side, i) => {
    const m = sideSign(side);
    const hip = LEG_SLOTS[side]![0]!;
    const up = rng.uniform(0.07, 0.11);
    const target: ArmTarget = (_t, rig) => ({
      point: rig.at(hip, [m * 0.065, up, -0.005]),
      effector: 'hand',
      hand: rig.dir(J.SpineBase, mir([-0.25, -0.5, 0.85], m)),
      palm: rig.dir(J.SpineBase, mir([-1, 0, 0], m)),
      pole: rig.dir(J.SpineBase, mir([1, -0.1, -0.55], m)),
      curl: 0.2,
    });
    const l = i * rng.uniform(0, 0.2);
    return new ArmTrack(side, [
      { t: t0 + l, target: null },
      { t: t1 + l, target },
      { t: t2, target },
      { t: t3, target: null },
    ]);
  });
  return new TrackBehaviour({
    kind: 'hands-on-hips',
    note: `hands on hips (${hands.length === 2 ? 'both' : SIDE_NAME[hands[0]!]})`,
    appropriate: false,
    arms,
    inappropriate: arms.map((a) => ({ parts: [ARM_PART[a.side]!], start: a.start, end: a.end })),
  });
}

/** A stretch: arms overhead, wide, or pulled back, with the trunk extending. */
export function stretch(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const ph = phases(ctx, { reach: 1.0, hold: [1.2, 3], back: 1.1, minHold: 0.6 }, timing);
  if (!ph) return null;
  const variant = rng.pick(['overhead', 'wide', 'back'] as const);
  const t1 = t0 + ph.reach;
  const t2 = t1 + ph.hold;
  const t3 = t2 + ph.back;
  const arms = both.map((side) => {
    const m = sideSign(side);
    const pts: Record<typeof variant, { p: Vec3; h: Vec3; n: Vec3; pole: Vec3 }> = {
      overhead: { p: [m * 0.07, 0.62, 0.0], h: [-m * 0.3, 1, -0.05], n: [-m, 0.1, 0.2], pole: [m, 0, 0.2] },
      wide: { p: [m * 0.5, 0.45, 0.05], h: [m * 0.6, 0.8, 0], n: [0, 0.1, 1], pole: [m, -0.3, 0.2] },
      back: { p: [m * 0.5, 0.02, -0.3], h: [m * 0.8, 0, -0.5], n: [0, -0.4, 1], pole: [0, -1, 0] },
    };
    const v = pts[variant];
    const target: ArmTarget = (_t, rig) => ({
      point: rig.at(J.SpineShoulder, v.p),
      effector: 'wrist',
      hand: rig.dir(J.SpineShoulder, v.h),
      palm: rig.dir(J.SpineShoulder, v.n),
      pole: rig.dir(J.SpineShoulder, v.pole),
      curl: 0.1,
      shrug: 0.05,
    });
    return new ArmTrack(side, [
      { t: t0, target: null },
      { t: t1, target },
      { t: t2, target },
      { t: t3, target: null },
    ]);
  });
  const ext = rng.uniform(0.6, 1.2) * ctx.performer.amplitude;
  const pose = {
    spineHighPitch: -0.09 * ext,
    spineLowPitch: -0.05 * ext,
    headPitch: -0.12 * ext,
    neckPitch: -0.05 * ext,
    pelvisPitch: -0.02 * ext,
  };
  return new TrackBehaviour({
    kind: 'stretch',
    note: `stretching (${variant})`,
    appropriate: false,
    arms,
    body: [
      new BodyTrack([
        { t: t0, v: {} },
        { t: t1, v: pose },
        { t: t2, v: pose },
        { t: t3, v: {} },
      ]),
    ],
    inappropriate: [{ parts: ['head', 'torso', 'left_arm', 'right_arm'], start: t0, end: t3 }],
    quiet: [t0, t1, t2, t3],
  });
}

/** Looking down at a phone held in front of the belly (one or two hands). */
export function phone(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng } = ctx;
  const ph = phases(ctx, { reach: 0.9, hold: [2, 7], back: 0.85, minHold: 1 }, timing);
  if (!ph) return null;
  const hands: Side[] = rng.chance(0.55) ? both : [pickHand(ctx)];
  const t1 = t0 + ph.reach;
  const t2 = t1 + ph.hold;
  const t3 = t2 + ph.back;
  const at: Vec3 = [rng.uniform(-0.04, 0.04), rng.uniform(-0.3, -0.17), rng.uniform(0.22, 0.32)];
  const tapHz = rng.uniform(1.5, 3.5);
  const arms = hands.map((side) => {
    const m = sideSign(side);
    const two = hands.length === 2;
    const target: ArmTarget = (t, rig) => ({
      point: rig.at(J.SpineShoulder, [
        at[0] + (two ? m * 0.045 : m * 0.01),
        at[1] + 0.004 * Math.sin(2 * Math.PI * tapHz * t) * (side === 1 ? 1 : 0),
        at[2],
      ]),
      effector: 'hand',
      hand: rig.dir(J.SpineShoulder, two ? [-m * 0.45, 0.5, 0.75] : [-m * 0.2, 0.6, 0.78]),
      palm: rig.dir(J.SpineShoulder, two ? [-m * 0.6, 0.75, 0] : [0, 1, -0.3]),
      pole: rig.dir(J.SpineShoulder, mir([0.2, -1, -0.25], m)),
      curl: 0.45,
    });
    return new ArmTrack(side, [
      { t: t0, target: null },
      { t: t1, target },
      { t: t2, target },
      { t: t3, target: null },
    ]);
  });
  const look = rng.uniform(0.35, 0.6);
  const hLead = 0.2;
  const down = { headPitch: 0.65 * look, neckPitch: 0.35 * look, spineHighPitch: 0.05 };
  return new TrackBehaviour({
    kind: 'phone',
    note: `looking down at a phone (${hands.length === 2 ? 'both hands' : SIDE_NAME[hands[0]!] + ' hand'})`,
    appropriate: false,
    arms,
    body: [
      new BodyTrack([
        { t: t0 + hLead, v: {} },
        { t: t1 + hLead, v: down },
        { t: t2, v: down },
        { t: t3 - 0.1, v: {} },
      ]),
    ],
    inappropriate: [
      ...arms.map((a) => ({ parts: [ARM_PART[a.side]!], start: a.start, end: a.end })),
      { parts: ['head'] as PartName[], start: t0 + hLead, end: t3 - 0.1 },
    ],
    quiet: [t0, t1, t2, t3],
  });
}

/** Standing with the legs crossed: one foot set down across and in front of the other, on its toes. */
export function crossLegs(ctx: PlanCtx, t0: number, timing: Timing = {}): Behaviour | null {
  const { rng, performer: p } = ctx;
  const ph = phases(ctx, { reach: 0.9, hold: [2, 7], back: 0.85, minHold: 1 }, timing);
  if (!ph) return null;
  const s = p.height / 1.78;
  const cross: Side = rng.chance(0.5) ? 0 : 1;
  const stand = (1 - cross) as Side;
  const mo = sideSign(stand);
  // Weight goes onto the standing leg first (an ordinary weight shift, not labelled), then the foot moves.
  const shift = Math.min(0.35, (0.5 / p.speed) * rng.uniform(0.8, 1.2));
  const tw = t0 - shift;
  const t1 = t0 + ph.reach;
  const t2 = t1 + ph.hold;
  const t3 = t2 + ph.back;
  const past = rng.uniform(0.03, 0.08) * s;
  const ahead = rng.uniform(0.07, 0.13) * s;
  const toe = rng.uniform(0.35, 0.7);
  const lift = rng.uniform(0.04, 0.07) * s;
  const over = rng.uniform(0.55, 0.9);
  const footLen = p.boneLength[LEG_SLOTS[cross]![3]!]!;
  const envelope = (t: number) =>
    Math.min(ramp(t, tw, t0 + 0.3 * ph.reach), 1 - ramp(t, t3 - 0.3 * ph.back, t3 + shift));
  return new TrackBehaviour({
    kind: 'cross-legs',
    note: `legs crossed (${SIDE_NAME[cross]} over)`,
    appropriate: false,
    span: [tw, t3 + shift],
    // The feet stay where they stood when the weight went over (no idle stance change under a crossed
    // leg), and the idle stance's own weight on one leg gives way to this one.
    stance: (t: number) => ({
      ref: tw,
      hold: ramp(t, tw, tw + 0.2) * (1 - ramp(t, t3, t3 + shift)),
      level: envelope(t),
    }),
    extraBody: (t: number, st: BodyState) => {
      const w = envelope(t);
      if (w <= 0) return;
      const half = Math.abs(st.feet[stand].pos[0] - st.feet[cross].pos[0]) / 2;
      st.root[0] += mo * half * over * w;
      st.pelvis.roll += mo * 0.04 * w;
      st.spineLow.roll -= mo * 0.03 * w;
      // The crossing foot: lift, forward, then across, set down on its toes beyond the standing foot
      // (and back the other way round), so it passes in front of the standing foot, not through it.
      const f = st.feet[cross];
      const standX = st.feet[stand].pos[0];
      const fwd = t < t2 ? ramp(t, t0, t0 + 0.6 * ph.reach) : 1 - ramp(t, t2 + 0.4 * ph.back, t3);
      const across = t < t2 ? ramp(t, t0 + 0.25 * ph.reach, t1) : 1 - ramp(t, t2, t2 + 0.75 * ph.back);
      const targetX = standX + mo * past;
      f.pos[0] += (targetX - f.pos[0]) * across;
      f.pos[2] += ahead * fwd;
      // On the toes: raise the ankle so the toe joint stays just above the floor.
      const pitch = toe * across;
      f.pos[1] += footLen * (Math.sin(FOOT_PITCH + pitch) - Math.sin(FOOT_PITCH)) - 0.012 * across;
      f.pos[1] += lift * (t < t2 ? bump(t, t0, t1) : bump(t, t2, t3));
      f.pitch += pitch;
      f.yaw += mo * 0.25 * across;
    },
    inappropriate: [{ parts: [...LEG_PART], start: t0, end: t3 }],
  });
}
