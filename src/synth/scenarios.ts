import { DecorumError, type PartName } from '../core/index.js';
import type { Behaviour } from './behaviour.js';
import { freeGesture } from './free-gestures.js';
import { bow, clasp, guide, nod, point, step, talk, wave } from './gestures.js';
import {
  armsCrossed,
  crossLegs,
  faceTouch,
  hairTouch,
  handsOnHips,
  headScratch,
  noseScratch,
  phone,
  pockets,
  stretch,
  yawn,
} from './habits.js';
import type { PlanCtx, Timing } from './plan.js';

/**
 * Scenarios: a receptionist's working day, one behaviour at a time (embedded in appropriate motion,
 * so every run has both classes), a random day that strings them together, and the scripted
 * "receptionist" demo.
 */
export interface BehaviourInfo {
  name: string;
  appropriate: boolean;
  /** Parts it labels inappropriate (one arm of the two for one-handed habits). */
  parts: readonly PartName[];
  description: string;
  make: (ctx: PlanCtx, t0: number, timing?: Timing) => Behaviour | null;
}

const ARMS: PartName[] = ['left_arm', 'right_arm'];

export const BEHAVIOURS: readonly BehaviourInfo[] = [
  {
    name: 'bow-15',
    appropriate: true,
    parts: [],
    description: 'a light bow of about 15 degrees',
    make: (c, t, k) => bow(c, t, 15, k),
  },
  {
    name: 'bow-30',
    appropriate: true,
    parts: [],
    description: 'a bow of about 30 degrees (greeting)',
    make: (c, t, k) => bow(c, t, 30, k),
  },
  {
    name: 'bow-45',
    appropriate: true,
    parts: [],
    description: 'a deep bow of about 45 degrees (thanks, apology)',
    make: (c, t, k) => bow(c, t, 45, k),
  },
  { name: 'wave', appropriate: true, parts: [], description: 'a greeting wave', make: wave },
  { name: 'guide', appropriate: true, parts: [], description: 'palm-up guiding ("this way, please")', make: guide },
  { name: 'point', appropriate: true, parts: [], description: 'pointing at something', make: point },
  { name: 'nod', appropriate: true, parts: [], description: 'nodding', make: (c, t) => nod(c, t) },
  { name: 'talk', appropriate: true, parts: [], description: 'talking with beat gestures', make: (c, t) => talk(c, t) },
  { name: 'clasp', appropriate: true, parts: [], description: 'hands clasped in front', make: clasp },
  { name: 'step', appropriate: true, parts: [], description: 'a step to the side', make: (c, t) => step(c, t) },
  {
    name: 'gesture',
    appropriate: true,
    parts: [],
    description: 'free conversational gestures: drawing in the air, beckoning, balancing, showing a size',
    make: (c, t) => freeGesture(c, t),
  },
  {
    name: 'nose-scratch',
    appropriate: false,
    parts: ARMS,
    description: "scratching the nose with either hand (the paper's case)",
    make: noseScratch,
  },
  {
    name: 'face-touch',
    appropriate: false,
    parts: ARMS,
    description: 'touching the face: cheek, chin, lips',
    make: faceTouch,
  },
  { name: 'head-scratch', appropriate: false, parts: ARMS, description: 'scratching the head', make: headScratch },
  { name: 'hair-touch', appropriate: false, parts: ARMS, description: 'touching the hair', make: hairTouch },
  { name: 'yawn', appropriate: false, parts: [...ARMS, 'head'], description: 'yawning behind a hand', make: yawn },
  { name: 'arms-crossed', appropriate: false, parts: ARMS, description: 'arms crossed', make: armsCrossed },
  { name: 'pockets', appropriate: false, parts: ARMS, description: 'hands in the pockets', make: pockets },
  { name: 'hands-on-hips', appropriate: false, parts: ARMS, description: 'hands on the hips', make: handsOnHips },
  {
    name: 'cross-legs',
    appropriate: false,
    parts: ['left_leg', 'right_leg'],
    description: 'crossing the legs while standing',
    make: crossLegs,
  },
  { name: 'stretch', appropriate: false, parts: ['head', 'torso', ...ARMS], description: 'stretching', make: stretch },
  { name: 'phone', appropriate: false, parts: ['head', ...ARMS], description: 'looking down at a phone', make: phone },
];

export interface Scenario {
  name: string;
  description: string;
  /** True when nothing in it is inappropriate. */
  appropriate: boolean;
  /** Parts its labels can name. */
  parts: readonly PartName[];
  /** Shortest run that holds its behaviour once between appropriate motion. */
  minSeconds: number;
  /** The behaviours, in time order (the idle layer runs under all of them). */
  plan(ctx: PlanCtx, seconds: number): Behaviour[];
}

