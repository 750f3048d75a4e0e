import { J, type Random, REST_DIRECTION } from '../core/index.js';
import { bump, clamp, Glide, smoother, Wobble } from './curves.js';
import type { Performer, StanceWidth } from './performer.js';
import type { BodyState, Rig, Side } from './rig.js';
import { euler, restArm, sideSign } from './rig.js';

/** Rest pitch of the foot bone below horizontal (from the rest pose). */
const FOOT_PITCH = Math.atan2(-REST_DIRECTION[J.FootLeft]![1], REST_DIRECTION[J.FootLeft]![2]);

/**
 * The ankles never come closer than this sideways (metres, performer frame, for any body size): the left
 * ankle stays at least this far to the left of the right one in every polite stance, so that feet
 * together or one foot ahead never look like the crossed legs of src/synth/habits.ts.
 */
export const MIN_ANKLE_GAP = 0.05;

/** Where one foot stands in a stance (performer frame, metres). */
interface FootPlace {
  x: number;
  z: number;
  /** Heading of the foot, radians (positive towards the left). */
  yaw: number;
  /** Heel raise, radians of extra toes-down pitch with the toe kept on the floor (a free leg). */
  raise: number;
}

/** A way of standing: where the feet are and which leg carries the weight. */
export interface Stance {
  width: StanceWidth;
  feet: [FootPlace, FootPlace];
  /** +1: all the weight on the left leg, -1: on the right, 0: both. */
  weight: number;
}

/**
 * A behaviour that moves the feet itself (a step, crossing the legs) holds the idle stance: `hold` in
 * [0,1] keeps the feet where the stance was at time `ref` (the idle layer's own stance changes wait),
 * `level` in [0,1] takes away the stance's weight on one leg (the behaviour sets its own).
 */
export interface StanceHold {
  ref: number;
  hold: number;
  level: number;
}

/** A stance as it is at one moment (feet possibly lifted mid-change). */
export interface StanceNow {
  feet: [FootPlace & { lift: number }, FootPlace & { lift: number }];
  weight: number;
}
const newStanceNow = (): StanceNow => ({
  feet: [
    { x: 0, z: 0, yaw: 0, raise: 0, lift: 0 },
    { x: 0, z: 0, yaw: 0, raise: 0, lift: 0 },
  ],
  weight: 0,
});

interface StanceChange {
  /** Start of the change, seconds. */
  t: number;
  /** Seconds the change takes. */
  d: number;
  /** The foot that moves first. */
  first: Side;
  to: Stance;
}

/**
 * The layer under everything: a person standing at a counter. Breathing, postural sway, weight shifts
 * from one leg to the other, stance changes (feet together, hip width, wide, one foot ahead, resting on
 * one leg) with small steps between them, head tilts held for seconds (listening), gaze changes and a
 * little arm drift. Behaviours add to it and blend away from it, so every scenario stays continuous and
 * alive between gestures. Everything here comes from the idle stream, so it is the same whatever the
 * plan is.
 */
export class IdleLayer {
  private readonly breathPhase: number;
  private readonly sway: Wobble[];
  private readonly weight: Glide;
  private readonly look: Glide;
  private readonly tilt: Glide;
  private readonly gaze: Glide;
  private readonly nodWobble: Wobble;
  private readonly tiltWobble: Wobble;
  private readonly trunkSway: Wobble;
  private readonly armWobble: Wobble[];
  /** Relaxed knees: how far below straight-leg height the root stands. */
  private readonly kneeSlack: number;
  private readonly first: Stance;
  private readonly changes: StanceChange[] = [];
  private cursor = 0;
  private readonly s: number;
  /** Foot pitch below horizontal at rest, for the heel raise. */
  private readonly footPhi: number;
  private readonly footLength: [number, number];

