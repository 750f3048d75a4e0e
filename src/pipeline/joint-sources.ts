import { FEATURE_SIZE, J, JOINT_COUNT, JOINT_PART, rotationVectorAngle } from '../core/index.js';
import { LEG_LIMBS } from './compose.js';
import type { MotionSegment } from '../models/index.js';
import { LIVE_BLEND, type LiveBlend } from './live-blend.js';
import { OperatorSpeed } from './operator-speed.js';

/** Frames of motion each side of a switch whose peak speed bounds the blend. */
const ENVELOPE_FRAMES = 15;
/**
 * The fastest motion (rad per frame) a blend's speed limit is taken from: a faster step of the joined
 * motions is a tracking glitch (the live view's inputJump, for the same reason), not a speed to copy.
 */
const ENVELOPE_MAX_STEP = LIVE_BLEND.inputJump;
/**
 * The share of the operator's own steps a blend (into a segment or back to the operator) stays under.
 * The seam goal is the session's 99th percentile, but live only the frames so far are known, and their
 * 99th percentile ran over the session's by up to 9% (a fast gesture early on weighs more in fewer
 * frames): the 97th keeps every blend after the first 3.5 s under it (validation: worst such seam 1.154
 * -> 1.000 of the session's p99; flagged output 767 -> 764, foot slide unchanged).
 */
const OPERATOR_QUANTILE = 0.97;
/**
 * Frames of the operator's motion (10 s at 30 fps) before their own pace alone bounds a blend into the
 * library. Until then the stored motion's own pace (OPERATOR_QUANTILE of its raw steps) bounds it
 * too: the first seconds are often a person's fastest (stepping in, the first reach), and a blend held
 * only to them ran over the session's own p99 (validation: nose scratches 1.345 and 1.307, a yawn and a
 * head scratch 1.13, all in the first 3.5 s, the yawn's after 93 frames, past the 90 a quantile needs).
 * Blends back to the operator keep the operator's pace: held to the library's too, they drew out the
 * first seconds' false flags on the real Kinect views (training split: flagged output 209 -> 296, foot
 * slide as recorded 6 -> 131 mm).
 */
const PRIOR_FRAMES = 300;

/*
 * BACK_AT_OWN_PACE. When someone is tracked again after nobody was, a joint blending from the idle motion
 * back to them may go at half their own fast pace (OPERATOR_QUANTILE), not only at the joined motions'
 * peak. What they did during the gap is unseen, and both sides can stand still
 * (the idle motion, their first frame back), so that peak is near zero and a large offset crawled at
 * BLEND_MIN_SPEED: in development stretch 610058 the operator lowered the arms during a 0.27 s dropout,
 * and the shown upper arm (2.8 rad off) took 10 s to come down, through the head (73 interpenetration
 * frames; our own detector flagged the slow swing). A new person's pace is not known yet (the quantile
 * needs 3 s of motion), so a step-in blends as before. Half that pace (BACK_PACE): at the whole of it two
 * validation seams went over the operator's own 99th percentile (1.13 and 1.06: the pace seen so far
 * overstates the recording's); at half, none, and the development set kept most of the gain (flagged
 * output 572 -> 430 against 411, interpenetration 73 -> 16 against 8).
 */
export const BACK_PACE = 0.5;
/*
 * LIBRARY_SEAM_PACE. A blend from one stored motion into another (a segment that ends and is picked again,
 * or the selector's next pick) joins no motion of the operator's, so nothing makes it hurry: it goes at
 * half the pace a blend into the library may take (paceCap). At the whole of it, the pace seen so far ran
 * over the session's own 99th percentile (development cross-legs 610050: the torso's bow-15-a ended and
 * reconnected to itself 0.13 rad away at 17.5 s, SpineBase at 0.017 rad a frame, 1.08 x its p99). At half:
 * development worst seam 1.08 -> 1.00, flagged output 0 and foot slide 1,380 mm unchanged; validation
 * synthetic foot slide 358 -> 344 mm, the rest unchanged. A replaced thigh re-blended because the pelvis
 * under it changed source takes the same segment-to-segment path (takeSwitch) and so the same half pace;
 * the figures above include it.
 */
const LIBRARY_SEAM_PACE = 0.5;
/** Where a joint's shown rotation comes from (0: nothing shown yet). */
const FROM_SEGMENT = 1;
const FROM_INPUT = 2;

