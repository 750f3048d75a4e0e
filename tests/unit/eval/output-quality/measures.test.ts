/*
 * The corrected motion, judged (src/eval/output-quality): each measure on hand-made motion, once where it
 * must pass and once where it must fail.
 */
import { describe, expect, it } from 'vitest';
import type { RootTransform } from '../../../../src/core/features/pose-features.js';
import { encodePose } from '../../../../src/core/features/pose-features.js';
import { conjugate, fromRotationVector, multiply, toRotationVector } from '../../../../src/core/math/quat.js';
import { readVec3, writeVec3 } from '../../../../src/core/math/vec3.js';
import type { Recording } from '../../../../src/core/recording/recording.js';
import { FEATURE_SIZE, J, JOINT_COUNT, PART_COUNT, PART_NAMES } from '../../../../src/core/skeleton/joints.js';
import type { PartName } from '../../../../src/core/skeleton/joints.js';
import type { MotionSegment } from '../../../../src/models/model-types.js';
import {
  OutputRecorder,
  addedGestureFrames,
  addressingGesture,
  armPenetration,
  calmEpisodes,
  footSlide,
  inputTrack,
  interpenetration,
  jointAccelerations,
  jointSteps,
  judgeMotion,
  percentile,
  restPose,
  segmentDistance,
} from '../../../../src/eval/output-quality/index.js';
import type { JudgedFrame, OutputTrack } from '../../../../src/eval/output-quality/index.js';
import {
  FPS,
  ROOT,
  placeRightArm,
  positionsOf,
  standingFeatures,
  testRecording,
} from '../../pipeline/pipeline-fixtures.js';

// ---- Hand-made tracks --------------------------------------------------------------------------------

/** An input recording of the given feature rows (FK with adult bones at ROOT, or per-frame roots). */
function recordingOf(rows: Float64Array[], roots?: RootTransform[]): Recording {
  const rec = testRecording(rows.length);
  rows.forEach((f, i) => {
    rec.positions.set(positionsOf(f, roots?.[i] ?? ROOT), i * FEATURE_SIZE);
    rec.present[i] = 1;
  });
  rec.confidence.fill(1);
  return rec;
}

interface Shown {
  features: Float64Array;
  replaced?: PartName[];
  segment?: { index: number; name: string; tau: number };
  blending?: number[];
  root?: RootTransform;
}

/** The output track of hand-made output frames, through the OutputRecorder as the CLI feeds it. */
function outputOf(rec: Recording, shown: Shown[]): OutputTrack {
  const r = new OutputRecorder(rec);
  shown.forEach((s, i) => {
    const partFlags = new Uint8Array(PART_COUNT);
    for (const p of s.replaced ?? []) partFlags[PART_NAMES.indexOf(p)] = 1;
    const offsets = new Float32Array(JOINT_COUNT);
    for (const j of s.blending ?? []) offsets[j] = 0.1;
    const f: JudgedFrame = {
      i,
      present: true,
      idle: false,
      partFlags,
      segment: s.segment ?? (s.replaced?.length ? { index: 0, name: 'idle-a', tau: i } : null),
      features: Float32Array.from(s.features),
      root: s.root ?? ROOT,
      offsets,
    };
    r.add(f);
  });
  return r.finish();
}

const standing = (n: number): Float64Array[] => Array.from({ length: n }, (_, i) => standingFeatures(i / FPS));

/** Features of a standing pose with the right wrist placed at `target` (two-bone IK). */
function armAt(t: number, target: (pos: Float64Array) => [number, number, number]): Float64Array {
  const pos = positionsOf(standingFeatures(t));
  placeRightArm(pos, target(pos), [-0.3, -1, 0.2]);
  const f = new Float64Array(FEATURE_SIZE);
  encodePose(pos, f);
  return f;
}

function segment(index: number, name: string, rows: Float64Array[], idle = false): MotionSegment {
  const frames = new Float32Array(rows.length * FEATURE_SIZE);
  rows.forEach((r, t) => frames.set(r, t * FEATURE_SIZE));
  return { index, name, frames, length: rows.length, idle };
}

// ---- Geodesic steps ------------------------------------------------------------------------------------

