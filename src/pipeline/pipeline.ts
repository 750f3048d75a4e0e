import { DecorumError } from '../core/errors.js';
import { angleBetween, fromRotationVector } from '../core/math/quat.js';
import type { RootTransform } from '../core/features/pose-features.js';
import { bodyFrame, decodePose, encodePose, headingOf } from '../core/features/pose-features.js';
import { FEATURE_SIZE, JOINT_COUNT, JOINT_NAMES, JOINT_PART, PART_COUNT, PART_NAMES } from '../core/skeleton/joints.js';
import type { PartName } from '../core/skeleton/joints.js';
import { isMeasured } from '../core/skeleton/joint-definition.js';
import { DEFAULT_BONE_LENGTH } from '../core/skeleton/rest.js';
import { contactHintsOf } from '../models/card.js';
import { ModelOutputError, checkModelOutput } from '../models/output-check.js';
import type { OutputSummary } from '../eval/output-quality/judge.js';
import type { Models, MotionSegment } from '../models/model-types.js';
import { BaselineScorer } from './baseline.js';
import { Inertializer, RootBlender, composeEq1 } from './compose.js';
import { inverseScale, tauConnect, tauSimilar } from './connection.js';
import { FLAG_BASELINE, FLAG_PROPOSED, PartFlagger, methodsOf } from './flags.js';
import { PoseHistory } from './history.js';
import { MeasuredEvidence } from './measured-evidence.js';
import { ScoreHold } from './score-hold.js';
import type { HeldFrame } from './score-hold.js';
import { AddressingGate } from './addressing.js';
import { allCandidates, idleCandidates, pickSegment } from './selection.js';
import type { SelectReason } from './selection.js';
import type { PipelineSettings } from './settings.js';
import { effectiveThresholds, validateSettings } from './settings.js';

/** One frame in. Give features or positions (or both); neither, or null, means nobody is tracked. */
export interface PipelineInput {
  /** 75 pose features (src/core/features); computed from positions when absent. */
  features?: Float32Array | null;
  /** Root transform; computed from positions when absent (identity when only features are given). */
  root?: RootTransform | null;
  /** 25 per-joint tracking confidences in [0, 1]; all 1 when absent. */
  confidence?: ArrayLike<number> | null;
  /** 75 joint positions, world metres; decoded from the features with adult bone lengths when absent. */
  positions?: ArrayLike<number> | null;
}

export interface SegmentRef {
  index: number;
  name: string;
  /** The segment frame shown at this frame. */
  tau: number;
}

export interface FrameOutput {
  i: number;
  /** A body was tracked (and not lost) in this frame. */
  present: boolean;
  /** The avatar plays idle motion: nobody tracked, or every part unreliable. */
  idle: boolean;
  /** Proposed (autoencoder) scores, 25; zeros without a body. */
  scores: Float32Array;
  /** Baseline (rules) scores, 25; zeros without a body. */
  baselineScores: Float32Array;
  /** Per joint, FLAG_PROPOSED | FLAG_BASELINE of the methods in use that flag it. */
  jointFlags: Uint8Array;
  /** Per part (PART_NAMES order), the methods holding it flagged (after hysteresis and dwell); 0 = live. */
  partFlags: Uint8Array;
  flaggedJoints: number[];
  flaggedParts: PartName[];
  /**
   * Parts none of whose scores rest on measured joints (measured-evidence.ts): only inferred or placed,
   * so they are reported as untracked and never flagged by the autoencoder; empty without a body.
   */
  untrackedParts: PartName[];
  segment: SegmentRef | null;
  /** The output pose: 75 features and the root, ready for the avatar. */
  features: Float32Array;
  root: RootTransform;
  /** Some joint is still inertializing towards its source. */
  blending: boolean;
  /** Per joint, the inertialization offset (rad) still between the shown pose and its source; 0 = settled. */
  offsets: Float32Array;
}

/** Stages timed when a clock is given (benchmarks only; the outputs never depend on it). */
export const STAGES = ['features', 'reliability', 'baseline', 'flags', 'selection', 'compose'] as const;
export type Stage = (typeof STAGES)[number];

export interface PipelineOptions {
  /** Frame rate of the input (default 30). */
  fps?: number;
  /** Milliseconds clock (e.g. performance.now) to time each stage of every step into stageMs. */
  clock?: () => number;
  /** Root shown before anyone is tracked (default: the origin, facing +Z). */
  initialRoot?: RootTransform;
  /** Blending for a live display (LIVE_BLEND); default off. See LiveBlend. */
  liveBlend?: LiveBlend;
  /**
   * Frames the scores look ahead, which is the display delay: 0 (a causal detector, no delay) up to the
   * model card's thresholds.lookaheadFrames, which is the default. Fewer than calibrated catch each reach
   * later and flag no more frames (the thresholds were set for the wider window).
   */
  lookahead?: number;
}

/**
 * Blending for a live display, where the input is a webcam's pose estimates and people come and go.
 * Off (recordings, the CLI) the pipeline's blends are never faster than the motions they join and its
 * live joints are the input exactly. On:
 * - a live joint whose input turns more than `inputJump` (rad) in one frame has jumped (a tracking
 *   glitch): it is inertialized like a switch of source, so the shown joint never jumps with the
 *   tracking; scores and flags still see the raw input;
 * - the blends at a presence edge (someone steps in, or leaves for the idle motion) and out of a jump
 *   are timed: they may go as fast as their offset / `frames` per frame, so they end in about `frames`
 *   frames even when the person and the idle motion stand still (the motions' own speed would take
 *   seconds).
 */