/**
 * Which source each joint follows, frame to frame, and what the inertializer (compose.ts) needs at a
 * switch: the source's previous frame (so the offset is what was shown minus where the new source was),
 * and the blend's speed limit, the peak speed of the motions it joins. A live joint whose input jumps
 * (live blending only) is handled like a switch, from the input's own previous frame.
 */
export class JointSources {
  private readonly source = new Uint8Array(JOINT_COUNT);
  private previousInput: Float32Array | null = null;
  /** Ring of the input's per-joint step (rad) over the last ENVELOPE_FRAMES frames. */
  private readonly inputSpeed = new Float64Array(ENVELOPE_FRAMES * JOINT_COUNT);
  private inputSpeedHead = 0;
  private readonly jumped = new Uint8Array(JOINT_COUNT);
  private readonly segmentSpeed = new Map<number, Float32Array>();
  // What this frame's switches hand the inertializer.
  /** 1 where the joint switched source (or jumped) this frame. */
  readonly switched = new Uint8Array(JOINT_COUNT);
  /** The switching joints' source, one frame before (75). */
  readonly sourcePrevious = new Float64Array(FEATURE_SIZE);
  /** The switching joints' blend speed limit (rad per frame). */
  readonly envelope = new Float64Array(JOINT_COUNT);
  /** Live blending: frames a switching joint's blend is timed to (0: untimed). */
  readonly timed = new Float64Array(JOINT_COUNT);

  /** The operator's own speed per joint, over the whole session. */
  private readonly operator = new OperatorSpeed();

  /** Per joint, the library's own pace (libraryPace), once a blend needs it. */
  private libraryPaces: Float64Array | null = null;

  constructor(private readonly segments: readonly MotionSegment[]) {}

  reset(): void {
    this.operator.reset();
    this.source.fill(0);
    this.previousInput = null;
    this.inputSpeed.fill(0);
    this.jumped.fill(0);
  }

  /**
   * A tracked frame's input: its per-joint speed, and (live) which joints jumped. `released`: joints
   * whose hold of a guess ended this frame (GuessHold): their step to the input is no motion of the operator's.
   */
  trackInput(f: Float32Array, live: LiveBlend | null, released: ArrayLike<number> | null = null): void {
    this.inputSpeedHead = (this.inputSpeedHead + 1) % ENVELOPE_FRAMES;
    const o = this.inputSpeedHead * JOINT_COUNT;
    const prev = this.previousInput;
    for (let j = 0; j < JOINT_COUNT; j++) {
      const step = prev ? rotationVectorAngle(prev, j * 3, f, j * 3) : 0;
      // A jump is a glitch, not motion: it never widens the speed a later blend may take. Recordings
      // too: a sensor's hand tip that flips and flips back (2.4 rad twice) let a blend into the library
      // turn the tip 1.5 rad in one frame (bench/pipeline.bench.ts).
      const jump = live !== null && step > live.inputJump;
      this.jumped[j] = jump ? 1 : 0;
      const glitch = jump || step > ENVELOPE_MAX_STEP || (released !== null && released[j] !== 0);
      this.inputSpeed[o + j] = glitch ? 0 : step;
      if (prev && !glitch) this.operator.push(j, step);
    }
  }

  /** Nobody tracked this frame: no input speed to keep. */
  forgetInput(): void {
    this.inputSpeed.fill(0);
    this.jumped.fill(0);
  }

