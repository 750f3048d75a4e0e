import { describe, expect, it } from 'vitest';
import { validationCase } from './validation-case.js';
import {
  angleBetween,
  decodePose,
  DEFAULT_BONE_LENGTH,
  FEATURE_SIZE,
  J,
  jointRotation,
  multiply,
  readVec3,
  type RootTransform,
  toRotationVector,
  type Vec3,
  writeVec3,
} from '../../../src/core/index.js';
import { fromAxisAngle } from '../../../src/core/math/quat.js';
import type { Recording } from '../../../src/core/recording/recording.js';
import { JOINT_COUNT, PART_JOINTS } from '../../../src/core/skeleton/joints.js';
import { footSlide } from '../../../src/eval/output-quality/body.js';
import { inputTrack, OutputRecorder } from '../../../src/eval/output-quality/tracks.js';
import type { Models, MotionSegment, ReliabilityModel } from '../../../src/models/model-types.js';
import { Inertializer } from '../../../src/pipeline/compose.js';
import { scoreRecording } from '../../../src/pipeline/index.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';
import {
  FPS,
  OneSegmentSelector,
  positionsOf,
  standingFeatures,
  standingLegs,
  testRecording,
} from './pipeline-fixtures.js';
import { FootLock, RunningBoneLengths } from '../../../src/pipeline/foot-lock.js';
import { GUESSED_LEGS_LIMIT } from '../../../src/pipeline/guess-hold.js';
import { judgeMotion } from '../../../src/eval/output-quality/judge.js';

const ROOT: RootTransform = { position: [0, 0.95, 0], heading: 0 };
const LEFT_ONLY = [true, false];

/** A standing pose, knees a little bent (forward), as a segment's leg would be shown. */
const standing = standingLegs;

/** The pose with the left thigh swung forward by `angle` (a segment's leg moving). */
function swung(angle: number): Float64Array {
  const f = standing();
  const thigh = multiply(fromAxisAngle([1, 0, 0], -angle), jointRotation(f, 0, J.KneeLeft));
  writeVec3(f, J.KneeLeft, toRotationVector(thigh));
  return f;
}

function positions(f: ArrayLike<number>, root = ROOT): Float64Array {
  const out = new Float64Array(FEATURE_SIZE);
  decodePose(f, root, DEFAULT_BONE_LENGTH, out);
  return out;
}
/** The operator standing still: the same measured frame every time (feet planted). */
const operator = { positions: positions(standing()), confidence: null };