export interface LiveBlend {
  inputJump: number;
  frames: number;
}

export interface Pipeline {
  /**
   * One frame in; out comes the frame `delay` frames before it (null while the first frames fill the
   * lookahead), so output i is always input i.
   *
   * Throws DecorumError naming the frame for a frame it refuses: malformed input, or a reliability score
   * that is not a finite number (a NaN would pass every threshold as "appropriate"). A refused frame is
   * not taken: nothing changes, and the next frame gets its index and is scored as if it had not come.
   * A selector that gives no finite probabilities throws too, for the frame being composed (the one
   * `delay` frames back); the frame stepped in was taken (`taken` counts it), that one output is lost,
   * and the next step composes as usual.
   */
  step(input: PipelineInput): Promise<FrameOutput | null>;
  /** Frames taken in since the last reset (refused ones not counted): the index the next one gets. */
  readonly taken: number;
  /**
   * The frames still held back by the lookahead (at the end of a recording). The stream may go on
   * afterwards as after a gap in tracking; output i is still input i.
   */
  flush(): Promise<FrameOutput[]>;
  /** Frames between a frame going in and coming out (the lookahead). */
  readonly delay: number;
  /** With a clock: milliseconds each stage (STAGES order) took in the last step. */
  readonly stageMs: Float64Array | null;
  /** Back to frame 0, forgetting the performer. */
  reset(): void;
  /** Takes effect from the next frame (the state so far is kept). */
  setSettings(s: PipelineSettings): void;
  readonly settings: PipelineSettings;
}

/** A validated, ready-to-score input frame. */
interface Prepared {
  features: Float32Array;
  root: RootTransform;
  positions: ArrayLike<number>;
  confidence: ArrayLike<number> | null;
  /** Per part, 1 when untracked (MeasuredEvidence); set once the frame's scores are masked. */
  untracked?: Uint8Array;
}

/** Frames of motion each side of a switch whose peak speed bounds the blend. */
const ENVELOPE_FRAMES = 15;
/**
 * The live view's blending. inputJump 0.35 rad a frame (10.5 rad/s) is faster than a person at a store
 * counter turns a joint; webcam pose estimation jumps by more (a wrist flipped from one estimate to the
 * next, the first estimates of someone stepping in half out of view, a held estimate catching up after
 * a stall). 15 frames: a step-in blend takes about half a second; a full turn (pi) then moves at most
 * 0.21 rad a frame, under inputJump.
 */
export const LIVE_BLEND: Readonly<LiveBlend> = Object.freeze({ inputJump: 0.35, frames: 15 });
/**
 * The fastest motion (rad per frame) a blend's speed limit is taken from: a faster step of the joined
 * motions is a tracking glitch (the live view's inputJump, for the same reason), not a speed to copy.
 */
const ENVELOPE_MAX_STEP = LIVE_BLEND.inputJump;
const SEG = 1;
const INPUT = 2;

/**
 * Turns a PipelineInput into features, root, positions and confidence, or null when nobody is tracked
 * (no data, or mean confidence under the setting). Throws DecorumError for malformed data.
 */
function prepare(input: PipelineInput, frame: number, s: PipelineSettings): Prepared | null {
  const { features, positions, confidence } = input;
  if (!features && !positions) return null;
  if (confidence) {
    if (confidence.length !== JOINT_COUNT) throw new DecorumError(`needs ${JOINT_COUNT} values`, { frame, field: 'confidence' });
    let sum = 0;
    for (let j = 0; j < JOINT_COUNT; j++) {
      const c = confidence[j]!;
      if (!Number.isFinite(c)) throw new DecorumError('not a finite number', { frame, field: `confidence[${j}]` });
      sum += c;
    }
    if (sum / JOINT_COUNT < s.minTrackingConfidence) return null;
  }
  if (positions) checkFinite(positions, FEATURE_SIZE, frame, 'positions');
  let f: Float32Array;
  let root: RootTransform | null = input.root ?? null;
  if (features) {
    checkFinite(features, FEATURE_SIZE, frame, 'features');
    f = features;
    if (!root && positions) {
      root = { position: [positions[0]!, positions[1]!, positions[2]!], heading: headingOf(bodyFrame(positions)) };
    }
  } else {
    const tmp = new Float64Array(FEATURE_SIZE);
    const r = encodePose(positions!, tmp);
    f = Float32Array.from(tmp);
    root ??= r;
  }
  root ??= { position: [0, 0, 0], heading: 0 };
  const pos = positions ?? decodePose(f, root, DEFAULT_BONE_LENGTH);
  return { features: f, root, positions: pos, confidence: confidence ?? null };
}

function checkFinite(a: ArrayLike<number>, n: number, frame: number, field: string): void {
  if (a.length !== n) throw new DecorumError(`needs ${n} values, got ${a.length}`, { frame, field });
  for (let i = 0; i < n; i++) if (!Number.isFinite(a[i]!)) throw new DecorumError('not a finite number', { frame, field: `${field}[${i}]` });
}

