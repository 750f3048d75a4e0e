import {
  applyJointDefinitionToFrames,
  CANONICAL_FPS,
  DecorumError,
  emptyRecording,
  JOINT_COUNT,
  PART_NAMES,
  type PartName,
  Random,
  type Recording,
  rotate,
  rotationY,
  type Vec3,
} from '../core/index.js';
import { applyReaderDefinition } from '../io/index.js';
import type { LabelFile, LabelSegment } from '../labels/index.js';
import type { Behaviour, Contact } from './behaviour.js';
import { clamp } from './curves.js';
import type { StanceHold } from './idle.js';
import { IdleLayer } from './idle.js';
import type { Performer, PerformerOptions } from './performer.js';
import { makePerformer } from './performer.js';
import type { PlanCtx } from './plan.js';
import { Rig } from './rig.js';
import { scenarioByName } from './scenarios.js';
import type { Camera, NoiseOptions } from './sensor.js';
import { DEFAULT_NOISE, makeCamera, NO_NOISE, roomToCamera, simulateSensor } from './sensor.js';

export interface GenerateOptions extends PerformerOptions {
  scenario: string;
  seconds: number;
  seed: number;
  /** Hand for the one-handed behaviours (default: mostly the dominant hand). */
  hand?: 'left' | 'right';
  /** Performer's distance from the camera, metres (drawn from 1.5-3.5). */
  distance?: number;
  /** Performer's turn away from facing the camera, degrees, positive to their left (drawn from +-35). */
  yaw?: number;
  /** Lens height above the floor, metres (drawn from 0.9-1.6). */
  cameraHeight?: number;
  /** Camera pitch down, degrees (drawn: aimed at the chest, +-4). */
  cameraTilt?: number;
  /** Sensor noise: true (default) for Kinect-like noise, false for the exact motion, or some of it. */
  noise?: boolean | Partial<NoiseOptions>;
  /**
   * 'room' (default): the generator's world, floor at y = 0, camera at (0, cameraHeight, 0).
   * 'sensor': camera-centred and tilted, exactly what src/io's Azure reader makes of the written file
   * (the tilt then shows in the root's tilt, as with a real sensor).
   */
  view?: 'room' | 'sensor';
}

/** One behaviour as placed in the recording (seconds and frames). */
export interface SynthEvent {
  kind: string;
  note: string;
  appropriate: boolean;
  start: number;
  end: number;
  /** Frames [startFrame, endFrame) in which it moves the body. */
  startFrame: number;
  endFrame: number;
  parts: PartName[];
  contact?: Contact;
}

export interface SynthTruth {
  performer: Performer;
  camera: Camera;
  placement: { distance: number; lateral: number; yaw: number };
  events: SynthEvent[];
  /** Noise-free positions in the recording's view, frameCount * 75 (every frame has a body). */
  clean: Float32Array;
  /** Nose tip in the recording's view, frameCount * 3. */
  nose: Float32Array;
  /** The point on the face a hand is held on (contact landmark + offset), else NaN; frameCount * 3, recording's view. */
  touch: Float32Array;
}

export interface SynthResult {
  recording: Recording;
  labels: LabelFile;
  truth: SynthTruth;
}

export const MAX_SECONDS = 4 * 3600;

/** Independent streams, so that e.g. changing the noise leaves the motion as it was. */
const STREAM = { performer: 1, camera: 2, plan: 3, idle: 4, noise: 5 } as const;

function streamSeed(seed: number, stream: number): number {
  const lo = seed >>> 0;
  const hi = Math.floor(seed / 4294967296) >>> 0;
  let h =
    (Math.imul(lo ^ 0x9e3779b9, 0x85ebca6b) ^
      Math.imul(hi + 0x632be5ab, 0x27d4eb2f) ^
      Math.imul(stream, 0xc2b2ae35)) >>>
    0;
  h ^= h >>> 16;
  h = Math.imul(h, 0x7feb352d);
  h ^= h >>> 15;
  h = Math.imul(h, 0x846ca68b);
  h ^= h >>> 16;
  return h >>> 0;
}

const frameOf = (t: number) => Math.floor(t * CANONICAL_FPS + 1e-9);

/** Frames strictly inside (start, end): the frames whose time t has start < t < end. */
export function framesInside(start: number, end: number, frameCount: number): [number, number] {
  const a = Math.max(0, frameOf(start) + 1);
  const b = Math.min(frameCount, Math.ceil(end * CANONICAL_FPS - 1e-9));
  return [a, Math.max(a, b)];
}

