import { describe, expect, it } from 'vitest';
import { FEATURE_SIZE, J, JOINT_PART, PART_COUNT } from '../../../src/core/index.js';
import type { MotionSegment } from '../../../src/models/model-types.js';
import { JointSources } from '../../../src/pipeline/joint-sources.js';

/** The right elbow turning `speed` rad a frame about x, from `from`; every other joint still. */
function turning(frames: number, speed: number, from = 0): Float32Array[] {
  return Array.from({ length: frames }, (_, t) => {
    const f = new Float32Array(FEATURE_SIZE);
    f[J.ElbowRight * 3] = from + speed * t;
    return f;
  });
}

function segmentOf(rows: Float32Array[]): MotionSegment {
  const frames = new Float32Array(rows.length * FEATURE_SIZE);
  rows.forEach((r, t) => frames.set(r, t * FEATURE_SIZE));
  return { index: 0, name: 'fast', frames, length: rows.length, idle: false };
}

describe('JointSources: the speed a blend may take', () => {
  const arm = JOINT_PART[J.ElbowRight]!;
  const mask = (on: boolean): Uint8Array => {
    const m = new Uint8Array(PART_COUNT);
    if (on) m[arm] = 1;
    return m;
  };

  /** 5 s of the operator's elbow at `operator` rad/frame, 1 s of a segment at 0.2, then back. */
  function backToOperator(operator: number): number {
    const src = new JointSources([segmentOf(turning(60, 0.2))]);
    const input = turning(181, operator);
    for (let t = 0; t < 180; t++) {
      src.trackInput(input[t]!, null);
      const replaced = t >= 120;
      src.switchSources(
        mask(replaced),
        replaced ? 0 : null,
        t - 120,
        t === 120 ? 0 : -1,
        { segment: replaced ? 0 : null, tau: t - 121 },
        input[t]!,
        null,
        false,
      );
      src.endFrame(input[t]!);
    }
    src.trackInput(input[180]!, null);
    src.switchSources(mask(false), null, 0, -1, { segment: 0, tau: 59 }, input[180]!, null, false);
    expect(src.switched[J.ElbowRight]).toBe(1);
    return src.envelope[J.ElbowRight]!;
  }

  /** The operator's `input` frames, then, on its last frame, a switch into a segment at 0.2: its envelope. */
  function intoSegment(input: Float32Array[]): number {
    const src = new JointSources([segmentOf(turning(60, 0.2))]);
    const last = input.length - 1;
    for (let t = 0; t < last; t++) {
      src.trackInput(input[t]!, null);
      src.switchSources(mask(false), null, 0, -1, { segment: null, tau: 0 }, input[t]!, null, false);
      src.endFrame(input[t]!);
    }
    src.trackInput(input[last]!, null);
    src.switchSources(mask(true), 0, 0, 0, { segment: null, tau: 0 }, input[last]!, null, false);
    expect(src.switched[J.ElbowRight]).toBe(1);
    return src.envelope[J.ElbowRight]!;
  }

  it("holds a blend back to the operator to the operator's own fast speed, not the segment's", () => {
    expect(backToOperator(0.01)).toBeLessThanOrEqual(0.01);
    expect(backToOperator(0.01)).toBeGreaterThan(0.0095);
    // An operator faster than the segment: the joined motions' peak stands.
    expect(backToOperator(0.25)).toBeGreaterThanOrEqual(0.2);
  });

  it("keeps a margin under the operator's fastest moments: a few quick frames in 4 s do not set the pace", () => {
    // 4 s of the elbow at 0.01 rad a frame with three quick frames (0.2) at the start: 2.5% of the frames,
    // over the session's 1% but under the 3% the blends leave out (the frames so far overstate the tail).
    const steps = Array.from({ length: 120 }, (_, t) => (t >= 5 && t < 8 ? 0.2 : 0.01));
    const input: Float32Array[] = [];
    let angle = 0;
    for (const st of steps) {
      angle += st;
      const f = new Float32Array(FEATURE_SIZE);
      f[J.ElbowRight * 3] = angle;
      input.push(f);
    }
    expect(intoSegment(input)).toBeLessThanOrEqual(0.01);
  });

  /**
   * `seen` frames of the operator's elbow at 0.03 rad/frame, then nobody for 8 frames (a still idle
   * segment shown), then the operator again, still, far from the idle pose: the elbow's envelope back.
   */
  function backAfterNobody(seen: number, back: boolean): number {
    const still = new Float32Array(FEATURE_SIZE);
    const idle: MotionSegment = { ...segmentOf(Array.from({ length: 60 }, () => still)), name: 'idle-a', idle: true };
    const src = new JointSources([idle]);
    const input = turning(seen, 0.03);
    for (let t = 0; t < seen; t++) {
      src.trackInput(input[t]!, null);
      src.switchSources(mask(false), null, 0, -1, { segment: null, tau: 0 }, input[t]!, null, false);
      src.endFrame(input[t]!);
    }
    const all = new Uint8Array(PART_COUNT).fill(1);
    src.forgetInput();
    for (let k = 0; k < 8; k++) {
      src.switchSources(all, 0, k, k === 0 ? 0 : -1, { segment: k === 0 ? null : 0, tau: k - 1 }, null, null, false);
      src.endFrame(null);
    }
    const there = new Float32Array(FEATURE_SIZE);
    there[J.ElbowRight * 3] = 2.8; // the arm lowered during the gap
    src.trackInput(there, null);
    src.switchSources(mask(false), null, 0, -1, { segment: 0, tau: 7 }, there, null, false, null, back);
    expect(src.switched[J.ElbowRight]).toBe(1);
    return src.envelope[J.ElbowRight]!;
  }

  it("blends back after nobody was tracked at half the operator's own fast pace, once it is known", () => {
    // Both sides stood still: the joined motions' peak is nothing, and 2.8 rad crawled at the least speed.
    expect(backAfterNobody(150, false)).toBeLessThan(0.005);
    const own = backAfterNobody(150, true);
    expect(own).toBeGreaterThan(0.0125);
    expect(own).toBeLessThanOrEqual(0.015);
    // A person seen too briefly to know their pace (a step-in) blends as before.
    expect(backAfterNobody(20, true)).toBeLessThan(0.005);
  });

  it('blends one stored motion into another at half the pace a blend into the library may take', () => {
    // 400 frames of the operator's elbow at 0.01 rad a frame (past the first 10 s, so their pace alone
    // bounds a blend), then the segment (0.2 rad a frame) shown, and 30 frames on it reconnects to itself.
    const src = new JointSources([segmentOf(turning(60, 0.2))]);
    const input = turning(431, 0.01);
    for (let t = 0; t < 400; t++) {
      src.trackInput(input[t]!, null);
      src.switchSources(mask(false), null, 0, -1, { segment: null, tau: 0 }, input[t]!, null, false);
      src.endFrame(input[t]!);
    }
    src.trackInput(input[400]!, null);
    src.switchSources(mask(true), 0, 0, 0, { segment: null, tau: 0 }, input[400]!, null, false);
    const into = src.envelope[J.ElbowRight]!;
    expect(into).toBeCloseTo(0.01, 3);
    src.endFrame(input[400]!);
    for (let k = 1; k < 30; k++) {
      src.trackInput(input[400 + k]!, null);
      src.switchSources(mask(true), 0, k, -1, { segment: 0, tau: k - 1 }, input[400 + k]!, null, false);
      expect(src.switched[J.ElbowRight]).toBe(0);
      src.endFrame(input[400 + k]!);
    }
    src.trackInput(input[430]!, null);
    src.switchSources(mask(true), 0, 10, 10, { segment: 0, tau: 29 }, input[430]!, null, false);
    expect(src.switched[J.ElbowRight]).toBe(1);
    // No motion of the operator's in it: half the pace, though both stored motions run at 0.2.
    expect(src.envelope[J.ElbowRight]).toBeCloseTo(into / 2, 4);
  });

  it("takes the joined motions' peak while too little of the operator was seen to know its speed", () => {
    expect(intoSegment(turning(11, 0.01))).toBeCloseTo(0.2, 3);
  });

  it('blends a replaced thigh when the pelvis under it changes source (its leg tilt changes at once)', () => {
    const legs = [JOINT_PART[J.KneeLeft]!, JOINT_PART[J.KneeRight]!];
    const torso = JOINT_PART[J.SpineBase]!;
    const rows = turning(60, 0.01);
    rows.forEach((r, t) => {
      r[J.KneeLeft * 3] = 0.3 + 0.001 * t;
      r[J.SpineBase * 3] = 0.2;
    });
    const src = new JointSources([segmentOf(rows)]);
    const input = turning(12, 0.01);
    const parts = (withTorso: boolean): Uint8Array => {
      const m = new Uint8Array(PART_COUNT);
      for (const q of legs) m[q] = 1;
      if (withTorso) m[torso] = 1;
      return m;
    };
    for (let t = 0; t < 12; t++) {
      src.trackInput(input[t]!, null);
      // Legs from the segment from frame 2 on; the torso joins them at frame 10 (the same segment playing).
      const m = t < 2 ? new Uint8Array(PART_COUNT) : parts(t >= 10);
      src.switchSources(
        m,
        t < 2 ? null : 0,
        t,
        t === 2 ? 0 : -1,
        { segment: t < 3 ? null : 0, tau: t - 1 },
        input[t]!,
        null,
        false,
      );
      if (t === 10) {
        expect(src.switched[J.SpineBase]).toBe(1);
        for (const j of [J.HipLeft, J.KneeLeft, J.HipRight, J.KneeRight]) expect(src.switched[j]).toBe(1);
        // From the segment's own previous frame (LimbRoots retargets it with the new tilt).
        expect(src.sourcePrevious[J.KneeLeft * 3]).toBeCloseTo(0.3 + 0.001 * 9, 6);
        // The shin and foot hang from the knee: their rotations mean the same under any pelvis.
        expect(src.switched[J.AnkleLeft]).toBe(0);
      } else if (t > 2) {
        expect(src.switched[J.KneeLeft]).toBe(0);
      }
      src.endFrame(input[t]!);
    }
  });

  describe('the first 10 s: the stored motion bounds a blend into the library', () => {
    // A library whose motion is mostly slow (0.01 rad a frame) with one fast segment (0.2): its 97th
    // percentile is the slow pace.
    const library = (): MotionSegment[] => [
      segmentOf(turning(60, 0.2)),
      { ...segmentOf(turning(2000, 0.01)), index: 1, name: 'slow' },
    ];
    /** `frames` of the operator's elbow at `speed`, then a switch into (or out of) the fast segment. */
    function blend(frames: number, speed: number, into: boolean): number {
      const src = new JointSources(library());
      const input = turning(frames + 1, speed);
      for (let t = 0; t < frames; t++) {
        src.trackInput(input[t]!, null);
        src.switchSources(
          mask(!into),
          into ? null : 0,
          t,
          t === 0 && !into ? 0 : -1,
          { segment: into ? null : 0, tau: t - 1 },
          input[t]!,
          null,
          false,
        );
        src.endFrame(input[t]!);
      }
      src.trackInput(input[frames]!, null);
      src.switchSources(
        mask(into),
        into ? 0 : null,
        0,
        into ? 0 : -1,
        { segment: into ? null : 0, tau: 20 },
        input[frames]!,
        null,
        false,
      );
      expect(src.switched[J.ElbowRight]).toBe(1);
      return src.envelope[J.ElbowRight]!;
    }

    it("holds an early blend into the library to the library's own pace, however fast the operator", () => {
      // 2 s of a fast operator (0.3): their quantile is not known yet, the fast segment's peak is 0.2.
      expect(blend(60, 0.3, true)).toBeCloseTo(0.01, 6);
      // 5 s: their own quantile (0.3) is known, but the first seconds are often a person's fastest.
      expect(blend(150, 0.3, true)).toBeCloseTo(0.01, 6);
    });

    it("then the operator's own pace alone", () => {
      expect(blend(320, 0.05, true)).toBeGreaterThan(0.045);
      expect(blend(320, 0.05, true)).toBeLessThanOrEqual(0.05);
    });

    it("never holds a blend back to the operator to the library's pace", () => {
      // Back from the fast segment after 2 s: the joined motions' peak (the operator's 0.3).
      expect(blend(60, 0.3, false)).toBeCloseTo(0.3, 4);
    });
  });
});