  /**
   * Sets every joint's source for this frame (segment where its part is masked, else the input) and
   * fills switched, sourcePrevious, envelope and timed for the joints that switch. `connectedAt` is the
   * segment frame a new connection was made at this frame (-1: none); `was` the segment and frame shown
   * the frame before; `released` the joints whose hold of a guess ended (GuessHold), blended like a jump;
   * `back`: the first frame with a body after nobody was tracked (BACK_AT_OWN_PACE).
   */
  switchSources(
    partMask: Uint8Array,
    segment: number | null,
    tau: number,
    connectedAt: number,
    was: { segment: number | null; tau: number },
    input: Float32Array | null,
    live: LiveBlend | null,
    presenceEdge: boolean,
    released: ArrayLike<number> | null = null,
    back = false,
  ): void {
    this.switched.fill(0);
    this.timed.fill(0);
    for (let j = 0; j < JOINT_COUNT; j++) {
      const source = partMask[JOINT_PART[j]!] ? FROM_SEGMENT : FROM_INPUT;
      const before = this.source[j]!;
      const switches = before !== 0 && (before !== source || (source === FROM_SEGMENT && connectedAt >= 0));
      // A live joint whose input jumped: blend from what was shown to the input's new place.
      const release = released !== null && released[j] !== 0;
      const jump = !switches && before === FROM_INPUT && source === FROM_INPUT && (this.jumped[j] !== 0 || release);
      this.source[j] = source;
      if (!switches && !jump) continue;
      this.switched[j] = 1;
      if (live && (presenceEdge || jump)) this.timed[j] = live.frames;
      const o = j * 3;
      if (jump) {
        // The input as its own previous frame: the offset is the whole jump, and the shown joint keeps
        // its own velocity into the blend; its pace is the input's speed before the jump (or timed).
        this.sourcePrevious[o] = input![o]!;
        this.sourcePrevious[o + 1] = input![o + 1]!;
        this.sourcePrevious[o + 2] = input![o + 2]!;
        // A held guess's release: the input was held still, so the operator's fast pace, not its peak.
        this.envelope[j] = release && !this.jumped[j] ? this.paceCap(j, true) : this.inputPeak(j);
        continue;
      }
      this.takeSwitch(j, source, before, segment, tau, connectedAt, was, input, release);
      if (back && source === FROM_INPUT) {
        // BACK_AT_OWN_PACE: half the operator's own fast pace, once it is known (a new person's is not).
        const own = BACK_PACE * this.paceCap(j, false);
        if (Number.isFinite(own)) this.envelope[j] = Math.max(this.envelope[j]!, own);
      }
    }
    // A replaced leg is carried in the room's frame, its thigh turned by the segment's pelvis tilt against
    // the one shown (compose.ts LimbRoots). When the pelvis changes source under a leg that stays replaced,
    // what the thigh's rotation means changes at once: the thigh blends across it as at a switch
    // (validation cross-legs: the torso joining the legs' replacement flicked a knee 0.095 rad in a frame).
    if (!this.switched[J.SpineBase] || segment === null) return;
    for (const { part, root, child } of LEG_LIMBS) {
      if (!partMask[part] || this.switched[child]) continue;
      for (const j of [root, child]) {
        this.switched[j] = 1;
        if (live && presenceEdge) this.timed[j] = live.frames;
        this.takeSwitch(j, FROM_SEGMENT, FROM_SEGMENT, segment, tau, connectedAt, was, input);
      }
    }
  }

  /** Joint j's new source's previous frame and its blend's speed limit (a switch, not an input jump). */
  private takeSwitch(
    j: number,
    source: number,
    before: number,
    segment: number | null,
    tau: number,
    connectedAt: number,
    was: { segment: number | null; tau: number },
    input: Float32Array | null,
    released = false,
  ): void {
    const o = j * 3;
    let src: ArrayLike<number>;
    let srcOff: number;
    if (source === FROM_SEGMENT) {
      const prevTau = connectedAt >= 0 ? Math.min(connectedAt, tau) : Math.max(0, tau - 1);
      src = this.segments[segment!]!.frames;
      srcOff = prevTau * FEATURE_SIZE + o;
    } else {
      // A guess held until this frame (GuessHold) steps to the input now, and that is no motion of the
      // operator's: the input as its own previous frame, or the inertializer let the blend go as fast as
      // that step (development cross-legs 610052: a knee 0.107 rad in one frame, 1.88 x its p99, as a
      // replacement ended on the frame a legs-together hold let go).
      src = released && input ? input : (this.previousInput ?? input!);
      srcOff = o;
    }
    this.sourcePrevious[o] = src[srcOff]!;
    this.sourcePrevious[o + 1] = src[srcOff + 1]!;
    this.sourcePrevious[o + 2] = src[srcOff + 2]!;
    const oldPeak =
      before === FROM_SEGMENT && was.segment !== null
        ? this.segmentPeak(was.segment, j, was.tau - ENVELOPE_FRAMES, was.tau)
        : this.inputPeak(j);
    const newPeak =
      source === FROM_SEGMENT ? this.segmentPeak(segment!, j, tau - 1, tau + ENVELOPE_FRAMES) : this.inputPeak(j);
    // No faster than the operator's own fast motion (OPERATOR_QUANTILE), even out of or into a faster
    // segment: the blend takes a few frames longer and the customer sees no flick (paceCap). (The
    // inertializer still lets the joint move as fast as its source itself does.)
    const cap = this.paceCap(j, source === FROM_SEGMENT);
    const libraryToLibrary = before === FROM_SEGMENT && source === FROM_SEGMENT;
    this.envelope[j] = Math.min(Math.max(oldPeak, newPeak), libraryToLibrary ? LIBRARY_SEAM_PACE * cap : cap);
  }

