import { add, conjugate, J, normalize, type Random, rotate, scale, sub, type Vec3 } from '../core/index.js';
import type { ArmTarget, Behaviour } from './behaviour.js';
import { ArmTrack, BodyTrack, TrackBehaviour } from './behaviour.js';
import { bump, ramp } from './curves.js';
import type { PlanCtx } from './plan.js';
import { dur, mir } from './plan.js';
import type { Rig, Side } from './rig.js';
import { ARM_SLOTS, SIDE_NAME, sideSign } from './rig.js';

/**
 * Free conversational gestures: the long tail of polite arm motion that no named behaviour covers
 * (drawing a shape in the air, beckoning, "balancing" both hands, flapping the elbows, reaching out,
 * holding the hands apart to show a size). Real people make far more arm poses than the scripted
 * gestures do, and the autoencoder must not call a pose unsuitable only because the generator never
 * made it; so this behaviour samples arm poses broadly from the whole reachable space, one or both arms,
 * with holds, sweeps and small oscillations.
 *
 * What it must never do is an inappropriate behaviour by accident. Every frame the hand target is kept
 * out of the zones those behaviours live in, measured on the live rig:
 * - the head and face (nose scratch, face touch, head scratch, hair touch, yawning): the hand stays at
 *   least HEAD_CLEARANCE from the head joint (a wave, beside the head, is at about 0.27 m);
 * - the other side of the chest close to the body (arms crossed);
 * - the hips and the pockets: low targets stay in front of the body;
 * - above the head with a straight arm (stretching).
 */

/** Metres for a 1.78 m body (scaled by the rig). */
const HEAD_CLEARANCE = 0.26;
const HIP_CLEARANCE = 0.22;
/** The fingertips may come a little closer than the hand (a nose scratch has them ~0.1 m from the head joint). */
const TIP_CLEARANCE = 0.2;

interface ArmKey {
  /** Azimuth from straight ahead towards the arm's own side, radians (negative: across the front). */
  az: number;
  /** Elevation, radians (negative: down). */
  el: number;
  /** Share of the arm's length. */
  reach: number;
  palm: Vec3;
  curl: number;
  /** Elbow pole, authored for the left arm. */
  pole: Vec3;
  /** Wrist bend: added to the arm's direction for the hand's (bounded by the rig's wrist limit). */
  bend: Vec3;
}

interface Oscillation {
  hz: number;
  /** Metres (1.78 m body), along `dir` (performer frame, authored for the left arm). */
  amp: number;
  dir: Vec3;
}

const PALMS: readonly Vec3[] = [
  [0, 1, 0],
  [0, -1, 0],
  [-1, 0, 0],
  [0, 0, 1],
  [-0.6, 0.6, 0.3],
  [1, 0, 0.2],
];

function randomKey(rng: Random): ArmKey {
  return {
    az: rng.uniform(-0.45, 1.7),
    el: rng.chance(0.15) ? rng.uniform(0.5, 1.15) : rng.uniform(-1.1, 0.55),
    reach: rng.uniform(0.4, 0.97),
    palm: rng.pick(PALMS),
    curl: rng.uniform(0, 0.9),
    pole: [rng.uniform(0.2, 1.2), -1, rng.uniform(-0.6, 0.2)],
    bend: [rng.normal(0, 0.15), rng.normal(0, 0.15), rng.normal(0, 0.15)],
  };
}

function randomOscillation(rng: Random, amplitude: number): Oscillation | null {
  if (!rng.chance(0.45)) return null;
  const d: Vec3 = [rng.normal(), rng.normal(), rng.normal()];
  return { hz: rng.uniform(0.7, 2.4), amp: rng.uniform(0.03, 0.11) * amplitude, dir: normalize(d) };
}

/** Pushes a hand target out of the inappropriate zones (see the module comment). */
function keepPolite(rig: Rig, side: Side, p: Vec3): Vec3 {
  const m = sideSign(side);
  const H = rig.headingFrame();
  const toLocal = (v: Vec3): Vec3 => rotate(conjugate(H), v);
  const chest = rig.point(J.SpineShoulder);
  // Performer-frame offset from the chest, x towards the arm's own side.
  let o = toLocal(sub(p, chest));
  o = [o[0] * m, o[1], o[2]];
  const s = rig.s;
  // Crossing the midline only far in front of the body (no hugging the chest, no hand on the other arm).
  const front = o[2];
  if (o[0] < 0.04 * s && front < 0.34 * s) o[0] = 0.04 * s;
  if (o[0] < -0.12 * s) o[0] = -0.12 * s;
  // Low hands stay in front (pockets, hips) and never go behind the back.
  if (o[1] < -0.3 * s && front < 0.22 * s) o[2] = 0.22 * s;
  if (o[2] < -0.08 * s) o[2] = -0.08 * s;
  // Not above the head (stretching).
  if (o[1] > 0.36 * s) o[1] = 0.36 * s;
  let w = add(chest, rotate(H, [o[0] * m, o[1], o[2]]));
  // The head and face: project onto the clearance sphere.
  const head = rig.point(J.Head);
  const dh = sub(w, head);
  const rh = Math.hypot(dh[0], dh[1], dh[2]);
  const minHead = HEAD_CLEARANCE * s;
  if (rh < minHead) w = add(head, scale(rh > 1e-6 ? dh : rotate(H, [m, 0, 0.3]), minHead / Math.max(rh, 1e-6)));
  // Both hips.
  for (const hip of [J.HipLeft, J.HipRight]) {
    const c = rig.point(hip);
    const d = sub(w, c);
    const r = Math.hypot(d[0], d[1], d[2]);
    if (r < HIP_CLEARANCE * s)
      w = add(c, scale(r > 1e-6 ? d : rotate(H, [0, 0, 1]), (HIP_CLEARANCE * s) / Math.max(r, 1e-6)));
  }
  return w;
}

