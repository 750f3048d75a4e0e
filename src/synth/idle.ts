import type { Random } from '../core/random.js';
import { clamp, Glide, Wobble } from './curves.js';
import type { Performer } from './performer.js';
import type { BodyState, Rig } from './rig.js';
import { euler, restArm } from './rig.js';

/**
 * The layer under everything: a person standing at a counter. Breathing, postural sway, weight shifts
 * from one leg to the other, small head turns and a little arm drift. Behaviours add to it and blend
 * away from it, so every scenario stays continuous and alive between gestures.
 */
export class IdleLayer {
  private readonly breathPhase: number;
  private readonly sway: Wobble[];
  private readonly weight: Glide;
  private readonly look: Glide;
  private readonly nodWobble: Wobble;
  private readonly tiltWobble: Wobble;
  private readonly armWobble: Wobble[];
  /** Relaxed knees: how far below straight-leg height the root stands. */
  private readonly kneeSlack: number;

  constructor(rng: Random, private readonly p: Performer, seconds: number) {
    const r = p.style.restless;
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
    this.nodWobble = new Wobble(rng, rng.uniform(0.15, 0.3));
    this.tiltWobble = new Wobble(rng, rng.uniform(0.1, 0.25));
    this.armWobble = [0, 1, 2, 3, 4, 5].map(() => new Wobble(rng, rng.uniform(0.08, 0.2)));
    this.kneeSlack = rng.uniform(0.0005, 0.012);
  }

  /** Fresh state for time t (trunk, head, feet), with the head turns damped by `quietHead` in [0,1]. */
  body(t: number, quietHead: number): BodyState {
    const p = this.p;
    const r = p.style.restless;
    const s = p.height / 1.78;
    const breath = Math.sin(2 * Math.PI * p.style.breathHz * t + this.breathPhase);
    const [w0, w1, w2, w3, w4] = this.sway.map((w) => w.at(t)) as [number, number, number, number, number];
    const ws = this.weight.at(t);
    const look = this.look.at(t) * (1 - quietHead);

    const st: BodyState = {
      root: [0.006 * r * s * w0 + ws * 0.032 * s, p.standHeight - this.kneeSlack, 0.008 * r * s * w1],
      heading: 0.025 * r * w4,
      // The pelvis pitch is positive backwards: a forward lean is a negative pitch, given back at neck and head.
      pelvis: euler(-p.style.lean + 0.01 * r * w2, ws * 0.03, ws * 0.045 + 0.006 * r * w3 + p.style.hipTilt),
      spineLow: euler(-0.006 * r * w2 - 0.004 * breath, 0, -ws * 0.032 - 0.004 * r * w3 - p.style.hipTilt),
      spineHigh: euler(p.style.slouch - 0.009 * breath, -ws * 0.01, -ws * 0.012),
      neck: euler(0.6 * p.style.lean + 0.004 * breath, 0.35 * look, 0),
      head: euler(
        p.style.headPitch + 0.4 * p.style.lean + 0.028 * this.nodWobble.at(t) * (1 - 0.7 * quietHead) + 0.006 * breath,
        0.65 * look + p.style.headYaw,
        p.style.headRoll + 0.02 * this.tiltWobble.at(t) * (1 - 0.7 * quietHead) + ws * 0.015,
      ),
      shrug: [0.012 * breath, 0.012 * breath],
      feet: [
        { pos: [p.stanceHalfWidth, p.ankleHeight, p.stagger / 2], yaw: p.toeOut, pitch: p.style.footPitch },
        { pos: [-p.stanceHalfWidth, p.ankleHeight, -p.stagger / 2], yaw: -p.toeOut, pitch: p.style.footPitch },
      ],
      arms: [restArm(), restArm()],
    };
    return st;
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