describe('FootLock: a replaced leg keeps a planted foot where it stands', () => {
  it('holds the ankle while the segment’s thigh swings, bending the knee forwards, the foot as it was', () => {
    const lock = new FootLock();
    // Frame 0 has no frame before it to tell a planted foot by: the lock begins at frame 1, where it stands.
    const start = readVec3(positions(swung(0.01)), J.AnkleLeft);
    let worst = 0;
    let unlocked = 0;
    for (let t = 0; t <= 30; t++) {
      const shown = swung(0.01 * t);
      const free = positions(shown);
      unlocked = Math.max(unlocked, dist(readVec3(free, J.AnkleLeft), start));
      lock.decide(operator, LEFT_ONLY, true);
      lock.apply(shown, ROOT, () => Number.POSITIVE_INFINITY);
      if (t === 1) expect(maxDifference(shown, swung(0.01))).toBeLessThan(1e-9); // its first frame changes nothing
      const p = positions(shown);
      if (t >= 1) worst = Math.max(worst, dist(readVec3(p, J.AnkleLeft), start));
      if (t === 30) {
        // The knee ahead of the hip-ankle line (+Z is forward), the foot pointing as the segment's did.
        const hip = readVec3(p, J.HipLeft);
        const mid: Vec3 = lerp(hip, readVec3(p, J.AnkleLeft), 0.5);
        expect(readVec3(p, J.KneeLeft)[2] - mid[2]).toBeGreaterThan(0.02);
        expect(dist(footDirection(shown), footDirection(swung(0.3)))).toBeLessThan(1e-3);
        // The other leg is not locked and not touched.
        expect(Array.from(shown.subarray(J.KneeRight * 3, J.KneeRight * 3 + 3))).toEqual(
          Array.from(swung(0.3).subarray(J.KneeRight * 3, J.KneeRight * 3 + 3)),
        );
      }
    }
    expect(unlocked).toBeGreaterThan(0.1); // without the lock the foot would slide 10 cm and more
    expect(worst).toBeLessThan(0.001);
    expect(lock.locked[0]).toBe(1);
  });

  it('begins without a jump: its first frame writes the pose it was given, a thigh’s twist and all', () => {
    // LimbRoots' retargeted thigh carries a twist about the bone; rewritten as a bare swing it jumped.
    const twisted = (): Float64Array => {
      const f = swung(0.05);
      const roll = fromAxisAngle([0, -1, 0], 0.3); // about the thigh's rest direction
      writeVec3(f, J.KneeLeft, toRotationVector(multiply(jointRotation(f, 0, J.KneeLeft), roll)));
      return f;
    };
    const lock = new FootLock();
    for (let t = 0; t < 3; t++) {
      const shown = twisted();
      lock.decide(operator, LEFT_ONLY, true);
      lock.apply(shown, ROOT, () => 0.001);
      expect(maxDifference(shown, twisted())).toBeLessThan(1e-9);
    }
    expect(lock.locked[0]).toBe(1);
  });

  it('lets the foot go with the pose when the operator’s own foot moves', () => {
    const lock = new FootLock();
    for (let t = 0; t <= 10; t++) {
      const moving = positions(standing());
      moving[J.AnkleLeft * 3 + 2]! += 0.03 * t; // 0.9 m/s: a step, not a planted foot
      const shown = swung(0.01 * t);
      lock.decide({ positions: moving, confidence: null }, LEFT_ONLY, true);
      lock.apply(shown, ROOT, () => Number.POSITIVE_INFINITY);
      expect(Array.from(shown)).toEqual(Array.from(swung(0.01 * t)));
    }
    expect(lock.locked[0]).toBe(0);
  });

  it('turns a joint no faster than the pace beyond the pose’s own step (the foot gives instead)', () => {
    const run = (pace: number): { step: number; slide: number } => {
      const lock = new FootLock();
      let step = 0;
      let last: Float64Array | null = null;
      const start = readVec3(positions(standing(), { position: [0, 0.95, 0.006], heading: 0 }), J.AnkleLeft);
      let slide = 0;
      for (let t = 0; t <= 20; t++) {
        // The hips sway forward 6 mm a frame over a pose that stands still: only the IK turns the leg.
        const root: RootTransform = { position: [0, 0.95, 0.006 * t], heading: 0 };
        const shown = standing();
        lock.decide(operator, LEFT_ONLY, true);
        lock.apply(shown, root, () => pace);
        if (last)
          for (const j of [J.KneeLeft, J.AnkleLeft, J.FootLeft]) step = Math.max(step, slotStep(last, shown, j));
        last = shown;
        slide = dist(readVec3(positions(shown, root), J.AnkleLeft), start);
      }
      return { step, slide };
    };
    const free = run(Number.POSITIVE_INFINITY);
    expect(free.step).toBeGreaterThan(0.004);
    expect(free.slide).toBeLessThan(0.001);
    const held = run(0.002);
    expect(held.step).toBeLessThanOrEqual(0.002 + 1e-9);
    expect(held.slide).toBeGreaterThan(0.01);
  });

  it('never shows the held feet crossing while the hips turn over them (they keep the last uncrossed pose)', () => {
    // The left foot a stride ahead; the hips turn 1 degree a frame over the planted feet. Held in the room,
    // the ankles pass each other along the hips once the turn is past about 35 degrees.
    const given = swung(0.35);
    const lock = new FootLock();
    const both = [true, true];
    let start: [Vec3, Vec3] | null = null;
    let worstHeld = Number.NEGATIVE_INFINITY;
    let worstShown = Number.NEGATIVE_INFINITY;
    let heldSlide = 0;
    for (let t = 0; t <= 60; t++) {
      const root: RootTransform = { position: [0, 0.95, 0], heading: (t * Math.PI) / 180 };
      const shown = Float64Array.from(given);
      lock.decide(operator, both, true);
      lock.apply(shown, root, () => Number.POSITIVE_INFINITY);
      const p = positions(shown, root);
      if (t === 1) start = [readVec3(p, J.AnkleLeft), readVec3(p, J.AnkleRight)];
      if (!start) continue;
      // Where the feet held in the room stand along the turned hips, and where the shown ones do.
      const held = anklesAlongHips(p, start[0], start[1]);
      const own = anklesAlongHips(p, readVec3(p, J.AnkleLeft), readVec3(p, J.AnkleRight));
      worstHeld = Math.max(worstHeld, held);
      worstShown = Math.max(worstShown, own);
      if (held < GUESSED_LEGS_LIMIT - 0.05)
        heldSlide = Math.max(
          heldSlide,
          dist(readVec3(p, J.AnkleLeft), start[0]),
          dist(readVec3(p, J.AnkleRight), start[1]),
        );
    }
    expect(Array.from(lock.locked)).toEqual([1, 1]);
    expect(worstHeld).toBeGreaterThan(0.3); // held in the room, the feet would show crossed
    expect(worstShown).toBeLessThanOrEqual(GUESSED_LEGS_LIMIT + 0.02); // shown, they stop at feet together
    expect(heldSlide).toBeLessThan(0.001); // and until then they stand where they stood
  });

  it('holds through a real ankle’s jitter, and lets go once the operator’s foot has moved 5 cm', () => {
    const lock = new FootLock();
    const at = (dz: number) => {
      const p = positions(standing());
      p[J.AnkleLeft * 3 + 2]! += dz;
      return { positions: p, confidence: null };
    };
    lock.decide(at(0), LEFT_ONLY, true);
    lock.decide(at(0), LEFT_ONLY, true);
    expect(lock.locked[0]).toBe(1);
    // A 1.5 cm flick and back (over the 1 cm a frame that starts a lock): still held.
    lock.decide(at(0.015), LEFT_ONLY, true);
    expect(lock.locked[0]).toBe(1);
    lock.decide(at(0), LEFT_ONLY, true);
    expect(lock.locked[0]).toBe(1);
    // Creeping 1.5 cm a frame: let go once 5 cm from where it stood when the lock began.
    const held: number[] = [];
    for (let k = 1; k <= 4; k++) {
      lock.decide(at(0.015 * k), LEFT_ONLY, true);
      held.push(lock.locked[0]!);
    }
    expect(held).toEqual([1, 1, 1, 0]);
    expect(lock.released[0]).toBe(1);
  });

  it('does not lock without a replaced leg, without a planted frame before, or while the root walks over', () => {
    for (const [active, settled] of [
      [[false, false], true],
      [LEFT_ONLY, false],
    ] as const) {
      const lock = new FootLock();
      for (let t = 0; t < 5; t++) lock.decide(operator, active, settled);
      expect(Array.from(lock.locked)).toEqual([0, 0]);
    }
    const lock = new FootLock();
    lock.decide(operator, LEFT_ONLY, true); // one frame: nothing to tell planted from
    expect(lock.locked[0]).toBe(0);
    lock.decide(operator, LEFT_ONLY, true);
    expect(lock.locked[0]).toBe(1);
    lock.decide(null, LEFT_ONLY, true);
    expect(lock.locked[0]).toBe(0);
    expect(lock.released[0]).toBe(1);
  });
});