function armTarget(side: Side, key: ArmKey, osc: Oscillation | null, t1: number, t2: number): ArmTarget {
  const m = sideSign(side);
  const aim: Vec3 = [m * Math.sin(key.az) * Math.cos(key.el), Math.sin(key.el), Math.cos(key.az) * Math.cos(key.el)];
  return (t, rig) => {
    const slots = ARM_SLOTS[side]!;
    const L = rig.L;
    const len = (L[slots[1]!]! + L[slots[2]!]! + L[slots[3]!]!) * key.reach;
    const H = rig.headingFrame();
    const d = rotate(H, aim);
    let p = add(rig.point(slots[0]!), scale(d, len));
    if (osc) {
      // Only while the pose is held, faded in and out, so the moves between keys stay smooth.
      const w = Math.sin(2 * Math.PI * osc.hz * (t - t1)) * ramp(t, t1, t1 + 0.25) * (1 - ramp(t, t2 - 0.25, t2));
      p = add(p, rotate(H, scale(mir(osc.dir, m), osc.amp * rig.s * w)));
    }
    p = keepPolite(rig, side, p);
    // The fingertips reach past the hand joint: a bent wrist must not point them at the face.
    const head = rig.point(J.Head);
    const tipLength = L[slots[4]!]!;
    const tipClear = TIP_CLEARANCE * rig.s;
    const tipDistance = (h: Vec3) => {
      const q = sub(add(p, scale(h, tipLength)), head);
      return Math.hypot(q[0], q[1], q[2]);
    };
    let hand = normalize(add(d, rotate(H, mir(key.bend, m))));
    if (tipDistance(hand) < tipClear) hand = d;
    const left = tipClear - tipDistance(hand);
    if (left > 0) p = add(p, scale(normalize(sub(add(p, scale(hand, tipLength)), head)), left));
    return {
      point: p,
      effector: 'hand',
      hand,
      palm: rotate(H, normalize(mir(key.palm, m))),
      pole: rotate(H, normalize(mir(key.pole, m))),
      curl: key.curl,
    };
  };
}

export function freeGesture(ctx: PlanCtx, t0: number): Behaviour | null {
  const { rng, performer } = ctx;
  const dominant: Side = performer.handedness === 'left' ? 0 : 1;
  const mode = rng.next();
  // Both arms mirrored (balancing, showing a size), both independent, or one arm.
  const sides: Side[] =
    mode < 0.3 ? [0, 1] : mode < 0.45 ? [0, 1] : [ctx.hand ?? (rng.chance(0.7) ? dominant : ((1 - dominant) as Side))];
  const mirrored = mode < 0.3;
  const poses = rng.int(1, 5);
  const times: number[] = [t0];
  let t = t0;
  for (let k = 0; k < poses; k++) {
    t += dur(ctx, k === 0 ? 0.6 : rng.uniform(0.3, 0.8));
    times.push(t);
    t += rng.uniform(0.15, 1.4) / Math.sqrt(performer.speed);
    times.push(t);
  }
  t += dur(ctx, 0.65);
  times.push(t);
  if (t - t0 > ctx.budget) return null;

  const shared = Array.from({ length: poses }, () => ({
    key: randomKey(rng),
    osc: randomOscillation(rng, performer.amplitude),
  }));
  const arms = sides.map((side) => {
    const keys: { t: number; target: ArmTarget }[] = [{ t: t0, target: null }];
    for (let k = 0; k < poses; k++) {
      const own = mirrored ? shared[k]! : { key: randomKey(rng), osc: randomOscillation(rng, performer.amplitude) };
      const a = times[1 + 2 * k]!;
      const b = times[2 + 2 * k]!;
      const target = armTarget(side, own.key, own.osc, a, b);
      keys.push({ t: a, target }, { t: b, target });
    }
    keys.push({ t, target: null });
    return new ArmTrack(side, keys);
  });

  // The head follows the gesture a little: a look towards the (first) hand, a tilt.
  const look = (sides.length === 1 ? sideSign(sides[0]!) : rng.pick([-1, 0, 1])) * rng.uniform(0, 0.35);
  const tilt = rng.normal(0, 0.08);
  const pitch = rng.uniform(-0.08, 0.12);
  const body = new BodyTrack([
    { t: t0, v: {} },
    {
      t: times[1]!,
      v: { headYaw: 0.6 * look, neckYaw: 0.2 * look, headRoll: tilt, headPitch: pitch, spineHighYaw: 0.15 * look },
    },
    { t: times[times.length - 2]!, v: { headYaw: 0.5 * look, neckYaw: 0.15 * look, headRoll: tilt, headPitch: pitch } },
    { t, v: {} },
  ]);
  const who = sides.length === 2 ? (mirrored ? 'both hands, mirrored' : 'both hands') : `${SIDE_NAME[sides[0]!]} hand`;
  return new TrackBehaviour({
    kind: 'gesture',
    note: `free gesture, ${poses} pose${poses > 1 ? 's' : ''}, ${who}`,
    appropriate: true,
    arms,
    body: [body],
    quiet: [t0, times[1]!, times[times.length - 2]!, t],
    extraBody: (time, st) => {
      // A little trunk involvement for big two-handed gestures.
      if (sides.length === 2) st.spineHigh.pitch += 0.03 * bump(time, t0, t);
    },
  });
}