function check(o: GenerateOptions): void {
  const bad = (field: string, msg: string) => new DecorumError(msg, { field });
  if (!Number.isFinite(o.seconds) || o.seconds <= 0 || o.seconds > MAX_SECONDS)
    throw bad('seconds', `must be a number of seconds in (0, ${MAX_SECONDS}], got ${o.seconds}`);
  if (!Number.isSafeInteger(o.seed) || o.seed < 0) throw bad('seed', `must be a whole number >= 0, got ${o.seed}`);
  if (o.distance !== undefined && !(o.distance >= 0.5 && o.distance <= 6))
    throw bad('distance', `must be 0.5-6 m, got ${o.distance}`);
  if (o.yaw !== undefined && !(Math.abs(o.yaw) <= 90)) throw bad('yaw', `must be within +-90 degrees, got ${o.yaw}`);
  if (o.height !== undefined && !(o.height >= 1.2 && o.height <= 2.2))
    throw bad('height', `must be 1.2-2.2 m, got ${o.height}`);
  if (o.hand !== undefined && o.hand !== 'left' && o.hand !== 'right')
    throw bad('hand', `must be "left" or "right", got ${String(o.hand)}`);
}

/**
 * A synthetic recording of one scenario: deterministic for (options, seed), with labels that cover
 * exactly the frames in which an inappropriate behaviour moves the body part it names.
 */
export function generate(options: GenerateOptions): SynthResult {
  check(options);
  const scenario = scenarioByName(options.scenario);
  const n = Math.max(1, Math.round(options.seconds * CANONICAL_FPS));
  const seconds = n / CANONICAL_FPS;

  const performer = makePerformer(new Random(streamSeed(options.seed, STREAM.performer)), options);
  const camRng = new Random(streamSeed(options.seed, STREAM.camera));
  const distance = options.distance ?? camRng.uniform(1.5, 3.5);
  const lateral = camRng.uniform(-1, 1) * Math.min(0.35, 0.15 * distance);
  const yaw = ((options.yaw ?? camRng.uniform(-35, 35)) * Math.PI) / 180;
  const camHeight = options.cameraHeight ?? camRng.uniform(0.9, 1.6);
  // Aimed at about the chest, give or take a few degrees, as people set a sensor up.
  const aim = Math.atan2(camHeight - 0.62 * performer.height, distance);
  const tilt =
    options.cameraTilt !== undefined
      ? (options.cameraTilt * Math.PI) / 180
      : clamp(aim + camRng.normal(0, 0.05), -0.17, 0.42);
  const camera = makeCamera(camHeight, tilt, camRng.normal(0, 0.025));

  const ctx: PlanCtx = {
    rng: new Random(streamSeed(options.seed, STREAM.plan)),
    performer,
    stanceX: 0,
    budget: seconds,
    ...(options.hand ? { hand: options.hand === 'left' ? 0 : 1 } : {}),
  };
  const behaviours = scenario.plan(ctx, seconds);
  const idle = new IdleLayer(new Random(streamSeed(options.seed, STREAM.idle)), performer, seconds);
  const rig = new Rig(performer);

  // Performer frame -> room: stand `distance` in front of the camera, turned by `yaw`.
  const place = rotationY(yaw);
  const origin: Vec3 = [lateral, 0, -distance];
  const sensorView = options.view === 'sensor';
  const toView = (p: Vec3): Vec3 => {
    const r = rotate(place, p);
    const room: Vec3 = [r[0] + origin[0], r[1] + origin[1], r[2] + origin[2]];
    return sensorView ? roomToCamera(camera, room) : room;
  };
  const roomClean = new Float32Array(n * JOINT_COUNT * 3);
  const clean = sensorView ? new Float32Array(n * JOINT_COUNT * 3) : roomClean;
  const nose = new Float32Array(n * 3);
  const touch = new Float32Array(n * 3).fill(NaN);

  for (let f = 0; f < n; f++) {
    const t = f / CANONICAL_FPS;
    const active = behaviours.filter((b) => t > b.start && (t < b.end || b.persistent));
    const quiet = active.reduce((q, b) => Math.max(q, b.quietHead?.(t) ?? 0), 0);
    let hold: StanceHold | null = null;
    for (const b of active) {
      const h = b.stance?.(t);
      if (h && (!hold || h.hold + h.level > hold.hold + hold.level)) hold = h;
    }
    const st = idle.body(t, quiet, hold);
    for (const b of active) b.body?.(t, st);
    st.root[1] -= rig.reachDrop(st);
    rig.torso(st);
    idle.arms(t, st, rig);
    for (const b of active) if (t < b.end) b.arms?.(t, st, rig);
    rig.legs(st);
    const pos = rig.finish(st);
    for (let j = 0; j < JOINT_COUNT; j++) {
      const r = rotate(place, [pos[j * 3]!, pos[j * 3 + 1]!, pos[j * 3 + 2]!]);
      const k = (f * JOINT_COUNT + j) * 3;
      roomClean[k] = r[0] + origin[0];
      roomClean[k + 1] = r[1] + origin[1];
      roomClean[k + 2] = r[2] + origin[2];
      if (sensorView) clean.set(roomToCamera(camera, [roomClean[k]!, roomClean[k + 1]!, roomClean[k + 2]!]), k);
    }
    nose.set(toView(rig.landmark('nose')), f * 3);
    for (const b of active) {
      const c = b.contact;
      if (c && t >= c.start && t <= c.end)
        touch.set(toView(rig.landmark(c.landmark, c.side === 'left' ? 0 : 1, c.offset)), f * 3);
    }
  }

  const noise = noiseOptions(options.noise);
  const sensed = simulateSensor(roomClean, n, camera, new Random(streamSeed(options.seed, STREAM.noise)), noise);
  const recording = emptyRecording(n, {
    format: 'synth',
    source: `synth:${scenario.name}:seed=${options.seed}:style=${performer.movement}`,
    bodiesSeen: ['1'],
    bodyChosen: '1',
    sourceFps: CANONICAL_FPS,
    resampled: false,
    warnings: [],
  });
  recording.confidence.set(sensed.confidence);
  recording.present.set(sensed.present);
  // The sensor's error is added in camera axes, so exact motion (no noise) stays bit-exact.
  for (let f = 0; f < n; f++) {
    if (!sensed.present[f]) continue;
    for (let j = 0; j < JOINT_COUNT; j++) {
      const k = (f * JOINT_COUNT + j) * 3;
      const e: Vec3 = [sensed.error[k]!, sensed.error[k + 1]!, sensed.error[k + 2]!];
      const d = sensorView ? e : rotate(camera.rotation, e);
      recording.positions[k] = clean[k]! + d[0];
      recording.positions[k + 1] = clean[k + 1]! + d[1];
      recording.positions[k + 2] = clean[k + 2]! + d[2];
    }
  }

  // The one joint definition every reader applies (src/core/skeleton/joint-definition.ts), to the
  // recording and to the exact motion beside it, so generated data means what a real file does.
  applyReaderDefinition(recording);
  applyJointDefinitionToFrames(clean, null, null, n);

  const events: SynthEvent[] = behaviours.map((b) => {
    const [startFrame, endFrame] = framesInside(b.start, b.end, n);
    const e: SynthEvent = {
      kind: b.kind,
      note: b.note,
      appropriate: b.appropriate,
      start: b.start,
      end: b.end,
      startFrame,
      endFrame,
      parts: [...new Set(b.inappropriate.flatMap((s) => s.parts))],
    };
    if (b.contact) e.contact = b.contact;
    return e;
  });
  return {
    recording,
    labels: labelsFor(behaviours, n),
    truth: { performer, camera, placement: { distance, lateral, yaw }, events, clean, nose, touch },
  };
}