/**
 * Everything after the autoencoder, frame by frame: baseline scores, flags, selection, connection,
 * composition. The autoencoder's scores come in from outside, so a whole recording can batch them.
 */
class PipelineCore {
  settings!: PipelineSettings;
  private thrP!: Float64Array;
  private usesP = true;
  private usesB = false;
  private readonly dt: number;
  private readonly segs: MotionSegment[];
  private readonly invScale: Float64Array;
  private readonly idleCands: number[];
  private readonly allCands: number[];
  private readonly gate: AddressingGate;
  private readonly segSpeed = new Map<number, Float32Array>();
  private readonly baseline: BaselineScorer;
  private readonly flagger = new PartFlagger();
  private readonly inert = new Inertializer();
  readonly rootBlend = new RootBlender();
  private readonly outputs: PoseHistory;
  private readonly selWindow: Float32Array;
  // Per-frame state.
  /** Index of the next frame to step. */
  frame = 0;
  private seg: number | null = null;
  private segIdle = false;
  private tau = 0;
  private readonly kind = new Uint8Array(JOINT_COUNT);
  private prevInput: Float32Array | null = null;
  private readonly inputSpeed = new Float64Array(ENVELOPE_FRAMES * JOINT_COUNT);
  private inputSpeedHead = 0;
  /** Live blending (null: off); per joint whether the input jumped this frame; presence last frame. */
  liveBlend: LiveBlend | null = null;
  private readonly jumped = new Uint8Array(JOINT_COUNT);
  private readonly timed = new Float64Array(JOINT_COUNT);
  private wasPresent = false;
  // Scratch.
  private readonly target = new Float64Array(FEATURE_SIZE);
  private readonly sourcePrev = new Float64Array(FEATURE_SIZE);
  private readonly switched = new Uint8Array(JOINT_COUNT);
  private readonly envelope = new Float64Array(JOINT_COUNT);
  private readonly out = new Float64Array(FEATURE_SIZE);
  private readonly partMask = new Uint8Array(PART_COUNT);
  private readonly baseTmp = new Float64Array(JOINT_COUNT);
  private readonly ratioP = new Float64Array(JOINT_COUNT);
  private readonly ratioB = new Float64Array(JOINT_COUNT);
  /** Stage timing (benchmarks): clock and the last step's milliseconds per stage. */
  clock: (() => number) | null = null;
  readonly stageMs = new Float64Array(STAGES.length);

  constructor(readonly models: Models, settings: PipelineSettings, fps: number) {
    this.dt = 1 / fps;
    this.baseline = new BaselineScorer(fps);
    const lib = models.library;
    const K = models.selector.segmentCount;
    this.segs = new Array<MotionSegment>(K);
    for (const s of lib.segments) {
      if (!Number.isInteger(s.index) || s.index < 0 || s.index >= K || this.segs[s.index]) {
        throw new DecorumError(`segment index ${s.index} is not unique in [0, ${K})`, { field: `library.segments[${s.name}]` });
      }
      if (s.frames.length !== s.length * FEATURE_SIZE) {
        throw new DecorumError(`has ${s.frames.length} values for ${s.length} frames`, { field: `library.segments[${s.name}].frames` });
      }
      this.segs[s.index] = s;
    }
    const present = lib.segments.filter((s) => s.length > 0);
    if (!present.length) throw new DecorumError('the segment library is empty', { field: 'library.segments' });
    this.invScale = inverseScale(lib.channelScale);
    this.idleCands = idleCandidates(present).sort((a, b) => a - b);
    this.allCands = allCandidates(present).sort((a, b) => a - b);
    this.gate = new AddressingGate(present);
    this.outputs = new PoseHistory(Math.max(2, models.selector.window));
    this.selWindow = new Float32Array(models.selector.window * FEATURE_SIZE);
    this.setSettings(settings);
  }

  setSettings(s: PipelineSettings): void {
    this.settings = validateSettings(s);
    this.thrP = effectiveThresholds(this.settings, this.models.thresholds.joint);
    this.usesP = this.settings.method !== 'baseline';
    this.usesB = this.settings.method !== 'proposed';
  }

  reset(): void {
    this.frame = 0;
    this.seg = null;
    this.segIdle = false;
    this.tau = 0;
    this.kind.fill(0);
    this.prevInput = null;
    this.inputSpeed.fill(0);
    this.jumped.fill(0);
    this.wasPresent = false;
    this.baseline.reset();
    this.flagger.reset();
    this.inert.reset();
    this.rootBlend.reset();
    this.outputs.clear();
  }