describe('joint steps are geodesic angles', () => {
  it('reads a turn across pi as the small turn it is, not a rotation-vector jump', () => {
    const f = new Float32Array(2 * FEATURE_SIZE);
    f[J.ElbowRight * 3] = 3.1;
    f[FEATURE_SIZE + J.ElbowRight * 3] = -3.1; // the same axis, 0.083 rad further round
    const s = jointSteps(f, 2);
    expect(s[JOINT_COUNT + J.ElbowRight]).toBeCloseTo(2 * Math.PI - 6.2, 4);
    expect(Number.isNaN(s[J.ElbowRight]!)).toBe(true); // frame 0 has no step
  });

  it('gives no acceleration for a steady turn and the change of turn otherwise', () => {
    const steady = new Float32Array(3 * FEATURE_SIZE);
    const speeding = new Float32Array(3 * FEATURE_SIZE);
    [0, 0.1, 0.2].forEach((a, t) => (steady[t * FEATURE_SIZE + J.KneeLeft * 3 + 1] = a));
    [0, 0.1, 0.3].forEach((a, t) => (speeding[t * FEATURE_SIZE + J.KneeLeft * 3 + 1] = a));
    expect(jointAccelerations(steady, 3)[2 * JOINT_COUNT + J.KneeLeft]).toBeCloseTo(0, 6);
    expect(jointAccelerations(speeding, 3)[2 * JOINT_COUNT + J.KneeLeft]).toBeCloseTo(0.1, 6);
  });

  it('takes the nearest-rank percentile of the finite values', () => {
    const v = Float32Array.from({ length: 100 }, (_, i) => i + 1);
    expect(percentile(v, 0.99)).toBe(99);
    expect(percentile([NaN, 2, NaN], 0.5)).toBe(2);
    expect(() => percentile(v, 1.5)).toThrow(RangeError);
  });
});

// ---- No seam -------------------------------------------------------------------------------------------

