import { type PartName, type Quat, slerp } from '../core/index.js';
import { smoother } from './curves.js';
import type { BodyState, Landmark, Reach, Rig, Side } from './rig.js';
import { blendArm } from './rig.js';
import type { StanceHold } from './idle.js';

const quatAngle = (q: Quat): number => 2 * Math.acos(Math.min(1, Math.abs(q[3])));

/**
 * A behaviour is one thing the performer does (a bow, a nose scratch): a span of time over which it
 * moves some channels away from the idle layer and back. Inappropriate behaviours say which body parts
 * are at fault and when, and those spans become the label file, so labels cover exactly the frames in
 * which the behaviour moves the body.
 */
export interface PartSpan {
  parts: PartName[];
  /** Seconds; the span is the open interval (start, end). */
  start: number;
  end: number;
}

/** When a hand is on a face landmark (for tests and the model card's per-behaviour numbers). */
export interface Contact {
  side: 'left' | 'right';
  landmark: Landmark;
  /** Which joint touches it. */
  effector: 'tip' | 'hand';
  /** Where exactly, from the landmark: head frame, metres for an average head (mirrored already). */
  offset: [number, number, number];
  start: number;
  end: number;
}

export interface Behaviour {
  readonly kind: string;
  /** Human-readable, e.g. "nose scratch, right hand"; becomes the label segment's note. */
  readonly note: string;
  readonly appropriate: boolean;
  /** The behaviour moves the body only inside (start, end) (persistent ones keep their end state). */
  readonly start: number;
  readonly end: number;
  readonly inappropriate: readonly PartSpan[];
  readonly contact?: Contact;
  /** Runs body() after `end` too (a step leaves the performer where they stepped to). */
  readonly persistent?: boolean;
  /** How much to calm the idle layer's head turns, in [0,1]. */
  quietHead?(t: number): number;
  /** Behaviours that move the feet themselves hold the idle layer's stance (see StanceHold). */
  stance?(t: number): StanceHold | null;
  /** Trunk, head, root and feet (before the trunk is solved). */
  body?(t: number, st: BodyState): void;
  /** Arms (after the trunk is solved, so face and hip anchors are known). */
  arms?(t: number, st: BodyState, rig: Rig): void;
}

/** Additive channels a behaviour can move, radians or metres (performer frame). */
export interface Channels {
  pelvisPitch?: number;
  pelvisYaw?: number;
  pelvisRoll?: number;
  spineLowPitch?: number;
  spineLowYaw?: number;
  spineLowRoll?: number;
  spineHighPitch?: number;
  spineHighYaw?: number;
  spineHighRoll?: number;
  neckPitch?: number;
  neckYaw?: number;
  neckRoll?: number;
  headPitch?: number;
  headYaw?: number;
  headRoll?: number;
  rootX?: number;
  rootY?: number;
  rootZ?: number;
  shrugL?: number;
  shrugR?: number;
}
type ChannelName = keyof Channels;
const CHANNELS: ChannelName[] = [
  'pelvisPitch',
  'pelvisYaw',
  'pelvisRoll',
  'spineLowPitch',
  'spineLowYaw',
  'spineLowRoll',
  'spineHighPitch',
  'spineHighYaw',
  'spineHighRoll',
  'neckPitch',
  'neckYaw',
  'neckRoll',
  'headPitch',
  'headYaw',
  'headRoll',
  'rootX',
  'rootY',
  'rootZ',
  'shrugL',
  'shrugR',
];

export function addChannels(st: BodyState, c: Channels, w = 1): void {
  st.pelvis.pitch += w * (c.pelvisPitch ?? 0);
  st.pelvis.yaw += w * (c.pelvisYaw ?? 0);
  st.pelvis.roll += w * (c.pelvisRoll ?? 0);
  st.spineLow.pitch += w * (c.spineLowPitch ?? 0);
  st.spineLow.yaw += w * (c.spineLowYaw ?? 0);
  st.spineLow.roll += w * (c.spineLowRoll ?? 0);
  st.spineHigh.pitch += w * (c.spineHighPitch ?? 0);
  st.spineHigh.yaw += w * (c.spineHighYaw ?? 0);
  st.spineHigh.roll += w * (c.spineHighRoll ?? 0);
  st.neck.pitch += w * (c.neckPitch ?? 0);
  st.neck.yaw += w * (c.neckYaw ?? 0);
  st.neck.roll += w * (c.neckRoll ?? 0);
  st.head.pitch += w * (c.headPitch ?? 0);
  st.head.yaw += w * (c.headYaw ?? 0);
  st.head.roll += w * (c.headRoll ?? 0);
  st.root[0] += w * (c.rootX ?? 0);
  st.root[1] += w * (c.rootY ?? 0);
  st.root[2] += w * (c.rootZ ?? 0);
  st.shrug[0] += w * (c.shrugL ?? 0);
  st.shrug[1] += w * (c.shrugR ?? 0);
}

/** Finds k with keys[k].t <= t < keys[k+1].t (keys sorted by t); -1 outside. */
function segmentOf(keys: readonly { t: number }[], t: number): number {
  if (keys.length < 2 || t <= keys[0]!.t || t >= keys[keys.length - 1]!.t) return -1;
  let k = 0;
  while (k + 2 < keys.length && keys[k + 1]!.t <= t) k++;
  return k;
}