  /** One frame, with its held autoencoder scores (ScoreHold), or nulls when nobody is tracked. */
  async step(p: Prepared | null, proposed: ArrayLike<number> | null): Promise<FrameOutput> {
    const s = this.settings;
    const i = this.frame++;
    const present = p !== null;
    const scores = new Float32Array(JOINT_COUNT);
    const baselineScores = new Float32Array(JOINT_COUNT);

    const clock = this.clock;
    let t0 = clock ? clock() : 0;
    const lap = (stage: number): void => {
      if (!clock) return;
      const t = clock();
      this.stageMs[stage] = t - t0;
      t0 = t;
    };
    // 1-2. Reliability and flags.
    if (p) {
      if (proposed) scores.set(proposed);
      this.baseline.score(p.positions, p.confidence, this.baseTmp);
      baselineScores.set(this.baseTmp);
      lap(2);
      for (let j = 0; j < JOINT_COUNT; j++) {
        this.ratioP[j] = scores[j]! / this.thrP[j]!;
        this.ratioB[j] = baselineScores[j]! / s.baselineThreshold;
      }
      this.flagger.update(this.usesP ? this.ratioP : null, this.usesB ? this.ratioB : null, s);
      this.trackInputSpeed(p.features);
    } else {
      this.baseline.resetMotion();
      this.flagger.reset();
      this.inputSpeed.fill(0);
      this.jumped.fill(0);
      lap(2);
    }
    lap(3);
    const idle = !present || this.flagger.allFlagged();
    const needSegment = idle || this.flagger.anyFlagged();

    // 3. Selection and 4. connection (eq. 2).
    const oldSeg = this.seg;
    const oldTau = this.tau;
    let connectedAt = -1; // tau_similar when a new connection was made this frame
    if (!needSegment) {
      this.seg = null;
    } else {
      let reason: SelectReason | null = null;
      if (this.seg === null || idle !== this.segIdle) reason = idle ? 'idle' : 'flagged';
      else if (!idle && this.flagger.entered.some((e) => e !== 0)) reason = 'flagged';
      else if (this.tau + 1 >= this.segs[this.seg]!.length) reason = 'ended';
      if (reason) {
        // A part replaced on its own never plays a wave, point, bow or guide the operator is not making.
        const k = await this.select(idle ? this.idleCands : this.gate.allowed(this.allCands, this.flagger.state, p!.features), p, i);
        if (k === this.seg && this.tau + 1 < this.segs[k]!.length) {
          this.tau++;
        } else {
          const seg = this.segs[k]!;
          const prev = this.outputs.length ? this.outputs.get(0) : p ? p.features : seg.frames.subarray(0, FEATURE_SIZE);
          const vel = this.outputs.length >= 2 ? velocity(this.outputs.get(0), this.outputs.get(1)) : null;
          connectedAt = this.outputs.length || p ? tauSimilar(seg, prev, vel, this.invScale, s.velocityWeight, s.segmentTailFrames) : 0;
          this.seg = k;
          this.tau = this.outputs.length || p ? tauConnect(seg, connectedAt) : 0;
        }
      } else {
        this.tau++;
      }
      this.segIdle = idle;
    }
    lap(4);

    // 5. Composition (eq. 1) and inertialization at every switch.
    const seg = this.seg === null ? null : this.segs[this.seg]!;
    const segFrame = seg ? seg.frames.subarray(this.tau * FEATURE_SIZE, (this.tau + 1) * FEATURE_SIZE) : null;
    for (let q = 0; q < PART_COUNT; q++) this.partMask[q] = seg && (idle || this.flagger.state[q]) ? 1 : 0;
    composeEq1(p ? p.features : segFrame!, segFrame, this.partMask, this.target);
    this.switched.fill(0);
    this.timed.fill(0);
    const live = this.liveBlend;
    const edge = live !== null && i > 0 && present !== this.wasPresent;
    this.wasPresent = present;
    for (let j = 0; j < JOINT_COUNT; j++) {
      const kind = this.partMask[JOINT_PART[j]!] ? SEG : INPUT;
      const was = this.kind[j]!;
      const sw = was !== 0 && (was !== kind || (kind === SEG && connectedAt >= 0));
      // A live joint whose input jumped: blend from what was shown to the input's new place.
      const jump = !sw && was === INPUT && kind === INPUT && this.jumped[j] !== 0;
      this.kind[j] = kind;
      if (!sw && !jump) continue;
      this.switched[j] = 1;
      if (live && (edge || jump)) this.timed[j] = live.frames;
      const o = j * 3;
      if (jump) {
        // The input as its own previous frame: the offset is the whole jump, and the shown joint keeps
        // its own velocity into the blend; its pace is the input's speed before the jump (or timed).
        this.sourcePrev[o] = p!.features[o]!;
        this.sourcePrev[o + 1] = p!.features[o + 1]!;
        this.sourcePrev[o + 2] = p!.features[o + 2]!;
        this.envelope[j] = this.inputPeak(j);
        continue;
      }
      let src: ArrayLike<number>;
      let srcOff: number;
      if (kind === SEG) {
        const prevTau = connectedAt >= 0 ? Math.min(connectedAt, this.tau) : Math.max(0, this.tau - 1);
        src = seg!.frames;
        srcOff = prevTau * FEATURE_SIZE + o;
      } else {
        src = this.prevInput ?? p!.features;
        srcOff = o;
      }
      this.sourcePrev[o] = src[srcOff]!;
      this.sourcePrev[o + 1] = src[srcOff + 1]!;
      this.sourcePrev[o + 2] = src[srcOff + 2]!;
      const oldPeak = was === SEG && oldSeg !== null ? this.segmentPeak(oldSeg, j, oldTau - ENVELOPE_FRAMES, oldTau) : this.inputPeak(j);
      const newPeak = kind === SEG ? this.segmentPeak(this.seg!, j, this.tau - 1, this.tau + ENVELOPE_FRAMES) : this.inputPeak(j);
      this.envelope[j] = Math.max(oldPeak, newPeak);
    }
    this.inert.step(this.target, this.switched, this.sourcePrev, this.envelope, this.dt, s.blendHalfLife, this.out, live ? this.timed : null);
    this.outputs.push(this.out);
    const root = this.rootBlend.step(p ? p.root : null, this.dt, s.blendHalfLife);
    this.prevInput = p ? p.features : null;
    lap(5);

    // 6. The frame's outputs.
    const jointFlags = new Uint8Array(JOINT_COUNT);
    const partFlags = new Uint8Array(PART_COUNT);
    if (p) {
      jointFlags.set(this.flagger.jointFlags);
      partFlags.set(this.flagger.state);
    }
    const flaggedJoints: number[] = [];
    for (let j = 0; j < JOINT_COUNT; j++) if (jointFlags[j]) flaggedJoints.push(j);
    const flaggedParts: PartName[] = [];
    for (let q = 0; q < PART_COUNT; q++) if (partFlags[q]) flaggedParts.push(PART_NAMES[q]!);
    const untrackedParts: PartName[] = [];
    if (p?.untracked) for (let q = 0; q < PART_COUNT; q++) if (p.untracked[q]) untrackedParts.push(PART_NAMES[q]!);
    return {
      i,
      present,
      idle,
      scores,
      baselineScores,
      jointFlags,
      partFlags,
      flaggedJoints,
      flaggedParts,
      untrackedParts,
      segment: seg ? { index: seg.index, name: seg.name, tau: this.tau } : null,
      features: Float32Array.from(this.out),
      root,
      blending: this.inert.blending(),
      offsets: this.inert.offsets(new Float32Array(JOINT_COUNT)),
    };
  }