  constructor(
    rng: Random,
    private readonly p: Performer,
    seconds: number,
  ) {
    const r = p.style.restless;
    const m = p.manner;
    this.s = p.height / 1.78;
    this.breathPhase = rng.uniform(0, 2 * Math.PI);
    this.sway = [0.11, 0.08, 0.14, 0.1, 0.05].map((hz) => new Wobble(rng, hz * rng.uniform(0.8, 1.3)));
    this.weight = new Glide(seconds, rng.pick([-1, 0, 0, 1]) * rng.uniform(0.4, 1), (prev) => {
      let v = rng.pick([-1, 0, 1]) * rng.uniform(0.5, 1);
      if (Math.abs(v - prev) < 0.3) v = prev > 0 ? -rng.uniform(0.4, 1) : rng.uniform(0.4, 1);
      return [rng.uniform(2.5, 9) / r, rng.uniform(0.8, 1.7) / p.speed, v];
    });
    this.look = new Glide(seconds, rng.normal(0, 0.06), () => {
      const v = rng.chance(0.7) ? rng.normal(0, 0.08) : rng.pick([-1, 1]) * rng.uniform(0.18, 0.42);
      return [rng.uniform(1.2, 5.5) / r, rng.uniform(0.35, 0.8) / p.speed, clamp(v, -0.5, 0.5)];
    });
    // Head tilts held for seconds (listening, thinking), now one side, now the other, now square.
    const tiltValue = () =>
      rng.chance(0.35) ? rng.normal(0, 0.03) : rng.pick([-1, 1]) * Math.min(0.26, rng.uniform(0.05, 0.24) * m.headTilt);
    this.tilt = new Glide(seconds, tiltValue(), () => [
      rng.uniform(1.5, 7) / Math.sqrt(r),
      rng.uniform(0.4, 1.1) / p.speed,
      tiltValue(),
    ]);
    // Where the eyes go: the counter, the customer, a little up.
    this.gaze = new Glide(seconds, rng.normal(0, 0.04), () => [
      rng.uniform(2, 8) / r,
      rng.uniform(0.4, 0.9) / p.speed,
      clamp(rng.normal(0.01, 0.05), -0.1, 0.13),
    ]);
    this.nodWobble = new Wobble(rng, rng.uniform(0.15, 0.3));
    this.tiltWobble = new Wobble(rng, rng.uniform(0.1, 0.25));
    this.trunkSway = new Wobble(rng, rng.uniform(0.04, 0.09));
    this.armWobble = [0, 1, 2, 3, 4, 5].map(() => new Wobble(rng, rng.uniform(0.08, 0.2)));
    this.kneeSlack = rng.uniform(0.0005, 0.012) + m.kneeBend;
    this.footPhi = FOOT_PITCH + p.style.footPitch;
    this.footLength = [p.boneLength[J.FootLeft]!, p.boneLength[J.FootRight]!];

    // The home stance, then changes now and then: a step to another stance, or just the weight moved.
    this.first = this.homeStance(rng);
    let prev = this.first;
    let t = rng.uniform(0.3, 1.2) * m.stanceChange;
    while (t < seconds + 1) {
      const to = rng.chance(0.3) ? this.reweigh(rng, prev) : this.drawStance(rng);
      const d = rng.uniform(0.8, 1.3) / p.speed;
      // The free foot moves first; from both feet, either.
      const first: Side = prev.weight > 0.3 ? 1 : prev.weight < -0.3 ? 0 : rng.chance(0.5) ? 0 : 1;
      this.changes.push({ t, d, first, to });
      prev = to;
      t += d + (rng.uniform(0.4, 1.6) * m.stanceChange) / Math.sqrt(r);
    }
  }

  private foot(x: number, z: number, yaw: number): FootPlace {
    return { x, z, yaw, raise: 0 };
  }