const APPROPRIATE = BEHAVIOURS.filter((b) => b.appropriate);
const INAPPROPRIATE = BEHAVIOURS.filter((b) => !b.appropriate);
/** Gestures mixed between repetitions of a habit, so "moving" never means "inappropriate". */
const FILLERS = APPROPRIATE.filter((b) => b.name !== 'step');
const TAIL = 1.0;

/** The behaviour again and again, with idle (and now and then an appropriate gesture) between. */
function repeated(info: BehaviourInfo): Scenario {
  return {
    name: info.name,
    description: info.description + (info.appropriate ? '' : ', between appropriate motion'),
    appropriate: info.appropriate,
    parts: info.parts,
    minSeconds: info.appropriate ? 5 : 7,
    plan(ctx, seconds) {
      const { rng } = ctx;
      const out: Behaviour[] = [];
      let t = Math.min(rng.uniform(1.2, 3), 0.2 * seconds);
      const place = (b: BehaviourInfo): Behaviour | null => {
        ctx.budget = seconds - TAIL - t;
        if (ctx.budget <= 0) return null;
        const made = b.make(ctx, t);
        if (!made || made.end > seconds - TAIL || made.start < 0.3) return null;
        out.push(made);
        t = made.end + rng.uniform(1.0, 3.5);
        return made;
      };
      while (place(info)) {
        if (!info.appropriate && rng.chance(0.35)) place(rng.pick(FILLERS));
      }
      if (!out.some((b) => b.kind === info.name)) {
        throw new DecorumError(`is too short for scenario "${info.name}" (needs about ${this.minSeconds} s or more)`, {
          field: 'seconds',
        });
      }
      return out;
    },
  };
}

export const SCENARIOS: readonly Scenario[] = [
  {
    name: 'idle',
    description: 'standing idle: breathing, weight shifts, small head turns',
    appropriate: true,
    parts: [],
    minSeconds: 1,
    plan: () => [],
  },
  ...BEHAVIOURS.map(repeated),
  {
    name: 'day',
    description: 'a mixed day: random appropriate and inappropriate behaviours with idle between',
    appropriate: false,
    parts: ['head', 'torso', 'left_arm', 'right_arm', 'left_leg', 'right_leg'],
    minSeconds: 10,
    plan(ctx, seconds) {
      const { rng } = ctx;
      const out: Behaviour[] = [];
      let t = Math.min(rng.uniform(1, 3), 0.2 * seconds);
      let misses = 0;
      while (t < seconds - TAIL && misses < 6) {
        const info = rng.pick(rng.chance(0.55) ? APPROPRIATE : INAPPROPRIATE);
        ctx.budget = seconds - TAIL - t;
        const b = info.make(ctx, t);
        if (!b || b.end > seconds - TAIL || b.start < 0.3) {
          misses++;
          continue;
        }
        out.push(b);
        t = b.end + rng.uniform(0.8, 4);
      }
      return out;
    },
  },
  {
    name: 'receptionist',
    description:
      'the demo: idle, a bow, a greeting wave, a right-hand nose scratch (about 12-16 s), idle, a face touch, idle',
    appropriate: false,
    parts: ['left_arm', 'right_arm'],
    minSeconds: 30,
    plan(ctx, seconds) {
      if (seconds < this.minSeconds) {
        throw new DecorumError(`is too short for scenario "receptionist" (needs ${this.minSeconds} s or more)`, {
          field: 'seconds',
        });
      }
      const forced = ctx.hand;
      const made = (b: Behaviour | null): Behaviour => {
        if (!b) throw new Error('receptionist script does not fit its own timing');
        return b;
      };
      ctx.budget = 10;
      const out = [made(bow(ctx, 2.0, 30, { reach: 0.9, hold: 0.6, back: 1.1 }))];
      out.push(made(wave(ctx, 6.2, { reach: 0.55, hold: 1.3, back: 0.65 })));
      ctx.hand = forced ?? 1;
      out.push(made(noseScratch(ctx, 12.0, { reach: 0.8, hold: 2.4, back: 0.8 })));
      ctx.hand = forced;
      out.push(made(faceTouch(ctx, 21.5, { reach: 0.75, hold: 2.5, back: 0.85 })));
      return out;
    },
  },
];

export function scenarioByName(name: string): Scenario {
  const s = SCENARIOS.find((x) => x.name === name);
  if (!s)
    throw new DecorumError(`unknown scenario "${name}" (one of: ${SCENARIOS.map((x) => x.name).join(', ')})`, {
      field: 'scenario',
    });
  return s;
}