describe('no seam', () => {
  const n = 60;
  const rows = standing(n);
  const rec = recordingOf(rows);
  /** The output: the input, with the right arm from a segment from frame 20 on, its elbow `drop` rad further down. */
  const shown = (drop: (t: number) => number, blendFrames: number): Shown[] =>
    rows.map((f, t) => {
      if (t < 20) return { features: f };
      const g = Float64Array.from(f);
      g[J.ElbowRight * 3 + 2] = g[J.ElbowRight * 3 + 2]! + drop(t);
      return { features: g, replaced: ['right_arm'], blending: t < 20 + blendFrames ? [J.ElbowRight] : [] };
    });

  it("a switch that jumps 0.5 rad in a frame is far over the joint's own p99", () => {
    const r = judgeMotion(
      inputTrack(rec),
      outputOf(
        rec,
        shown(() => 0.5, 0),
      ),
      [],
    );
    expect(r.worstSeam?.joint).toBe('ElbowRight');
    expect(r.worstSeam?.frame).toBe(20);
    expect(r.summary.worstSeamStepRatio).toBeGreaterThan(50);
    expect(r.worst?.measure).toBe('seam');
  });

  it('so does a jump back to the input when a replacement ends', () => {
    const back = shown(() => 0.5, 0).map((s, t): Shown => (t >= 40 ? { features: rows[t]! } : s));
    const r = judgeMotion(inputTrack(rec), outputOf(rec, back), []);
    expect(r.frameScore[40]).toBeGreaterThan(50);
    const atEnd = judgeMotion(
      inputTrack(rec),
      outputOf(
        rec,
        back.map((s, t) =>
          t < 40 && t >= 20
            ? {
                ...s,
                features: rows[t]!.map((v, c) =>
                  c === J.ElbowRight * 3 + 2 ? v + 0.5 * Math.min(1, (t - 19) / 20) : v,
                ),
              }
            : s,
        ),
      ),
      [],
    );
    expect(atEnd.worstSeam?.frame).toBe(40);
    expect(atEnd.summary.worstSeamStepRatio).toBeGreaterThan(50);
  });

  it('a blend that eases over 30 frames stays within it', () => {
    const ease = (t: number): number => (0.08 * (1 - Math.cos((Math.PI * Math.min(30, t - 20 + 1)) / 30))) / 2;
    const r = judgeMotion(inputTrack(rec), outputOf(rec, shown(ease, 30)), []);
    expect(r.summary.worstSeamStepRatio).toBeGreaterThan(0);
    expect(r.summary.worstSeamStepRatio).toBeLessThanOrEqual(1);
  });

  it('holds a joint the source never measures to the limb it hangs from, not to its placement', () => {
    // The operator’s forearm bends up to 0.03 rad a frame (back and forth); the hand is kept straight along it,
    // as a reader places a BVH rig's hand. A replacement's hand turns 0.02 rad a frame in a blend.
    const arm = rows.map((f, t) => {
      const g = Float64Array.from(f);
      g[J.WristRight * 3 + 2] = 0.1 * Math.sin((2 * Math.PI * t) / 20);
      return g;
    });
    const input = recordingOf(arm);
    const out = arm.map((f, t): Shown => {
      if (t < 20) return { features: f };
      const g = Float64Array.from(f);
      g[J.HandRight * 3 + 2] = 0.02 * (t - 19);
      return { features: g, replaced: ['right_arm'], blending: [J.HandRight] };
    });
    // Measured, the hand never moved: the blend's turn is far over its own p99 (the floor).
    const measured = judgeMotion(inputTrack(input), outputOf(input, out), []);
    expect(measured.worstSeam?.joint).toBe('HandRight');
    expect(measured.summary.worstSeamStepRatio).toBeGreaterThan(3);
    // Placed (never measured), its seams are held to the forearm's own motion, the wrist's p99.
    const placed = { ...input, confidence: input.confidence.slice() };
    for (let t = 0; t < n; t++) placed.confidence[t * JOINT_COUNT + J.HandRight] = 0.5;
    const track = inputTrack(placed);
    expect(track.neverMeasured[J.HandRight]).toBe(1);
    const r = judgeMotion(track, outputOf(placed, out), []);
    expect(r.summary.worstSeamStepRatio).toBeLessThanOrEqual(1);
  });

  it("a live joint moving fast is the operator's own motion, not a seam", () => {
    const fast = rows.map((f, t) => {
      const g = Float64Array.from(f);
      if (t === 40) g[J.KneeLeft * 3] = 0.5;
      return { features: g };
    });
    expect(judgeMotion(inputTrack(rec), outputOf(rec, fast), []).summary.worstSeamStepRatio).toBe(0);
  });

  it("a blending joint that only follows its source's own fast frame is held to that frame, not to the p99", () => {
    // 10 s of standing with one fast knee turn (0.5 rad in frame 150): far over the knee's p99.
    const long = standing(300).map((f, t) => {
      const g = Float64Array.from(f);
      if (t >= 150) g[J.KneeLeft * 3] = 0.5;
      return g;
    });
    const input = recordingOf(long);
    const blendingKnee = (t: number): number[] => (t >= 140 && t < 160 ? [J.KneeLeft] : []);
    // The shown knee is the input's (its blend all but settled): the operator's own motion.
    const follows = judgeMotion(
      inputTrack(input),
      outputOf(
        input,
        long.map((f, t) => ({ features: f, blending: blendingKnee(t) })),
      ),
      [],
    );
    expect(follows.worstSeam?.frame).toBe(150);
    expect(follows.worstSeam?.allowed).toBeCloseTo(0.5, 4);
    expect(follows.summary.worstSeamStepRatio).toBeLessThanOrEqual(1);
    // The same turn made by the blend while the operator's knee stands still is the seam's own.
    const still = standing(300);
    const own = judgeMotion(
      inputTrack(recordingOf(still)),
      outputOf(
        recordingOf(still),
        long.map((f, t) => ({ features: f, blending: blendingKnee(t) })),
      ),
      [],
    );
    expect(own.worstSeam?.frame).toBe(150);
    expect(own.summary.worstSeamStepRatio).toBeGreaterThan(50);
  });

  it("a played leg standing in the room under the operator's bowing pelvis follows the pelvis, not a seam", () => {
    // The operator tips the pelvis 0.3 rad in frame 150 (the torso stays live); the left leg plays a
    // segment that stands still, shown in the room (compose.ts LimbRoots): its thigh turns against the
    // pelvis by as much in the body's frame, as the pipeline shows it.
    const still = standing(300);
    const q = (f: ArrayLike<number>, j: number) => fromRotationVector(readVec3(f, j));
    const inRoom = (f: ArrayLike<number>) => multiply(multiply(q(f, J.SpineBase), q(f, J.HipLeft)), q(f, J.KneeLeft));
    const bowed = still.map((f, t) => {
      const g = Float64Array.from(f);
      if (t >= 150)
        writeVec3(g, J.SpineBase, toRotationVector(multiply(fromRotationVector([0.3, 0, 0]), q(f, J.SpineBase))));
      return g;
    });
    const input = recordingOf(bowed);
    const seg = segment(0, 'stand', still);
    const shownLeg = bowed.map((f, t): Shown => {
      const g = Float64Array.from(f);
      const knee = multiply(conjugate(multiply(q(g, J.SpineBase), q(g, J.HipLeft))), inRoom(still[t]!));
      writeVec3(g, J.KneeLeft, toRotationVector(knee));
      return {
        features: g,
        replaced: ['left_leg'],
        segment: { index: 0, name: 'stand', tau: t },
        blending: t >= 140 && t < 160 ? [J.KneeLeft] : [],
      };
    });
    const r = judgeMotion(inputTrack(input), outputOf(input, shownLeg), [seg]);
    expect(r.worstSeam?.frame).toBe(150);
    expect(r.worstSeam?.allowed).toBeCloseTo(0.3, 4);
    expect(r.summary.worstSeamStepRatio).toBeLessThanOrEqual(1.0001);
    // The same thigh turn with the operator's pelvis still is the blend's own.
    const upright = recordingOf(still);
    const own = judgeMotion(inputTrack(upright), outputOf(upright, shownLeg), [seg]);
    expect(own.summary.worstSeamStepRatio).toBeGreaterThan(10);
  });
});