  /**
   * Asks the selector with the recent output poses (or, before any output, the input pose). Probabilities
   * that are not finite numbers throw DecorumError naming frame i: no segment is picked from them.
   */
  private async select(candidates: readonly number[], p: Prepared | null, i: number): Promise<number> {
    if (this.outputs.length === 0 && !p) return candidates[0]!;
    let win: Float32Array;
    if (this.outputs.length) win = this.outputs.window(this.models.selector.window, this.selWindow);
    else {
      win = this.selWindow;
      for (let k = 0; k < this.models.selector.window; k++) win.set(p!.features, k * FEATURE_SIZE);
    }
    const K = this.models.selector.segmentCount;
    let probs: Float32Array;
    try {
      probs = await this.models.selector.probabilities(win);
      checkModelOutput(probs, 1, K, 'selector', 'probabilities', 0, (k) => `segment ${k}`);
    } catch (e) {
      if (e instanceof ModelOutputError) throw new DecorumError(`${e.detail}, so no segment can be picked`, { frame: i, field: e.output });
      throw e;
    }
    return pickSegment(probs, candidates, this.seg, this.settings.reselectMargin);
  }

  private trackInputSpeed(f: Float32Array): void {
    this.inputSpeedHead = (this.inputSpeedHead + 1) % ENVELOPE_FRAMES;
    const o = this.inputSpeedHead * JOINT_COUNT;
    const prev = this.prevInput;
    for (let j = 0; j < JOINT_COUNT; j++) {
      const step = prev ? rotationStep(prev, f, j * 3, j * 3) : 0;
      // A jump is a glitch, not motion: it never widens the speed a later blend may take. Recordings
      // too: a sensor's hand tip that flips and flips back (2.4 rad twice) let a blend into the library
      // turn the tip 1.5 rad in one frame (bench/pipeline.bench.ts).
      const jump = this.liveBlend !== null && step > this.liveBlend.inputJump;
      this.jumped[j] = jump ? 1 : 0;
      this.inputSpeed[o + j] = jump || step > ENVELOPE_MAX_STEP ? 0 : step;
    }
  }

  private inputPeak(j: number): number {
    let m = 0;
    for (let k = 0; k < ENVELOPE_FRAMES; k++) m = Math.max(m, this.inputSpeed[k * JOINT_COUNT + j]!);
    return m;
  }

  /** Peak per-frame rotation of joint j over segment frames [from, to]. */
  private segmentPeak(k: number, j: number, from: number, to: number): number {
    const seg = this.segs[k]!;
    let sp = this.segSpeed.get(k);
    if (!sp) {
      sp = new Float32Array(seg.length * JOINT_COUNT);
      for (let t = 1; t < seg.length; t++) {
        for (let q = 0; q < JOINT_COUNT; q++) sp[t * JOINT_COUNT + q] = rotationStep(seg.frames, seg.frames, (t - 1) * FEATURE_SIZE + q * 3, t * FEATURE_SIZE + q * 3);
      }
      this.segSpeed.set(k, sp);
    }
    let m = 0;
    for (let t = Math.max(1, from); t <= Math.min(seg.length - 1, to); t++) {
      const v = sp[t * JOINT_COUNT + j]!;
      // A segment's own discontinuity (a flipped tip in its source) is no speed for a blend either.
      if (v <= ENVELOPE_MAX_STEP) m = Math.max(m, v);
    }
    return m;
  }
}

/** Angle (rad) between two rotation vectors stored at a[oa..] and b[ob..]. */
function rotationStep(a: ArrayLike<number>, b: ArrayLike<number>, oa: number, ob: number): number {
  return angleBetween(fromRotationVector([a[oa]!, a[oa + 1]!, a[oa + 2]!]), fromRotationVector([b[ob]!, b[ob + 1]!, b[ob + 2]!]));
}