describe('Inertializer.handOver: a released correction blends out, not jumps', () => {
  it('starts from the corrected pose and reaches the source at no more than the pace a frame', () => {
    const inert = new Inertializer();
    const target = standing();
    const out = new Float64Array(FEATURE_SIZE);
    const none = new Uint8Array(25);
    const zeros = new Float64Array(25);
    for (let t = 0; t < 3; t++) inert.step(target, none, target, zeros, 1 / 30, 0.1, out);
    const corrected = swung(0.3);
    inert.showCorrected(corrected);
    inert.handOver(J.KneeLeft, 0.02);
    let before = corrected;
    const steps: number[] = [];
    for (let t = 0; t < 60; t++) {
      inert.step(target, none, target, zeros, 1 / 30, 0.1, out);
      steps.push(slotStep(before, out, J.KneeLeft));
      before = Float64Array.from(out);
    }
    expect(Math.max(...steps)).toBeLessThanOrEqual(0.02 + 1e-9);
    expect(steps[0]).toBeGreaterThan(0); // it moves from the corrected pose at once, towards the source
    expect(slotStep(out, target, J.KneeLeft)).toBeLessThan(1e-4);
  });
});

describe('RunningBoneLengths', () => {
  it('takes this person’s lengths from measured joints only, and leaves glitches out', () => {
    const b = new RunningBoneLengths();
    const tall = positions(standing());
    const conf = new Float64Array(25).fill(1);
    b.add(tall, conf);
    expect(b.lengths[J.KneeLeft]).toBeCloseTo(DEFAULT_BONE_LENGTH[J.KneeLeft]!, 9);
    // A guessed knee does not count; a 3 m shin is a glitch.
    const odd = Float64Array.from(tall);
    odd[J.AnkleLeft * 3 + 1] = -3;
    conf[J.KneeRight] = 0.2;
    const far = Float64Array.from(tall);
    far[J.KneeRight * 3 + 1]! -= 0.2;
    b.add(odd, conf);
    b.add(far, conf);
    expect(b.lengths[J.AnkleLeft]).toBeCloseTo(DEFAULT_BONE_LENGTH[J.AnkleLeft]!, 9);
    expect(b.lengths[J.KneeRight]).toBeCloseTo(DEFAULT_BONE_LENGTH[J.KneeRight]!, 9);
  });
});