  /** Weight on one leg: the free foot's heel comes up a little, the foot a little ahead and turned out. */
  private loadLeg(rng: Random, st: Stance, weight: number, placeFree = true): void {
    st.weight = weight;
    if (Math.abs(weight) < 0.5) return;
    const free: Side = weight > 0 ? 1 : 0;
    const f = st.feet[free];
    f.raise = rng.uniform(0.03, 0.22);
    if (!placeFree) return;
    f.z += rng.uniform(0, 0.05) * this.s;
    f.yaw += sideSign(free) * rng.uniform(0, 0.15);
  }

  private drawWeight(rng: Random): number {
    return rng.chance(this.p.manner.oneLegChance) ? rng.pick([-1, 1]) * rng.uniform(0.6, 1) : rng.uniform(-0.25, 0.25);
  }

  private homeStance(rng: Random): Stance {
    const p = this.p;
    const half = Math.max(p.stanceHalfWidth, MIN_ANKLE_GAP / 2 + 0.003);
    const st: Stance = {
      width: half < 0.055 * this.s ? 'together' : half > 0.12 * this.s ? 'wide' : 'hip',
      feet: [this.foot(half, p.stagger / 2, p.toeOut), this.foot(-half, -p.stagger / 2, -p.toeOut)],
      weight: 0,
    };
    this.loadLeg(rng, st, this.drawWeight(rng));
    return st;
  }

  private drawStance(rng: Random): Stance {
    const p = this.p;
    const s = this.s;
    const w = p.manner.stanceWidth;
    const x = rng.next() * (w.together + w.hip + w.wide);
    const width: StanceWidth = x < w.together ? 'together' : x < w.together + w.hip ? 'hip' : 'wide';
    const hipX = p.boneLength[J.HipLeft]! * 0.857;
    let half =
      width === 'together'
        ? rng.uniform(0.03, 0.05) * s
        : width === 'hip'
          ? hipX * rng.uniform(0.85, 1.35)
          : hipX * rng.uniform(1.6, 2.8);
    half = Math.max(half, MIN_ANKLE_GAP / 2 + 0.003);
    const centre = rng.uniform(-0.012, 0.012) * s;
    const stagger =
      (rng.chance(p.manner.staggerChance) ? rng.pick([-1, 1]) * rng.uniform(0.1, 0.25) : rng.uniform(-0.03, 0.03)) * s;
    const minToe = width === 'together' ? 0.05 : -0.05;
    const toe = () => clamp(p.toeOut + rng.normal(0, 0.08), minToe, 0.7);
    const st: Stance = {
      width,
      feet: [this.foot(centre + half, stagger / 2, toe()), this.foot(centre - half, -stagger / 2, -toe())],
      weight: 0,
    };
    this.loadLeg(rng, st, this.drawWeight(rng));
    return st;
  }

  /** The same feet with the weight moved (no step). */
  private reweigh(rng: Random, prev: Stance): Stance {
    const st: Stance = {
      width: prev.width,
      feet: [
        { ...prev.feet[0], raise: 0 },
        { ...prev.feet[1], raise: 0 },
      ],
      weight: 0,
    };
    this.loadLeg(rng, st, this.drawWeight(rng), false);
    return st;
  }