function noiseOptions(o: GenerateOptions['noise']): NoiseOptions {
  if (o === false) return NO_NOISE;
  if (o === true || o === undefined) return DEFAULT_NOISE;
  return { ...DEFAULT_NOISE, ...o };
}

/**
 * Label file from the behaviours' part spans: a per-frame part mask, then one segment per run of
 * frames with the same parts from the same behaviour.
 */
export function labelsFor(behaviours: readonly Behaviour[], frameCount: number): LabelFile {
  const segments: LabelSegment[] = [];
  behaviours.forEach((b) => {
    if (!b.inappropriate.length) return;
    const mask = new Uint8Array(frameCount);
    for (const span of b.inappropriate) {
      const [a, e] = framesInside(span.start, span.end, frameCount);
      let bits = 0;
      for (const p of span.parts) bits |= 1 << PART_NAMES.indexOf(p);
      for (let f = a; f < e; f++) mask[f] = mask[f]! | bits;
    }
    let f = 0;
    while (f < frameCount) {
      const m = mask[f]!;
      if (!m) {
        f++;
        continue;
      }
      let e = f + 1;
      while (e < frameCount && mask[e] === m) e++;
      segments.push({
        start: f,
        end: e,
        label: 'inappropriate',
        parts: PART_NAMES.filter((_, i) => m & (1 << i)),
        annotator: 'synth',
        note: b.note,
      });
      f = e;
    }
  });
  segments.sort((a, b) => a.start - b.start || a.end - b.end);
  return { version: 1, frameCount, fps: CANONICAL_FPS, segments };
}