/** anklesPassed's c for ankles l and r along the hips of pose p (hip widths; above 0: crossed). */
function anklesAlongHips(p: ArrayLike<number>, l: Vec3, r: Vec3): number {
  const hl = readVec3(p, J.HipLeft);
  const hr = readVec3(p, J.HipRight);
  const x: Vec3 = [hl[0] - hr[0], 0, hl[2] - hr[2]];
  const w2 = x[0] * x[0] + x[2] * x[2];
  return -((l[0] - r[0]) * x[0] + (l[2] - r[2]) * x[2]) / w2;
}

const dist = (a: Vec3, b: Vec3): number => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const lerp = (a: Vec3, b: Vec3, k: number): Vec3 => [
  a[0] + (b[0] - a[0]) * k,
  a[1] + (b[1] - a[1]) * k,
  a[2] + (b[2] - a[2]) * k,
];
const slotStep = (a: ArrayLike<number>, b: ArrayLike<number>, j: number): number =>
  angleBetween(jointRotation(a, 0, j), jointRotation(b, 0, j));

/** World direction of the left foot (ankle to foot) in a pose at ROOT. */
function footDirection(f: ArrayLike<number>): Vec3 {
  const p = positions(f);
  const d: Vec3 = [
    p[J.FootLeft * 3]! - p[J.AnkleLeft * 3]!,
    p[J.FootLeft * 3 + 1]! - p[J.AnkleLeft * 3 + 1]!,
    p[J.FootLeft * 3 + 2]! - p[J.AnkleLeft * 3 + 2]!,
  ];
  const n = Math.hypot(...d);
  return [d[0] / n, d[1] / n, d[2] / n];
}

// ---- Through the pipeline ------------------------------------------------------------------------------

/**
 * Flags the left leg while its thigh is swung across more than 0.29 rad (the window's last frame): only
 * once the crossing is nearly done, its foot about to stand, as a real detector is late.
 */
class CrossedLeftLeg implements ReliabilityModel {
  readonly window = 30;
  async score(windows: Float32Array, batch: number): Promise<Float32Array> {
    const out = new Float32Array(batch * JOINT_COUNT).fill(0.1);
    for (let b = 0; b < batch; b++) {
      const o = (b * this.window + this.window - 1) * FEATURE_SIZE + J.KneeLeft * 3;
      const across = Math.abs(windows[o + 2]!);
      for (const j of PART_JOINTS.left_leg) out[b * JOINT_COUNT + j] = across / 0.29;
    }
    return out;
  }
}

/** Standing, legs apart, the left knee swaying 0.25 rad at 0.5 Hz: a segment whose foot moves. */
function swayingLegModels(): Models {
  const n = 120;
  const frames = new Float32Array(n * FEATURE_SIZE);
  for (let t = 0; t < n; t++) {
    const f = standingFeatures(t / FPS);
    f[J.KneeLeft * 3] = -0.25 * Math.sin(2 * Math.PI * 0.5 * (t / FPS));
    frames.set(f, t * FEATURE_SIZE);
  }
  const seg: MotionSegment = { index: 0, name: 'stand-a', frames, length: n, idle: false };
  return {
    reliability: new CrossedLeftLeg(),
    selector: new OneSegmentSelector(),
    library: { segments: [seg], channelScale: new Float32Array(FEATURE_SIZE).fill(0.5) },
    thresholds: { joint: new Float32Array(JOINT_COUNT).fill(1) },
    card: {},
  };
}