  /** The stance at time t, changes included (feet lifted while they move), written into `out`. */
  stanceAt(t: number, out: StanceNow = newStanceNow()): StanceNow {
    const c = this.changes;
    if (this.cursor > 0 && c[this.cursor - 1]!.t > t) this.cursor = 0;
    while (this.cursor < c.length && c[this.cursor]!.t <= t) this.cursor++;
    const k = this.cursor - 1;
    if (k < 0 || t >= c[k]!.t + c[k]!.d) {
      const st = k < 0 ? this.first : c[k]!.to;
      for (const side of [0, 1] as const) {
        const f = st.feet[side];
        const o = out.feet[side];
        o.x = f.x;
        o.z = f.z;
        o.yaw = f.yaw;
        o.raise = f.raise;
        o.lift = 0;
      }
      out.weight = st.weight;
      return out;
    }
    const from = k >= 1 ? c[k - 1]!.to : this.first;
    const ch = c[k]!;
    const u = (t - ch.t) / ch.d;
    let weight = from.weight + (ch.to.weight - from.weight) * smoother(u);
    for (const side of [0, 1] as const) {
      const a = from.feet[side];
      const b = ch.to.feet[side];
      const lo = side === ch.first ? 0 : 0.45;
      const hi = side === ch.first ? 0.55 : 1;
      const v = smoother((u - lo) / (hi - lo));
      const dist = Math.hypot(b.x - a.x, b.z - a.z);
      const moves = dist > 0.003 || Math.abs(b.yaw - a.yaw) > 0.02;
      const o = out.feet[side];
      o.x = a.x + (b.x - a.x) * v;
      o.z = a.z + (b.z - a.z) * v;
      o.yaw = a.yaw + (b.yaw - a.yaw) * v;
      o.raise = a.raise + (b.raise - a.raise) * v;
      o.lift = moves ? Math.min(0.035 * this.s, 0.012 * this.s + 0.25 * dist) * bump(u, lo, hi) : 0;
      // While a foot is up, the weight is on the other one.
      if (moves) weight -= sideSign(side) * 0.6 * bump(u, lo, hi);
    }
    out.weight = clamp(weight, -1.2, 1.2);
    return out;
  }

  private readonly live = newStanceNow();
  private readonly held = newStanceNow();

  /** The stance used at t: the changing one, or the one a behaviour holds. */
  private stance(t: number, hold: StanceHold | null): StanceNow {
    const live = this.stanceAt(t, this.live);
    if (!hold || (hold.hold <= 0 && hold.level <= 0)) return live;
    const held = hold.hold > 0 ? this.stanceAt(hold.ref, this.held) : live;
    const h = clamp(hold.hold, 0, 1);
    const level = clamp(hold.level, 0, 1);
    for (const side of [0, 1] as const) {
      const a = live.feet[side];
      const b = held.feet[side];
      const dist = Math.hypot(b.x - a.x, b.z - a.z);
      // A held stance that has changed meanwhile is let go with the foot lifted a little.
      const lift = Math.min(0.02 * this.s, 0.5 * dist) * 4 * h * (1 - h);
      a.x += (b.x - a.x) * h;
      a.z += (b.z - a.z) * h;
      a.yaw += (b.yaw - a.yaw) * h;
      a.raise = (a.raise + (b.raise - a.raise) * h) * (1 - level);
      a.lift = a.lift * (1 - h) + lift;
    }
    live.weight = (live.weight + (held.weight - live.weight) * h) * (1 - level);
    return live;
  }