describe('JointSources: a replacement that ends as a held guess is let go', () => {
  const arm = JOINT_PART[J.ElbowRight]!;
  /** 2 s replaced, then back to the input, whose elbow GuessHold held at 0 and lets go at 0.3 on that frame. */
  function endWith(released: boolean): { prev: number; now: number } {
    const src = new JointSources([segmentOf(turning(90, 0.01))]);
    const held = new Float32Array(FEATURE_SIZE);
    const let_go = new Float32Array(FEATURE_SIZE);
    let_go[J.ElbowRight * 3] = 0.3;
    const on = new Uint8Array(PART_COUNT);
    on[arm] = 1;
    for (let t = 0; t < 60; t++) {
      src.trackInput(held, null);
      src.switchSources(on, 0, t, t === 0 ? 0 : -1, { segment: 0, tau: t - 1 }, held, null, false);
      src.endFrame(held);
    }
    const rel = new Uint8Array(25);
    if (released) rel[J.ElbowRight] = 1;
    src.trackInput(let_go, null, rel);
    src.switchSources(new Uint8Array(PART_COUNT), null, 0, -1, { segment: 0, tau: 59 }, let_go, null, false, rel);
    expect(src.switched[J.ElbowRight]).toBe(1);
    return { prev: src.sourcePrevious[J.ElbowRight * 3]!, now: let_go[J.ElbowRight * 3]! };
  }

  it('takes the input as its own previous frame, so the release is no source motion for the blend to copy', () => {
    const { prev, now } = endWith(true);
    expect(prev).toBeCloseTo(now, 6);
    // An ordinary end of a replacement blends from the input's previous frame.
    expect(endWith(false).prev).toBe(0);
  });
});