/** The operator stands, crosses the left leg over the right in 0.5 s from frame 30, and holds it. */
function crossingRecording(frames: number): Recording {
  const rec = testRecording(frames);
  for (let i = 0; i < frames; i++) {
    const f = standingFeatures(i / FPS);
    const k = Math.min(1, Math.max(0, (i - 30) / 15));
    f[J.KneeLeft * 3 + 2] = -0.3 * k * k * (3 - 2 * k); // thigh across, towards the right
    f[J.SpineBase * 3 + 2] = 0; // hips still: only the legs tell planted from not
    rec.positions.set(positionsOf(f), i * FEATURE_SIZE);
    rec.present[i] = 1;
    rec.confidence.fill(1, i * JOINT_COUNT, (i + 1) * JOINT_COUNT);
  }
  return rec;
}

describe('FootLock in the pipeline: a replaced leg stands where the segment stands, and stays', () => {
  it('keeps the replaced foot planted under the operator’s planted one, not at the crossed place', async () => {
    const rec = crossingRecording(300);
    const recorder = new OutputRecorder(rec);
    const { frames } = await scoreRecording(rec, swayingLegModels(), DEFAULT_SETTINGS, undefined);
    for (const f of frames) recorder.add(f);
    const out = recorder.finish();
    const replaced = frames.filter((f) => f.flaggedParts.includes('left_leg')).length;
    expect(replaced).toBeGreaterThan(200);
    // Once the leg has blended over to the segment's stance, the segment's knee sways its foot 0.25 rad,
    // the operator's foot stands, and so does the shown one: its path on the floor, frame by frame.
    const ankle = (pos: Float32Array, t: number, j = J.AnkleLeft): Vec3 =>
      readVec3(pos.subarray(t * FEATURE_SIZE, (t + 1) * FEATURE_SIZE), j);
    const path = (pos: Float32Array): number => {
      let sum = 0;
      for (let t = 91; t < 290; t++) {
        const a = ankle(pos, t - 1);
        const b = ankle(pos, t);
        sum += Math.hypot(b[0] - a[0], b[2] - a[2]);
        if (process.env.DEBUG_LOCK && Math.hypot(b[0] - a[0], b[2] - a[2]) > 0.0005)
          console.log(
            'step',
            t,
            Math.hypot(b[0] - a[0], b[2] - a[2]).toFixed(4),
            frames[t]!.offsets[J.KneeLeft]!.toFixed(3),
          );
      }
      return sum;
    };
    const shownPath = path(out.positions);
    console.log(`replaced ankle's path while planted: ${(shownPath * 1000).toFixed(0)} mm`);
    // Where the one segment reconnects at its end (three times here) the lock's pace is read from what was
    // shown, and the foot gives about 3 mm rather than the knee flicking (see the validation test below).
    expect(shownPath).toBeLessThan(0.015);
    // The one move over, from crossed: 264 mm before LegsApart, 307 mm with it (the blend leaves the
    // crossing along the hips at once, not along its own curve through it).
    expect(footSlide(inputTrack(rec), out).worstMm).toBeLessThan(320);
    // Where it stands is near the segment's stance, not at the crossed foot's place (which it left).
    const shown = ankle(out.positions, 290);
    expect(shown[0] - ankle(out.positions, 290, J.AnkleRight)[0]).toBeGreaterThan(0.05);
    expect(shown[0] - ankle(rec.positions, 290)[0]).toBeGreaterThan(0.15);
  });
});

const maxDifference = (a: ArrayLike<number>, b: ArrayLike<number>): number => {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]! - b[i]!));
  return m;
};

describe('FootLock on the validation crossing (committed models)', () => {
  it('keeps every seam within the operator’s p99 while a held foot’s leg reconnects in the library', async () => {
    // Legs replaced through a crossing whose ankle behind Kinect guesses, the bow segment playing them
    // reconnecting at its end under a held foot: the lock's pace was read from the pose given before the
    // inertializer took the correction in, and a knee turned 0.057 rad in one frame (1.64 of its p99).
    const { rec, models, settings: s } = await validationCase('synth/validation/cross-legs/200034');
    const recorder = new OutputRecorder(rec);
    await scoreRecording(rec, models, s, (f) => recorder.add(f));
    const judged = judgeMotion(inputTrack(rec), recorder.finish(), models.library.segments);
    expect(judged.summary.worstSeamStepRatio).toBeLessThanOrEqual(1.0005);
    expect(judged.replacedFrames).toBeGreaterThan(300);
  });
});