function velocity(now: ArrayLike<number>, before: ArrayLike<number>): Float64Array {
  const v = new Float64Array(FEATURE_SIZE);
  for (let c = 0; c < FEATURE_SIZE; c++) v[c] = now[c]! - before[c]!;
  return v;
}

/** Creates a live pipeline: one frame in, one FrameOutput out, in order. */
export function createPipeline(models: Models, settings: PipelineSettings, options: PipelineOptions = {}): Pipeline {
  const core = new PipelineCore(models, settings, options.fps ?? 30);
  const clock = options.clock ?? null;
  core.clock = clock;
  if (options.initialRoot) core.rootBlend.initial = options.initialRoot;
  core.liveBlend = checkLiveBlend(options.liveBlend);
  const W = models.reliability.window;
  const inputs = new PoseHistory(W);
  const masks = new PoseHistory(W, JOINT_COUNT);
  const window = new Float32Array(2 * W * FEATURE_SIZE);
  const windowMask = new Uint8Array(2 * W * JOINT_COUNT);
  const flags = new Uint8Array(JOINT_COUNT);
  const hold = scoreHoldFor(models, options.lookahead);
  const evidence = evidenceFor(models);
  let queue: Promise<unknown> = Promise.resolve();
  /** Frames taken in since the reset: this frame's index (core.frame lags it by the lookahead). */
  let taken = 0;
  const run = async (input: PipelineInput): Promise<FrameOutput | null> => {
    // A malformed frame, or one whose scores are not finite numbers, throws here, before any state
    // changes (the window is scored before the frame joins the history), so the pipeline carries on
    // after it as if it had not come.
    const frame = taken;
    const t0 = clock ? clock() : 0;
    const p = prepare(input, frame, core.settings);
    const t1 = clock ? clock() : 0;
    let proposed: Float32Array | null = null;
    if (p) {
      inputs.windowWith(W, p.features, window.subarray(0, W * FEATURE_SIZE));
      masks.windowWith(W, measuredFlags(p, flags), windowMask.subarray(0, W * JOINT_COUNT));
      proposed = await scoreWindows(models, window, windowMask, 1, () => frame);
      inputs.push(p.features);
      masks.push(flags);
      useMeasured(evidence, p, proposed);
    } else {
      inputs.clear();
      masks.clear();
      evidence.reset();
    }
    taken++;
    const ready = hold.push(p, proposed);
    if (clock) {
      const t2 = clock();
      const out = ready ? await core.step(ready.item, ready.scores) : null;
      core.stageMs[0] = t1 - t0;
      core.stageMs[1] = t2 - t1;
      return out;
    }
    return ready ? core.step(ready.item, ready.scores) : null;
  };
  const flush = async (): Promise<FrameOutput[]> => {
    const out: FrameOutput[] = [];
    for (const f of hold.flush()) out.push(await core.step(f.item, f.scores));
    inputs.clear();
    masks.clear();
    hold.reset();
    evidence.reset();
    return out;
  };
  // Calls are chained so overlapping step() and flush() calls still see frames in order.
  const chain = <R>(f: () => Promise<R>): Promise<R> => {
    const r = queue.then(f);
    queue = r.catch(() => undefined);
    return r;
  };
  return {
    step: (input) => chain(() => run(input)),
    flush: () => chain(flush),
    delay: hold.ahead,
    get taken() {
      return taken;
    },
    reset() {
      taken = 0;
      inputs.clear();
      masks.clear();
      hold.reset();
      evidence.reset();
      core.reset();
    },
    setSettings(s) {
      core.setSettings(s);
    },
    get settings() {
      return core.settings;
    },
    get stageMs() {
      return clock ? core.stageMs : null;
    },
  };
}

/** The measured-evidence mask of the model card (its contact channels and score windows). */
function evidenceFor(models: Models): MeasuredEvidence {
  const rel = (models.card.reliability ?? {}) as { scoreFrames?: unknown; proximityFrames?: unknown };
  const frames = (v: unknown, d: number): number => (typeof v === 'number' && Number.isInteger(v) && v >= 1 ? v : d);
  const e = new MeasuredEvidence(contactHintsOf(models.card), frames(rel.scoreFrames, 10), frames(rel.proximityFrames, 5));
  e.reset();
  return e;
}

/** The frame's measured flags (1: measured; all 1 without confidences) into out (25). */
function measuredFlags(p: Prepared, out: Uint8Array): Uint8Array {
  for (let j = 0; j < JOINT_COUNT; j++) out[j] = !p.confidence || isMeasured(p.confidence[j]!) ? 1 : 0;
  return out;
}

/** Masks a tracked frame's raw scores (in place) to what measured joints support, and marks its parts. */
function useMeasured(evidence: MeasuredEvidence, p: Prepared, scores: Float32Array): void {
  evidence.push(p.confidence);
  evidence.mask(scores);
  p.untracked = evidence.untracked.slice();
}