// ---- A body that holds together ---------------------------------------------------------------------

describe('interpenetration', () => {
  it('measures the closest distance between two segments', () => {
    expect(segmentDistance([0, 0, 0], [1, 0, 0], [0.5, 1, -1], [0.5, 1, 1])).toBeCloseTo(1, 9);
    expect(segmentDistance([0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0])).toBeCloseTo(1, 9);
  });

  it('finds a forearm through the torso, and none in a standing pose or a hand on the chest', () => {
    const through = positionsOf(
      armAt(0, (p) => {
        const s = readVec3(p, J.SpineMid);
        return [s[0] + 0.05, s[1] + 0.05, s[2] - 0.02]; // wrist behind the spine line: the forearm crosses it
      }),
    );
    const onChest = positionsOf(
      armAt(0, (p) => {
        const s = readVec3(p, J.SpineShoulder);
        return [s[0] + 0.02, s[1] - 0.12, s[2] + 0.12]; // wrist on the chest, in front of the line
      }),
    );
    expect(armPenetration(through, 'right')).toBeGreaterThan(0);
    expect(armPenetration(onChest, 'right')).toBeLessThan(0);
    expect(armPenetration(positionsOf(standingFeatures(0)), 'right')).toBeLessThan(0);
  });

  it('counts the frame only while that arm is replaced', () => {
    const rows = standing(10);
    const rec = recordingOf(rows);
    const bad = armAt(0, (p) => {
      const s = readVec3(p, J.SpineMid);
      return [s[0] + 0.05, s[1] + 0.05, s[2] - 0.02];
    });
    const replaced = rows.map((f, t): Shown => (t >= 5 ? { features: bad, replaced: ['right_arm'] } : { features: f }));
    const live = rows.map((f, t): Shown => (t >= 5 ? { features: bad } : { features: f }));
    const other = rows.map((f, t): Shown => (t >= 5 ? { features: bad, replaced: ['left_arm'] } : { features: f }));
    expect(Array.from(interpenetration(outputOf(rec, replaced))).filter((d) => d > 0)).toHaveLength(5);
    expect(judgeMotion(inputTrack(rec), outputOf(rec, replaced), []).summary.interpenetrationFrames).toBe(5);
    expect(judgeMotion(inputTrack(rec), outputOf(rec, live), []).summary.interpenetrationFrames).toBe(0);
    expect(judgeMotion(inputTrack(rec), outputOf(rec, other), []).summary.interpenetrationFrames).toBe(0);
  });
});

describe('foot slide', () => {
  const n = 20;
  const rows = standing(n);
  /** The shown body moves 5 mm a frame sideways from frame 5 on. */
  const sliding = (t: number): RootTransform => ({
    position: [ROOT.position[0] + 0.005 * Math.max(0, t - 5), ROOT.position[1], ROOT.position[2]],
    heading: 0,
  });

  it('adds up how far a replaced leg slides while the operator stands planted', () => {
    const rec = recordingOf(rows);
    const out = outputOf(
      rec,
      rows.map((f, t) => ({ features: f, root: sliding(t), replaced: ['left_leg'] as PartName[] })),
    );
    const s = footSlide(inputTrack(rec), out);
    expect(s.worstMm).toBeCloseTo(5 * (n - 6), 1);
    expect(judgeMotion(inputTrack(rec), out, []).summary.footSlideMm).toBeCloseTo(5 * (n - 6), 0);
  });

  it("is nothing while the leg follows the input, or while the operator's own foot moves", () => {
    const rec = recordingOf(rows);
    expect(
      footSlide(
        inputTrack(rec),
        outputOf(
          rec,
          rows.map((f, t) => ({ features: f, root: sliding(t) })),
        ),
      ).worstMm,
    ).toBe(0);
    const walking = recordingOf(
      rows,
      rows.map((_, t) => ({ position: [ROOT.position[0] + 0.02 * t, ROOT.position[1], ROOT.position[2]], heading: 0 })),
    );
    // The shown body moves 3 cm a frame, the walking operator 2: faster, but no planted foot to slide off.
    const faster = (t: number): RootTransform => ({
      position: [ROOT.position[0] + 0.03 * t, ROOT.position[1], ROOT.position[2]],
      heading: 0,
    });
    const out = outputOf(
      walking,
      rows.map((f, t) => ({ features: f, root: faster(t), replaced: ['left_leg'] as PartName[] })),
    );
    expect(footSlide(inputTrack(walking), out).worstMm).toBe(0);
  });
});