  /**
   * The fastest a blend of joint j may go: the operator's own OPERATOR_QUANTILE, and into the library,
   * until PRIOR_FRAMES of their motion were seen, the stored motion's pace too.
   */
  private paceCap(j: number, intoLibrary: boolean): number {
    const own = this.operator.quantile(j, OPERATOR_QUANTILE);
    return intoLibrary && this.operator.seen(j) < PRIOR_FRAMES ? Math.min(own, this.libraryPace(j)) : own;
  }

  /**
   * A switching joint that shows the operator's own value on both sides (a held limb root, compose.ts
   * LimbRoots): its blend keeps the operator's pace, not the segment's it was never shown at.
   */
  operatorPace(j: number): void {
    this.envelope[j] = this.correctionPace(j);
  }

  /**
   * The fastest a correction may turn joint j (rad per frame): the operator's own pace, as a held limb
   * root's blend goes (operatorPace), their recent peak until the session's quantile is known.
   */
  correctionPace(j: number): number {
    return Math.min(this.inputPeak(j), this.operator.quantile(j, OPERATOR_QUANTILE));
  }

  /**
   * The fastest a correction that comes and goes on its own (LegsApart) may turn joint j: the operator's
   * own fast pace over the session (OPERATOR_QUANTILE), which holds while nobody is tracked too (their
   * recent peak is then nothing); correctionPace until it is known.
   */
  ownPace(j: number): number {
    const own = this.paceCap(j, false);
    return Number.isFinite(own) ? own : this.correctionPace(j);
  }

  /** The frame is done: its input (null: nobody tracked) is the next frame's previous input. */
  endFrame(input: Float32Array | null): void {
    this.previousInput = input;
  }

  private inputPeak(j: number): number {
    let m = 0;
    for (let k = 0; k < ENVELOPE_FRAMES; k++) m = Math.max(m, this.inputSpeed[k * JOINT_COUNT + j]!);
    return m;
  }

  /**
   * Joint j's OPERATOR_QUANTILE step over the whole library, the stored motion's own pace (its
   * discontinuities left out, as in segmentPeak); taken at the first blend into the library.
   */
  private libraryPace(j: number): number {
    if (!this.libraryPaces) {
      const pace = new Float64Array(JOINT_COUNT);
      const speeds: Float32Array[] = [];
      let frames = 0;
      this.segments.forEach((seg, k) => {
        speeds.push(this.speedsOf(k));
        frames += seg.length;
      });
      const col = new Float64Array(frames);
      for (let q = 0; q < JOINT_COUNT; q++) {
        let n = 0;
        for (const sp of speeds) {
          for (let t = JOINT_COUNT + q; t < sp.length; t += JOINT_COUNT) {
            const v = sp[t]!;
            if (v <= ENVELOPE_MAX_STEP) col[n++] = v;
          }
        }
        const sorted = col.subarray(0, n).sort();
        pace[q] = n ? sorted[Math.min(n - 1, Math.floor(OPERATOR_QUANTILE * n))]! : 0;
      }
      this.libraryPaces = pace;
    }
    return this.libraryPaces[j]!;
  }

  /** Peak per-frame rotation of joint j over segment frames [from, to]. */
  private segmentPeak(k: number, j: number, from: number, to: number): number {
    const seg = this.segments[k]!;
    const sp = this.speedsOf(k);
    let m = 0;
    for (let t = Math.max(1, from); t <= Math.min(seg.length - 1, to); t++) {
      const v = sp[t * JOINT_COUNT + j]!;
      // A segment's own discontinuity (a flipped tip in its source) is no speed for a blend either.
      if (v <= ENVELOPE_MAX_STEP) m = Math.max(m, v);
    }
    return m;
  }

  /** Segment k's per-frame, per-joint rotation (rad), computed once. */
  private speedsOf(k: number): Float32Array {
    const seg = this.segments[k]!;
    let sp = this.segmentSpeed.get(k);
    if (!sp) {
      sp = new Float32Array(seg.length * JOINT_COUNT);
      for (let t = 1; t < seg.length; t++) {
        for (let q = 0; q < JOINT_COUNT; q++)
          sp[t * JOINT_COUNT + q] = rotationVectorAngle(
            seg.frames,
            (t - 1) * FEATURE_SIZE + q * 3,
            seg.frames,
            t * FEATURE_SIZE + q * 3,
          );
      }
      this.segmentSpeed.set(k, sp);
    }
    return sp;
  }
}