/** The score hold of the model card, looking `lookahead` frames ahead (default: as calibrated). */
function scoreHoldFor(models: Models, lookahead: number | undefined): ScoreHold<Prepared> {
  const calibrated = models.thresholds.lookaheadFrames ?? 0;
  const ahead = lookahead ?? calibrated;
  if (!Number.isInteger(ahead) || ahead < 0 || ahead > calibrated) {
    throw new DecorumError(`must be a whole number of frames from 0 to ${calibrated} (the model's calibrated lookahead)`, { field: 'lookahead' });
  }
  return new ScoreHold<Prepared>(models.thresholds.holdFrames ?? 1, ahead);
}

/**
 * Runs the autoencoder on the `count` windows at the start of `buf`. onnxruntime's kernels round a batch
 * of one window differently (by an ulp, now and then) from a batch of two or more, which agree with each
 * other exactly; so a lone window runs as a pair with itself, and live frames, recordings and every batch
 * size give the same bits. buf must have room for two windows.
 *
 * Every score must be a finite number, whatever model gave it: a NaN or infinite score (or the wrong
 * number of them) throws DecorumError naming the frame of its window (`frameOf(window)`), never a score.
 */
async function scoreWindows(
  models: Models,
  buf: Float32Array,
  mask: Uint8Array,
  count: number,
  frameOf: (window: number) => number,
): Promise<Float32Array> {
  const per = models.reliability.window * FEATURE_SIZE;
  const perMask = models.reliability.window * JOINT_COUNT;
  try {
    let scores: Float32Array;
    if (count === 1) {
      buf.copyWithin(per, 0, per);
      mask.copyWithin(perMask, 0, perMask);
      const pair = await models.reliability.score(buf.subarray(0, 2 * per), 2, mask.subarray(0, 2 * perMask));
      checkModelOutput(pair, 2, JOINT_COUNT, 'reliability', 'scores', 0, (j) => `joint ${JOINT_NAMES[j]}`);
      scores = pair.subarray(0, JOINT_COUNT);
    } else {
      scores = await models.reliability.score(buf.subarray(0, count * per), count, mask.subarray(0, count * perMask));
      checkModelOutput(scores, count, JOINT_COUNT, 'reliability', 'scores', 0, (j) => `joint ${JOINT_NAMES[j]}`);
    }
    return scores;
  } catch (e) {
    if (!(e instanceof ModelOutputError)) throw e;
    throw new DecorumError(`${e.detail}, so the frame cannot be scored`, { frame: frameOf(Math.min(e.window, count - 1)), field: e.output });
  }
}

export interface ScoreSummary {
  frames: number;
  /** Frames with a tracked body. */
  present: number;
  idle: number;
  /** Frames where any part was flagged. */
  flagged: number;
  /** Frames each part was flagged. */
  parts: Record<PartName, number>;
  /** Frames where a part was held by each method. */
  byMethod: { proposed: number; baseline: number };
  /** Times a replacement began (some part went from live to flagged while none was). */
  replacements: number;
  /** Frames each segment was shown, by name. */
  segments: Record<string, number>;
  method: PipelineSettings['method'];
  /** The corrected motion judged (src/eval/output-quality); `decorum score` adds it, scoreRecording does not. */
  output?: OutputSummary;
}

export interface ScoreOptions {
  /** Autoencoder windows per batch (throughput only; the outputs do not depend on it). */
  batch?: number;
  /** Root shown before the first tracked frame (default: that frame's root, so the avatar waits there). */
  initialRoot?: RootTransform;
  /** As PipelineOptions.liveBlend (default off); the same value gives createPipeline's outputs. */
  liveBlend?: LiveBlend;
  /** As PipelineOptions.lookahead (default: the model card's). */
  lookahead?: number;
}

function checkLiveBlend(b: LiveBlend | undefined): LiveBlend | null {
  if (b === undefined) return null;
  if (!(b.inputJump > 0)) throw new DecorumError('must be a positive number of radians per frame', { field: 'liveBlend.inputJump' });
  if (!(b.frames >= 1)) throw new DecorumError('must be at least 1', { field: 'liveBlend.frames' });
  return { inputJump: b.inputJump, frames: b.frames };
}

/**
 * A whole recording through the pipeline. The autoencoder's windows are batched (they depend on the
 * input alone); everything else runs frame by frame exactly as createPipeline's step and then its flush,
 * so the outputs are the same (bit for bit, given the same initialRoot: here the first tracked frame's by
 * default). With onFrame the frames stream out and are not kept; without it they come back in `frames`.
 */