// ---- Calm, not a new gesture ---------------------------------------------------------------------------

describe('calm', () => {
  const n = 150;
  const rows = standing(n);
  const rec = recordingOf(rows);
  const raised = (t: number): Float64Array =>
    armAt(t / FPS, (p) => {
      const s = readVec3(p, J.ShoulderRight);
      return [s[0] - 0.1, s[1] + 0.35, s[2] + 0.1];
    });

  it('a replaced hand that rises above anything the operator did in the seconds before', () => {
    const out = outputOf(
      rec,
      rows.map((f, t): Shown => (t >= 100 ? { features: raised(t), replaced: ['right_arm'] } : { features: f })),
    );
    const [e] = calmEpisodes(inputTrack(rec), out);
    expect(e).toMatchObject({ part: 'right_arm', start: 100, end: n - 1 });
    expect(e!.handRiseM).toBeGreaterThan(0.5);
  });

  it('a replaced hand that stays where the operator held theirs rises by nothing and moves no faster', () => {
    const up = recordingOf(rows.map((_, t) => raised(t)));
    const out = outputOf(
      up,
      rows.map(
        (_, t): Shown => (t >= 100 ? { features: raised(t), replaced: ['right_arm'] } : { features: raised(t) }),
      ),
    );
    const [e] = calmEpisodes(inputTrack(up), out);
    expect(e!.handRiseM).toBeLessThan(0.005);
    expect(e!.speedRatio).toBeLessThanOrEqual(1);
  });
});

describe('added gestures', () => {
  it('knows the addressing gestures by segment name', () => {
    expect(addressingGesture('bow-45-a')).toBe('bow');
    expect(addressingGesture('wave-b')).toBe('wave');
    expect(addressingGesture('guide-c')).toBe('guide');
    expect(addressingGesture('point-a')).toBe('point');
    expect(addressingGesture('talk-a')).toBeNull();
    expect(addressingGesture('idle-g')).toBeNull();
    expect(addressingGesture('waveform')).toBeNull();
  });

  const n = 40;
  const rows = standing(n);
  const rec = recordingOf(rows);
  /** Right arm up (and, with both, the left arm too): a wave. */
  const waving = (t: number, both: boolean): Float64Array => {
    const f = standingFeatures(t / FPS);
    f[J.ElbowRight * 3 + 2] = -0.6;
    if (both) f[J.ElbowLeft * 3 + 2] = 0.6;
    return f;
  };
  const idle = segment(0, 'idle-a', standing(30), true);

  it('counts a replaced arm waving while the operator stands still', () => {
    const wave = segment(
      1,
      'wave-a',
      Array.from({ length: n }, (_, t) => waving(t, false)),
    );
    const out = outputOf(
      rec,
      rows.map((f, t): Shown => {
        const g = Float64Array.from(f);
        g.set(
          wave.frames.subarray(t * FEATURE_SIZE + J.ShoulderRight * 3, t * FEATURE_SIZE + J.ShoulderRight * 3 + 12),
          J.ShoulderRight * 3,
        );
        return { features: g, replaced: ['right_arm'], segment: { index: 1, name: 'wave-a', tau: t } };
      }),
    );
    const added = addedGestureFrames(inputTrack(rec), out, [idle, wave], restPose([idle, wave])!);
    expect(Array.from(added).every((a) => a === 1)).toBe(true);
    expect(judgeMotion(inputTrack(rec), out, [idle, wave]).summary.addedGestures).toBe(n);
  });

  it('does not count the same arm from a segment that addresses nobody, or a gesture the operator makes', () => {
    const talk = segment(
      1,
      'talk-a',
      Array.from({ length: n }, (_, t) => waving(t, false)),
    );
    const asTalk = outputOf(
      rec,
      rows.map((f): Shown => ({ features: f, replaced: ['right_arm'], segment: { index: 1, name: 'talk-a', tau: 0 } })),
    );
    expect(judgeMotion(inputTrack(rec), asTalk, [idle, talk]).summary.addedGestures).toBe(0);
    // Both arms wave in the segment; the operator waves with the left, the right is replaced.
    const wave = segment(
      1,
      'wave-a',
      Array.from({ length: n }, (_, t) => waving(t, true)),
    );
    const leftWaving = recordingOf(
      Array.from({ length: n }, (_, t) => {
        const f = standingFeatures(t / FPS);
        f[J.ElbowLeft * 3 + 2] = 0.6;
        return f;
      }),
    );
    const out = outputOf(
      leftWaving,
      Array.from({ length: n }, (_, t) => ({
        features: waving(t, true),
        replaced: ['right_arm'] as PartName[],
        segment: { index: 1, name: 'wave-a', tau: t },
      })),
    );
    expect(judgeMotion(inputTrack(leftWaving), out, [idle, wave]).summary.addedGestures).toBe(0);
  });
});