  /**
   * Fresh state for time t (trunk, head, feet), with the head turns damped by `quietHead` in [0,1] and
   * the stance held by a behaviour that moves the feet itself.
   */
  body(t: number, quietHead: number, hold: StanceHold | null = null): BodyState {
    const p = this.p;
    const m = p.manner;
    const r = p.style.restless;
    const s = this.s;
    const breath = Math.sin(2 * Math.PI * p.style.breathHz * t + this.breathPhase);
    const [w0, w1, w2, w3, w4] = this.sway.map((w) => w.at(t)) as [number, number, number, number, number];
    const ws = this.weight.at(t);
    const look = this.look.at(t) * (1 - quietHead);
    const sway = this.trunkSway.at(t);
    const stance = this.stance(t, hold);
    const W = stance.weight;
    const half = Math.abs(stance.feet[0].x - stance.feet[1].x) / 2;
    // Resting on one leg: the pelvis moves over it and drops on the free side, the trunk comes back upright.
    const hip = clamp(m.hipSway, 0.4, 2.5);
    const shift = W * Math.min(0.03 * s + 0.5 * half, 0.065 * s) * Math.sqrt(hip);
    const centre = (stance.feet[0].x + stance.feet[1].x) / 2;
    const tilt =
      this.tilt.at(t) * (1 - 0.5 * quietHead) +
      p.style.headRoll +
      0.02 * this.tiltWobble.at(t) * (1 - 0.7 * quietHead) +
      ws * 0.015;
    const roll = clamp(tilt - 0.5 * p.style.trunkRoll, -0.3, 0.3);
    const gaze = this.gaze.at(t) * (1 - 0.6 * quietHead);
    const slouch = p.style.slouch;

    const st: BodyState = {
      root: [
        centre + 0.006 * r * s * w0 + ws * 0.032 * s + shift,
        p.standHeight - this.kneeSlack,
        0.008 * r * s * w1 + 0.25 * (stance.feet[0].z + stance.feet[1].z),
      ],
      heading: 0.025 * r * w4,
      // A positive pelvis pitch tips the trunk forward (as in a bow). `lean` enters negatively and is given
      // back at neck and head; a stoop tips the trunk forward at the hips, the eyes kept about level.
      pelvis: euler(
        -p.style.lean + p.style.stoop + 0.01 * r * w2,
        ws * 0.03 + W * 0.03,
        (ws * 0.045 + W * 0.055) * hip + 0.006 * r * w3 + p.style.hipTilt,
      ),
      spineLow: euler(
        0.2 * slouch - 0.006 * r * w2 - 0.004 * breath + 0.008 * r * sway,
        0,
        (-ws * 0.032 - W * 0.045) * hip - 0.004 * r * w3 - p.style.hipTilt + 0.6 * p.style.trunkRoll + 0.012 * r * sway,
      ),
      spineHigh: euler(
        0.8 * slouch - 0.009 * breath,
        -ws * 0.01 + p.style.trunkYaw,
        -ws * 0.012 - W * 0.01 + 0.4 * p.style.trunkRoll,
      ),
      // The head is carried forward and lifted back towards level over a rounded back.
      neck: euler(
        0.6 * p.style.lean - 0.3 * p.style.stoop + p.style.neckPitch + 0.15 * slouch + 0.3 * gaze + 0.004 * breath,
        0.35 * look,
        m.neckShare * roll,
      ),
      head: euler(
        p.style.headPitch +
          0.4 * p.style.lean -
          0.55 * p.style.stoop -
          0.75 * slouch -
          0.5 * p.style.neckPitch +
          0.7 * gaze +
          0.028 * this.nodWobble.at(t) * (1 - 0.7 * quietHead) +
          0.006 * breath,
        0.65 * look + p.style.headYaw,
        (1 - m.neckShare) * roll,
      ),
      shrug: [0.012 * breath, 0.012 * breath],
      feet: [this.footState(0, stance), this.footState(1, stance)],
      arms: [restArm(), restArm()],
    };
    return st;
  }

  /** Ankle position and foot angles for one foot of the stance (a raised heel keeps the toe on the floor). */
  private footState(side: Side, stance: StanceNow): BodyState['feet'][0] {
    const p = this.p;
    const f = stance.feet[side];
    const phi = Math.min(this.footPhi + f.raise, 1.3);
    const up = this.footLength[side] * (Math.sin(phi) - Math.sin(this.footPhi));
    return {
      pos: [f.x, p.ankleHeight + up + f.lift, f.z],
      yaw: f.yaw,
      pitch: p.style.footPitch + (phi - this.footPhi) + 0.15 * (f.lift / (0.035 * this.s)),
    };
  }

  /** Relaxed hanging arms (needs the trunk already solved into the rig). */
  arms(t: number, st: BodyState, rig: Rig): void {
    const p = this.p;
    const a = this.armWobble.map((w) => w.at(t));
    for (const side of [0, 1] as const) {
      const k = side * 3;
      st.arms[side] = rig.hangingArm(
        side,
        p.style.armAbduct + 0.02 * a[k]!,
        p.style.elbowFlex + 0.06 * a[k + 1]!,
        0.03 + 0.035 * a[k + 2]!,
        st.shrug[side],
        p.style.wristFlex,
      );
    }
  }
}