export async function scoreRecording(
  recording: { fps: number; frameCount: number; positions: Float32Array; confidence: Float32Array; present: Uint8Array },
  models: Models,
  settings: PipelineSettings,
  onFrame?: (f: FrameOutput) => void | Promise<void>,
  options: ScoreOptions = {},
): Promise<{ frames: FrameOutput[]; summary: ScoreSummary }> {
  const core = new PipelineCore(models, settings, recording.fps);
  core.rootBlend.initial = options.initialRoot ?? firstTrackedRoot(recording);
  core.liveBlend = checkLiveBlend(options.liveBlend);
  const W = models.reliability.window;
  const B = Math.max(1, Math.floor(options.batch ?? 256));
  const inputs = new PoseHistory(W);
  const masks = new PoseHistory(W, JOINT_COUNT);
  const windows = new Float32Array(Math.max(2, B) * W * FEATURE_SIZE);
  const windowMasks = new Uint8Array(Math.max(2, B) * W * JOINT_COUNT);
  const flags = new Uint8Array(JOINT_COUNT);
  const hold = scoreHoldFor(models, options.lookahead);
  const evidence = evidenceFor(models);
  const frames: FrameOutput[] = [];
  const summary = emptySummary(core.settings.method);
  const n = recording.frameCount;
  let live = true;
  const emit = async (f: HeldFrame<Prepared>): Promise<void> => {
    const out = await core.step(f.item, f.scores);
    const any = out.flaggedParts.length > 0;
    if (any && live) summary.replacements++;
    live = !any;
    addToSummary(summary, out);
    if (onFrame) await onFrame(out);
    else frames.push(out);
  };
  // A frame whose scores are not finite numbers fails the whole recording (DecorumError naming the frame),
  // as a malformed frame does: a recording is scored for its summary, its flags and its output motion,
  // and none has a per-frame recovery that would not hide it (left out, the frames after it would shift
  // and their windows would join motion across it; scored 0 or untracked, it would count as appropriate
  // or as nobody there). The live pipeline (createPipeline) refuses the frame and goes on instead.
  const windowFrames = new Int32Array(B);
  for (let start = 0; start < n; start += B) {
    const end = Math.min(n, start + B);
    const prepared: (Prepared | null)[] = [];
    let count = 0;
    for (let f = start; f < end; f++) {
      const p = recording.present[f]
        ? prepare({
          positions: recording.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE),
          confidence: recording.confidence.subarray(f * JOINT_COUNT, (f + 1) * JOINT_COUNT),
        }, f, core.settings)
        : null;
      prepared.push(p);
      if (p) {
        inputs.push(p.features);
        inputs.window(W, windows.subarray(count * W * FEATURE_SIZE, (count + 1) * W * FEATURE_SIZE));
        masks.push(measuredFlags(p, flags));
        masks.window(W, windowMasks.subarray(count * W * JOINT_COUNT, (count + 1) * W * JOINT_COUNT));
        windowFrames[count++] = f;
      } else {
        inputs.clear();
        masks.clear();
      }
    }
    const scores = count ? await scoreWindows(models, windows, windowMasks, count, (k) => windowFrames[k]!) : new Float32Array(0);
    let k = 0;
    for (const p of prepared) {
      // In frame order, as the live path does: the evidence runs over consecutive tracked frames.
      const own = p ? scores.subarray(k * JOINT_COUNT, ++k * JOINT_COUNT) : null;
      if (p) useMeasured(evidence, p, own!);
      else evidence.reset();
      const ready = hold.push(p, own);
      if (ready) await emit(ready);
    }
  }
  for (const f of hold.flush()) await emit(f);
  return { frames, summary };
}

/** Root of the first frame with a body (the origin when there is none). */
export function firstTrackedRoot(rec: { frameCount: number; positions: Float32Array; present: Uint8Array }): RootTransform {
  for (let f = 0; f < rec.frameCount; f++) {
    if (!rec.present[f]) continue;
    const p = rec.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE);
    return { position: [p[0]!, p[1]!, p[2]!], heading: headingOf(bodyFrame(p)) };
  }
  return { position: [0, 0, 0], heading: 0 };
}

function emptySummary(method: PipelineSettings['method']): ScoreSummary {
  return {
    frames: 0, present: 0, idle: 0, flagged: 0,
    parts: Object.fromEntries(PART_NAMES.map((p) => [p, 0])) as Record<PartName, number>,
    byMethod: { proposed: 0, baseline: 0 }, replacements: 0, segments: {}, method,
  };
}

function addToSummary(s: ScoreSummary, f: FrameOutput): void {
  s.frames++;
  if (f.present) s.present++;
  if (f.idle) s.idle++;
  if (f.flaggedParts.length) s.flagged++;
  let bits = 0;
  for (let q = 0; q < PART_COUNT; q++) {
    if (f.partFlags[q]) s.parts[PART_NAMES[q]!]++;
    bits |= f.partFlags[q]!;
  }
  if (bits & FLAG_PROPOSED) s.byMethod.proposed++;
  if (bits & FLAG_BASELINE) s.byMethod.baseline++;
  if (f.segment) s.segments[f.segment.name] = (s.segments[f.segment.name] ?? 0) + 1;
}

/** JSON form of one frame for the CLI: names instead of indices, scores rounded to 1e-5. */
export function frameToJson(f: FrameOutput): Record<string, unknown> {
  const round = (a: ArrayLike<number>, k = 1e5): number[] => Array.from(a, (v) => Math.round(v * k) / k);
  return {
    i: f.i,
    present: f.present,
    idle: f.idle,
    scores: f.present ? round(f.scores) : null,
    baselineScores: f.present ? round(f.baselineScores) : null,
    flaggedJoints: f.flaggedJoints.map((j) => JOINT_NAMES[j]),
    flaggedParts: f.flaggedParts,
    flaggedBy: PART_NAMES.flatMap((_, q) => (f.partFlags[q] ? [methodsOf(f.partFlags[q]!)] : [])),
    segment: f.segment,
    root: { position: round(f.root.position, 1e6), heading: Math.round(f.root.heading * 1e6) / 1e6 },
    features: round(f.features, 1e6),
  };
}

export { FLAG_BASELINE, FLAG_PROPOSED };