/** Keyframed body channels, minimum-jerk between keys; zero before the first key and after the last. */
export class BodyTrack {
  constructor(
    readonly keys: readonly { t: number; v: Channels }[],
    readonly holdLast = false,
  ) {}
  get start(): number {
    return this.keys[0]!.t;
  }
  get end(): number {
    return this.keys[this.keys.length - 1]!.t;
  }
  apply(t: number, st: BodyState): void {
    if (this.holdLast && t >= this.end) {
      addChannels(st, this.keys[this.keys.length - 1]!.v);
      return;
    }
    const k = segmentOf(this.keys, t);
    if (k < 0) return;
    const a = this.keys[k]!;
    const b = this.keys[k + 1]!;
    const u = smoother((t - a.t) / (b.t - a.t));
    const mix: Channels = {};
    for (const c of CHANNELS) {
      const va = a.v[c] ?? 0;
      const vb = b.v[c] ?? 0;
      if (va !== 0 || vb !== 0) mix[c] = va + (vb - va) * u;
    }
    addChannels(st, mix);
  }
}

/** Where an arm is at a key: a reach solved live each frame, or null for the idle arm. */
export type ArmTarget = ((t: number, rig: Rig, st: BodyState) => Reach) | null;

/**
 * Keyframed arm: between keys the arm rotations blend (slerp, minimum-jerk) from one solved pose to the
 * next; targets are re-solved every frame against the live face and trunk, so a hand held on the nose
 * stays on it while the head and body keep moving. First and last keys are the idle arm.
 */
export class ArmTrack {
  constructor(
    readonly side: Side,
    readonly keys: readonly { t: number; target: ArmTarget }[],
  ) {
    if (keys[0]?.target !== null || keys[keys.length - 1]?.target !== null)
      throw new Error('ArmTrack must start and end at the idle arm');
  }
  get start(): number {
    return this.keys[0]!.t;
  }
  get end(): number {
    return this.keys[this.keys.length - 1]!.t;
  }
  apply(t: number, st: BodyState, rig: Rig): void {
    const k = segmentOf(this.keys, t);
    if (k < 0) return;
    const a = this.keys[k]!;
    const b = this.keys[k + 1]!;
    const idle = st.arms[this.side];
    const solve = (target: ArmTarget) =>
      target ? rig.solveArm(this.side, target(t, rig, st), st.shrug[this.side]) : idle;
    const pa = solve(a.target);
    const pb = b.target === a.target ? pa : solve(b.target);
    const u = smoother((t - a.t) / (b.t - a.t));
    if (pa === pb) {
      st.arms[this.side] = pa;
      return;
    }
    // People bend the elbow early when bringing the hand up and straighten it late when lowering it,
    // so the hand travels close to the body instead of swinging out on a straight arm.
    const flexA = quatAngle(pa[2]!);
    const flexB = quatAngle(pb[2]!);
    const uFore = flexB > flexA + 0.2 ? 1 - (1 - u) ** 1.7 : flexA > flexB + 0.2 ? u ** 1.7 : u;
    const out = blendArm(pa, pb, u);
    out[2] = slerp(pa[2]!, pb[2]!, uFore);
    st.arms[this.side] = out;
  }
}

export interface TrackSpec {
  kind: string;
  note: string;
  appropriate: boolean;
  arms?: ArmTrack[];
  body?: BodyTrack[];
  inappropriate?: PartSpan[];
  contact?: Contact;
  /** [t0, t1, t2, t3]: head turns calm down over t0..t1 and come back over t2..t3. */
  quiet?: [number, number, number, number];
  /** Extra per-frame body code (feet, steps). */
  extraBody?: (t: number, st: BodyState) => void;
  persistent?: boolean;
  /** Overrides the span when extraBody moves outside the tracks. */
  span?: [number, number];
  /** Holds the idle stance (the behaviour moves the feet itself). */
  stance?: (t: number) => StanceHold | null;
}

/** A behaviour made of keyframed tracks. */
export class TrackBehaviour implements Behaviour {
  readonly kind: string;
  readonly note: string;
  readonly appropriate: boolean;
  readonly start: number;
  readonly end: number;
  readonly inappropriate: readonly PartSpan[];
  readonly contact?: Contact;
  readonly persistent: boolean;
  constructor(private readonly spec: TrackSpec) {
    this.kind = spec.kind;
    this.note = spec.note;
    this.appropriate = spec.appropriate;
    const tracks = [...(spec.arms ?? []), ...(spec.body ?? [])];
    this.start = Math.min(...tracks.map((k) => k.start), spec.span?.[0] ?? Infinity);
    this.end = Math.max(...tracks.map((k) => k.end), spec.span?.[1] ?? -Infinity);
    this.inappropriate = spec.inappropriate ?? [];
    if (spec.contact) this.contact = spec.contact;
    this.persistent = spec.persistent ?? false;
  }
  stance(t: number): StanceHold | null {
    return this.spec.stance?.(t) ?? null;
  }
  quietHead(t: number): number {
    const q = this.spec.quiet;
    if (!q) return 0;
    const [t0, t1, t2, t3] = q;
    if (t <= t0 || t >= t3) return 0;
    if (t < t1) return smoother((t - t0) / (t1 - t0));
    if (t > t2) return 1 - smoother((t - t2) / (t3 - t2));
    return 1;
  }
  body(t: number, st: BodyState): void {
    for (const b of this.spec.body ?? []) b.apply(t, st);
    this.spec.extraBody?.(t, st);
  }
  arms(t: number, st: BodyState, rig: Rig): void {
    for (const a of this.spec.arms ?? []) a.apply(t, st, rig);
  }
}