// ---- The report --------------------------------------------------------------------------------------

describe('judgeMotion', () => {
  it('names the worst moment and gives a clear error for tracks that do not match', () => {
    const rows = standing(10);
    const rec = recordingOf(rows);
    const bad = armAt(0, (p) => {
      const s = readVec3(p, J.SpineMid);
      return [s[0] + 0.05, s[1] + 0.05, s[2] - 0.02];
    });
    const r = judgeMotion(
      inputTrack(rec),
      outputOf(
        rec,
        rows.map((f, t): Shown => (t === 7 ? { features: bad, replaced: ['right_arm'] } : { features: f })),
      ),
      [],
    );
    expect(r.worst).toMatchObject({ frame: 7 });
    expect(['interpenetration', 'seam']).toContain(r.worst!.measure);
    expect(r.frameScore[7]).toBeGreaterThan(2);
    expect(r.summary).toEqual({
      flaggedFrames: 0,
      worstSeamStepRatio: expect.any(Number),
      addedGestures: 0,
      interpenetrationFrames: 1,
      footSlideMm: 0,
    });
    expect(() =>
      judgeMotion(
        inputTrack(recordingOf(standing(9))),
        outputOf(
          rec,
          rows.map((f) => ({ features: f })),
        ),
        [],
      ),
    ).toThrow(/9 frames/);
    const r2 = new OutputRecorder(rec);
    expect(() => r2.finish()).toThrow(/only 0 of 10/);
  });
});

describe('the model card section', () => {
  it('renders each group with its worst moment named, inside the card', async () => {
    const { renderModelCard } = await import('../../../../src/training/model-card-md.js');
    const { outputQualityRow } = await import('../../../../src/eval/output-quality/index.js');
    const rows = standing(10);
    const rec = recordingOf(rows);
    const bad = armAt(0, (p) => {
      const s = readVec3(p, J.SpineMid);
      return [s[0] + 0.05, s[1] + 0.05, s[2] - 0.02];
    });
    const report = judgeMotion(
      inputTrack(rec),
      outputOf(
        rec,
        rows.map((f, t): Shown => (t === 6 ? { features: bad, replaced: ['right_arm'] } : { features: f })),
      ),
      [],
    );
    const row = outputQualityRow('nose scratching', [{ name: 'synth/test/nose-scratch/1', fps: FPS, report }]);
    expect(row).toMatchObject({
      recordings: 1,
      frames: 10,
      interpenetrationFrames: 1,
      worst: { recording: 'synth/test/nose-scratch/1', time: 0.2 },
    });
    const md = renderModelCard({
      evaluation: { outputQuality: { scenarios: [row], real: [outputQualityRow('Ges01_wavehand', [])] } },
    });
    expect(md).toContain('## The corrected motion (output quality)');
    expect(md).toMatch(
      /\| nose scratching \| 1 \| 10 \| 1 \| 0 \(0\.000\) \| [\d.]+ \(\w+, synth\/test\/nose-scratch\/1 at 0\.\d s\) \| 0 \| 1 \|/,
    );
    expect(md).toContain('| Ges01_wavehand | 0 | 0 |');
    expect(renderModelCard({ evaluation: {} })).not.toContain('output quality');
  });
});
