import {
  DecorumError,
  FEATURE_SIZE,
  JOINT_COUNT,
  PART_COUNT,
  PART_NAMES,
  type PartName,
  type RootTransform,
} from '../core/index.js';
import { checkModelOutput, ModelOutputError, type Models, type MotionSegment } from '../models/index.js';
import { AddressingGate } from './addressing.js';
import { BaselineScorer } from './baseline.js';
import { BLEND_MIN_SPEED, Inertializer, LimbRoots, RootBlender, composeEq1 } from './compose.js';
import { inverseScale, tauConnect, tauSimilar } from './connection.js';
import { FLAG_GUESS, PartFlagger } from './flags.js';
import { FootLock } from './foot-lock.js';
import { FOOT_LEGS } from './leg-ik.js';
import { LegsApart } from './legs-apart.js';
import { ArmsClear, CLEAR_ARMS } from './arms-clear.js';
import { GuessHold } from './guess-hold.js';
import { CrossingLatch } from './crossing-latch.js';
import { GuessedLegsGuard } from './legs-guard.js';
import type { HeldFrame } from './score-hold.js';
import { ratiosOf, ShownGuard } from './shown-guard.js';
import { PoseHistory } from './history.js';
import type { PreparedFrame } from './input-check.js';
import { JointSources } from './joint-sources.js';
import type { LiveBlend } from './live-blend.js';
import type { FrameOutput, Stage } from './pipeline-types.js';
import { STAGES } from './pipeline-types.js';
import { allCandidates, idleCandidates, pickSegment } from './selection.js';
import type { SelectReason } from './selection.js';
import type { PipelineSettings } from './settings.js';
import { effectiveThresholds, validateSettings } from './settings.js';

/**
 * A replaced leg's foot locks once its blend into the segment has less than this left (rad, at any of
 * its joints): the foot then stands about where the segment's does, not where the operator's crossed
 * foot was.
 */
const LOCK_AFTER_BLEND = 0.1;
const LEFT_LEG = PART_NAMES.indexOf('left_leg');
const RIGHT_LEG = PART_NAMES.indexOf('right_leg');

/** Milliseconds per stage (STAGES order) of the last step, when a clock is given (benchmarks). */
export class StageTimer {
  readonly ms = new Float64Array(STAGES.length);
  private last = 0;

  constructor(private readonly clock: () => number) {}

  start(): void {
    this.last = this.clock();
  }

  /** A stage timed elsewhere (the live step times its input checking and scoring itself). */
  record(stage: Stage, ms: number): void {
    this.ms[STAGES.indexOf(stage)] = ms;
  }

  /** The time since the last lap (or start) goes to `stage`. */
  lap(stage: Stage): void {
    const t = this.clock();
    this.record(stage, t - this.last);
    this.last = t;
  }
}

/**
 * Everything after the autoencoder, frame by frame: baseline scores, flags, selection, connection,
 * composition. The autoencoder's scores come in from outside, so a whole recording can batch them
 * (batch-scoring.ts) and a live display can score each frame as it comes (live-pipeline.ts).
 */
export class FrameStep {
  settings!: PipelineSettings;
  private proposedThresholds!: Float64Array;
  private usesProposed = true;
  private usesBaseline = false;
  private readonly dt: number;
  /** The library by selector index. */
  private readonly segments: MotionSegment[];
  private readonly inverseChannelScale: Float64Array;
  private readonly idleSegments: number[];
  private readonly allSegments: number[];
  private readonly addressing: AddressingGate;
  private readonly baseline: BaselineScorer;
  private readonly flagger = new PartFlagger();
  private readonly sources: JointSources;
  private readonly inertializer = new Inertializer();
  /** A replaced limb's pelvis or clavicle bone stays the operator's (compose.ts says why). */
  private readonly limbRoots = new LimbRoots();
  readonly rootBlend = new RootBlender();
  /** A replaced leg's foot stays where it stands while the operator's does (foot-lock.ts says why). */
  private readonly footLock = new FootLock();
  /** Blending legs never shown crossing (legs-apart.ts says why); which legs blend, and whether it moved one. */
  private readonly legsApart = new LegsApart();
  private readonly legBlending = [false, false];
  private legsMoved = false;
  private readonly armsClear = new ArmsClear();
  private readonly armBlending = [false, false];
  private armsMoved = false;
  private readonly legActive = [false, false];
  /** Per part, the methods holding it replaced: the flagger's state, a leg kept with the other (keepLegsTogether). */
  private readonly partState = new Uint8Array(PART_COUNT);
  /** Scratch: the inertializer's offsets, read to tell which legs and arms blend. */
  private readonly blendOffsets = new Float32Array(JOINT_COUNT);
  /** A guessed joint keeps what was shown at a step-in or where it would bring the legs together (guess-hold.ts). */
  private readonly guessHold = new GuessHold();
  /** Both legs replaced while a guess would bring them together and what is shown is nearly crossed. */
  private readonly legsGuard = new GuessedLegsGuard();
  private readonly crossingLatch = new CrossingLatch();
  /** A part replaced while the sensor's guess, as shown, is what the customer should not see. */
  private readonly shownGuard = new ShownGuard();
  private readonly shownRatio = new Float64Array(JOINT_COUNT);
  /** A guard replaced a part this frame that was not replaced before: a segment is picked. */
  private guardEntered = false;
  /** This frame's input as shown (GuessHold; null: nobody tracked). */
  private shownInput: Float32Array | null = null;
  /** The recent output poses: what the selector and each new connection start from. */
  private readonly outputs: PoseHistory;
  private readonly selectorWindow: Float32Array;
  /** Live blending (null: off). */
  liveBlend: LiveBlend | null = null;
  /** Stage timing (benchmarks only). */
  timer: StageTimer | null = null;
  // Per-frame state.
  /** Index of the next frame to step. */
  frame = 0;
  /** The segment shown (selector index; null: none) and its frame. */
  private segment: number | null = null;
  private tau = 0;
  /** The segment shown is the idle motion (nobody tracked or every part replaced). */
  private segmentIsIdle = false;
  private wasPresent = false;
  // Scratch.
  private readonly target = new Float64Array(FEATURE_SIZE);
  private readonly out = new Float64Array(FEATURE_SIZE);
  private readonly partMask = new Uint8Array(PART_COUNT);
  private readonly baselineScratch = new Float64Array(JOINT_COUNT);
  private readonly proposedRatio = new Float64Array(JOINT_COUNT);
  private readonly baselineRatio = new Float64Array(JOINT_COUNT);

  constructor(
    readonly models: Models,
    settings: PipelineSettings,
    fps: number,
  ) {
    this.dt = 1 / fps;
    this.baseline = new BaselineScorer(fps);
    const lib = models.library;
    const K = models.selector.segmentCount;
    this.segments = new Array<MotionSegment>(K);
    for (const s of lib.segments) {
      if (!Number.isInteger(s.index) || s.index < 0 || s.index >= K || this.segments[s.index]) {
        throw new DecorumError(`segment index ${s.index} is not unique in [0, ${K})`, {
          field: `library.segments[${s.name}]`,
        });
      }
      if (s.frames.length !== s.length * FEATURE_SIZE) {
        throw new DecorumError(`has ${s.frames.length} values for ${s.length} frames`, {
          field: `library.segments[${s.name}].frames`,
        });
      }
      this.segments[s.index] = s;
    }
    const present = lib.segments.filter((s) => s.length > 0);
    if (!present.length) throw new DecorumError('the segment library is empty', { field: 'library.segments' });
    this.inverseChannelScale = inverseScale(lib.channelScale);
    this.idleSegments = idleCandidates(present).sort((a, b) => a - b);
    this.allSegments = allCandidates(present).sort((a, b) => a - b);
    this.addressing = new AddressingGate(present);
    this.sources = new JointSources(this.segments);
    this.outputs = new PoseHistory(Math.max(2, models.selector.window));
    this.selectorWindow = new Float32Array(models.selector.window * FEATURE_SIZE);
    this.setSettings(settings);
  }

  setSettings(s: PipelineSettings): void {
    this.settings = validateSettings(s);
    this.proposedThresholds = effectiveThresholds(this.settings, this.models.thresholds.joint);
    this.usesProposed = this.settings.method !== 'baseline';
    this.usesBaseline = this.settings.method !== 'proposed';
  }

  reset(): void {
    this.frame = 0;
    this.segment = null;
    this.segmentIsIdle = false;
    this.tau = 0;
    this.sources.reset();
    this.wasPresent = false;
    this.baseline.reset();
    this.flagger.reset();
    this.legsGuard.reset();
    this.crossingLatch.reset();
    this.guardEntered = false;
    this.inertializer.reset();
    this.limbRoots.reset();
    this.rootBlend.reset();
    this.footLock.reset();
    this.legsApart.reset();
    this.legsMoved = false;
    this.armsClear.reset();
    this.armsMoved = false;
    this.guessHold.reset();
    this.shownInput = null;
    this.partState.fill(0);
    this.outputs.clear();
  }

  /** A frame as the score hold gives it (scoreHoldFor: the masked scores, then the raw ones). */
  stepHeld(f: HeldFrame<PreparedFrame>): Promise<FrameOutput> {
    const held = f.scores;
    return this.step(f.item, held ? held.subarray(0, JOINT_COUNT) : null, held ? held.subarray(JOINT_COUNT) : null);
  }

  /**
   * One frame, with its held autoencoder scores (ScoreHold), or nulls when nobody is tracked. `shown`: the
   * held scores before the evidence mask (the pose as shown, ShownGuard); null: none, no guard.
   */
  async step(
    p: PreparedFrame | null,
    proposed: ArrayLike<number> | null,
    shown: ArrayLike<number> | null = null,
  ): Promise<FrameOutput> {
    const i = this.frame++;
    this.timer?.start();
    const { scores, baselineScores } = this.reliability(p, proposed);
    this.timer?.lap('baseline');
    this.updateFlags(p, scores, baselineScores, shown);
    this.timer?.lap('flags');
    const idle = p === null || this.flagger.allFlagged();
    const was = { segment: this.segment, tau: this.tau };
    const connectedAt = await this.selectAndConnect(p, i, idle);
    this.timer?.lap('selection');
    const root = this.compose(p, i, idle, connectedAt, was);
    this.timer?.lap('compose');
    return this.output(i, p, idle, scores, baselineScores, root);
  }

  /** 1. The proposed scores as given, and the baseline's rules on the frame; zeros without a body. */
  private reliability(
    p: PreparedFrame | null,
    proposed: ArrayLike<number> | null,
  ): { scores: Float32Array; baselineScores: Float32Array } {
    const scores = new Float32Array(JOINT_COUNT);
    const baselineScores = new Float32Array(JOINT_COUNT);
    if (p) {
      if (proposed) scores.set(proposed);
      this.baseline.score(p.positions, p.confidence, this.baselineScratch);
      baselineScores.set(this.baselineScratch);
    } else {
      this.baseline.resetMotion();
    }
    return { scores, baselineScores };
  }

  /** 2. Part flags from each method's score over its threshold (hysteresis and dwell in PartFlagger). */
  private updateFlags(
    p: PreparedFrame | null,
    scores: Float32Array,
    baselineScores: Float32Array,
    shownScores: ArrayLike<number> | null,
  ): void {
    if (!p) {
      this.flagger.reset();
      this.legsGuard.reset();
      this.crossingLatch.reset();
      this.shownGuard.reset();
      this.guardEntered = false;
      this.partState.fill(0);
      this.sources.forgetInput();
      this.guessHold.reset();
      this.shownInput = null;
      return;
    }
    const s = this.settings;
    ratiosOf(scores, this.proposedThresholds, this.proposedRatio);
    for (let j = 0; j < JOINT_COUNT; j++) this.baselineRatio[j] = baselineScores[j]! / s.baselineThreshold;
    this.flagger.update(
      this.usesProposed ? this.proposedRatio : null,
      this.usesBaseline ? this.baselineRatio : null,
      s,
    );
    this.keepLegsTogether();
    this.crossingLatch.apply(this.partState, p.features);
    const shown = this.outputs.length ? this.outputs.get(0) : null;
    this.shownInput = this.guessHold.apply(p, shown);
    this.guardLegs(shown);
    this.guardShown(p, shownScores);
    this.sources.trackInput(this.shownInput, this.liveBlend, this.guessHold.released);
  }

  /**
   * 3. Selection and 4. connection (eq. 2): keeps playing the segment, or picks one and connects at its
   * most similar frame. Returns that frame (tau_similar) when a new connection was made, else -1.
   */
  private async selectAndConnect(p: PreparedFrame | null, i: number, idle: boolean): Promise<number> {
    if (!idle && !this.partState.some((b) => b !== 0)) {
      this.segment = null;
      return -1;
    }
    let connectedAt = -1;
    let reason: SelectReason | null = null;
    if (this.segment === null || idle !== this.segmentIsIdle) reason = idle ? 'idle' : 'flagged';
    else if (!idle && (this.guardEntered || this.flagger.entered.some((e) => e !== 0))) reason = 'flagged';
    else if (this.tau + 1 >= this.segments[this.segment]!.length) reason = 'ended';
    else if (!idle && this.addressing.addsAt(this.segment, this.tau + 1, this.partState, p!.features))
      reason = 'gesture';
    if (reason) {
      // A part replaced on its own never plays a wave, point, bow or guide the operator is not making:
      // not at the pick, nor at any frame it plays (the operator stops bowing, the stored arm bows on).
      const gate = this.addressing;
      const candidates = idle
        ? this.idleSegments
        : reason === 'gesture'
          ? gate.quiet(this.allSegments, this.partState)
          : gate.allowed(this.allSegments, this.partState, p!.features);
      const k = await this.select(candidates, p, i);
      if (k === this.segment && this.tau + 1 < this.segments[k]!.length) {
        this.tau++;
      } else {
        connectedAt = this.connect(k, p);
        // The gate's pick reads the operator against any frame of the segment; where it connects, it
        // must hold there too, or the segment adds the gesture from its first frame.
        if (!idle && gate.addsAt(k, this.tau, this.partState, p!.features)) {
          connectedAt = this.connect(await this.select(gate.quiet(this.allSegments, this.partState), p, i), p);
        }
      }
    } else {
      this.tau++;
    }
    this.segmentIsIdle = idle;
    return connectedAt;
  }

  /** Connects segment k at its frame most similar to the last output (eq. 2); returns tau_similar. */
  private connect(k: number, p: PreparedFrame | null): number {
    const s = this.settings;
    const seg = this.segments[k]!;
    const prev = this.outputs.length ? this.outputs.get(0) : p ? p.features : seg.frames.subarray(0, FEATURE_SIZE);
    const vel = this.outputs.length >= 2 ? velocity(this.outputs.get(0), this.outputs.get(1)) : null;
    const connectedAt =
      this.outputs.length || p
        ? tauSimilar(seg, prev, vel, this.inverseChannelScale, s.velocityWeight, s.segmentTailFrames)
        : 0;
    this.segment = k;
    this.tau = this.outputs.length || p ? tauConnect(seg, connectedAt) : 0;
    return connectedAt;
  }

  /**
   * Asks the selector with the recent output poses (or, before any output, the input pose). Probabilities
   * that are not finite numbers throw DecorumError naming frame i: no segment is picked from them.
   */
  private async select(candidates: readonly number[], p: PreparedFrame | null, i: number): Promise<number> {
    if (this.outputs.length === 0 && !p) return candidates[0]!;
    let win: Float32Array;
    if (this.outputs.length) win = this.outputs.window(this.models.selector.window, this.selectorWindow);
    else {
      win = this.selectorWindow;
      for (let k = 0; k < this.models.selector.window; k++) win.set(p!.features, k * FEATURE_SIZE);
    }
    const K = this.models.selector.segmentCount;
    let probs: Float32Array;
    try {
      probs = await this.models.selector.probabilities(win);
      checkModelOutput(probs, 1, K, 'selector', 'probabilities', 0, (k) => `segment ${k}`);
    } catch (e) {
      if (e instanceof ModelOutputError)
        throw new DecorumError(`${e.detail}, so no segment can be picked`, { frame: i, field: e.output });
      throw e;
    }
    return pickSegment(probs, candidates, this.segment, this.settings.reselectMargin);
  }

  /**
   * The legs are replaced together: while either is, both are, the other held by its methods (its own
   * scores flag nothing). A stored leg beside the operator's own is a pose neither made. Leaving: it can
   * cross them (validation cross-legs: the right leg went back to the operator while the left stayed
   * replaced, and the avatar's shins crossed, the legs contact's c -0.25 -> +0.22, where the operator had
   * just uncrossed). Entering: a leg flagged alone and played beside the operator's other read as
   * inappropriate to our own detector on the output (the training split's real views, a leg flagged as
   * tracking begins: flagged output 1,259 -> 1,051 with both legs replaced; validation and the development
   * sets unchanged).
   */
  private keepLegsTogether(): void {
    const st = this.partState;
    st.set(this.flagger.state);
    if (st[LEFT_LEG] && !st[RIGHT_LEG]) st[RIGHT_LEG] = st[LEFT_LEG]!;
    else if (st[RIGHT_LEG] && !st[LEFT_LEG]) st[LEFT_LEG] = st[RIGHT_LEG]!;
  }

  /**
   * Both legs replaced for the sensor's guess (legs-guard.ts): while GuessHold keeps the legs because a
   * guessed leg would bring them together, and what is shown is already at a crossing's edge.
   */
  private guardLegs(shown: ArrayLike<number> | null): void {
    const g = this.legsGuard;
    const before = this.partState[LEFT_LEG] !== 0 || this.partState[RIGHT_LEG] !== 0;
    if (!g.update(this.guessHold.legsTogether, shown)) {
      this.guardEntered = false;
      return;
    }
    this.guardEntered = g.entered && !before;
    this.partState[LEFT_LEG]! |= FLAG_GUESS;
    this.partState[RIGHT_LEG]! |= FLAG_GUESS;
  }

  /**
   * Parts replaced for the sensor's guess as shown (shown-guard.ts), with the proposed method in use: the
   * judge of the output is its autoencoder. A part the detector or the legs guard already replaces is left.
   */
  private guardShown(p: PreparedFrame, shownScores: ArrayLike<number> | null): void {
    const g = this.shownGuard;
    if (!shownScores || !this.usesProposed) {
      g.reset();
      return;
    }
    g.update(ratiosOf(shownScores, this.proposedThresholds, this.shownRatio), this.partState, p.guessed, this.settings);
    for (let q = 0; q < PART_COUNT; q++) {
      if (!g.guarding[q]) continue;
      if (g.entered[q]) this.guardEntered = true;
      this.partState[q]! |= FLAG_GUESS;
    }
  }

  /** 5. Composition (eq. 1), inertialization at every switch of a joint's source, planted feet; returns the root. */
  private compose(
    p: PreparedFrame | null,
    i: number,
    idle: boolean,
    connectedAt: number,
    was: { segment: number | null; tau: number },
  ): RootTransform {
    const present = p !== null;
    const seg = this.segment === null ? null : this.segments[this.segment]!;
    const segFrame = seg ? seg.frames.subarray(this.tau * FEATURE_SIZE, (this.tau + 1) * FEATURE_SIZE) : null;
    for (let q = 0; q < PART_COUNT; q++) this.partMask[q] = seg && (idle || this.partState[q]) ? 1 : 0;
    const input = this.shownInput; // null without a body (updateFlags)
    composeEq1(input ?? segFrame!, segFrame, this.partMask, this.target);
    this.limbRoots.apply(this.target, input, segFrame, this.partMask);
    const live = this.liveBlend;
    const edge = live !== null && i > 0 && present !== this.wasPresent;
    const back = present && !this.wasPresent && i > 0;
    this.wasPresent = present;
    const src = this.sources;
    const released = this.guessHold.released; // all 0 without a body (reset)
    src.switchSources(this.partMask, this.segment, this.tau, connectedAt, was, input, live, edge, released, back);
    this.limbRoots.applyToPrevious(src.sourcePrevious, src.switched, (j) => src.operatorPace(j));
    this.decideFootLocks(p, idle);
    this.inertializer.step(
      this.target,
      src.switched,
      src.sourcePrevious,
      src.envelope,
      this.dt,
      this.settings.blendHalfLife,
      this.out,
      live ? src.timed : null,
    );
    const root = this.rootBlend.step(p ? p.root : null, this.dt, this.settings.blendHalfLife);
    // The IK turns a joint no faster than the operator's own pace beyond the pose's own step.
    this.footLock.apply(this.out, root, (j) => Math.max(BLEND_MIN_SPEED, src.correctionPace(j)), src.switched);
    // Blending legs that would cross are moved apart (legs-apart.ts); a held foot stays where it is.
    const off = this.inertializer.offsets(this.blendOffsets);
    for (let k = 0; k < FOOT_LEGS.length; k++) {
      const { hip, knee, ankle, foot } = FOOT_LEGS[k]!;
      this.legBlending[k] = off[hip]! + off[knee]! + off[ankle]! + off[foot]! > 0;
    }
    this.legsMoved = this.legsApart.apply(
      this.out,
      this.target,
      root,
      this.footLock.decodeLengths,
      this.legBlending,
      this.footLock.locked,
      (j) => Math.max(BLEND_MIN_SPEED, src.ownPace(j)),
      src.switched,
    );
    if (this.legsMoved) this.footLock.shownAs(this.out);
    // Blending arms are kept out of the head and torso (arms-clear.ts).
    for (let k = 0; k < CLEAR_ARMS.length; k++) {
      const { shoulder, carried } = CLEAR_ARMS[k]!;
      this.armBlending[k] = off[shoulder]! + carried.reduce((a, j) => a + off[j]!, 0) > 0;
    }
    this.armsMoved = this.armsClear.apply(
      this.out,
      root,
      this.footLock.decodeLengths,
      this.armBlending,
      (j) => Math.max(BLEND_MIN_SPEED, src.ownPace(j)),
      src.switched,
    );
    if (this.footLock.correcting() || this.legsMoved || this.armsMoved) this.inertializer.showCorrected(this.out);
    this.outputs.push(this.out);
    src.endFrame(input);
    return root;
  }

  /**
   * Which replaced legs hold their foot this frame (FootLock), before the inertializer steps: a lock that
   * ends hands its correction to the blend. A leg locks once it shows the segment's leg for a flag, its
   * blend in nearly done (a lock begun at the switch held the operator's crossed foot where it was), and
   * stays locked through its blend back. Not in the idle motion or the blend out of it (someone stepping
   * in: the root walks over, feet and all).
   */
  private decideFootLocks(p: PreparedFrame | null, idle: boolean): void {
    const lock = this.footLock;
    const src = this.sources;
    // The blend left is last frame's, unless the leg switches source now (its blend begins this frame).
    const off = this.inertializer.offsets(this.blendOffsets);
    const sw = src.switched;
    for (let k = 0; k < FOOT_LEGS.length; k++) {
      const { part, hip, knee, ankle, foot } = FOOT_LEGS[k]!;
      const switching = sw[hip]! + sw[knee]! + sw[ankle]! + sw[foot]! > 0;
      const left = switching ? Number.POSITIVE_INFINITY : Math.max(off[hip]!, off[knee]!, off[ankle]!, off[foot]!);
      const replaced = !idle && this.partMask[part] !== 0;
      this.legActive[k] = lock.locked[k] === 1 ? replaced || left > 0 : replaced && left < LOCK_AFTER_BLEND;
    }
    lock.decide(p, this.legActive, !this.rootBlend.settling());
    for (let k = 0; k < FOOT_LEGS.length; k++) {
      if (!lock.released[k]) continue;
      for (const j of FOOT_LEGS[k]!.slots) this.inertializer.handOver(j, src.correctionPace(j));
    }
  }

  /** Per joint, the angle between the shown pose and its source: the blend's offset, or a foot lock's. */
  private offsets(): Float32Array {
    const o = this.inertializer.offsets(new Float32Array(JOINT_COUNT));
    const lock = this.footLock.offsets;
    const apart = this.legsApart.offsets;
    const clear = this.armsClear.offsets;
    for (let j = 0; j < JOINT_COUNT; j++) o[j] = Math.max(o[j]!, lock[j]!, apart[j]!, clear[j]!);
    return o;
  }

  /** 6. The frame's outputs. */
  private output(
    i: number,
    p: PreparedFrame | null,
    idle: boolean,
    scores: Float32Array,
    baselineScores: Float32Array,
    root: RootTransform,
  ): FrameOutput {
    const jointFlags = new Uint8Array(JOINT_COUNT);
    const partFlags = new Uint8Array(PART_COUNT);
    if (p) {
      jointFlags.set(this.flagger.jointFlags);
      partFlags.set(this.partState);
    }
    const flaggedJoints: number[] = [];
    for (let j = 0; j < JOINT_COUNT; j++) if (jointFlags[j]) flaggedJoints.push(j);
    const flaggedParts: PartName[] = [];
    for (let q = 0; q < PART_COUNT; q++) if (partFlags[q]) flaggedParts.push(PART_NAMES[q]!);
    const untrackedParts: PartName[] = [];
    if (p?.untracked) for (let q = 0; q < PART_COUNT; q++) if (p.untracked[q]) untrackedParts.push(PART_NAMES[q]!);
    const seg = this.segment === null ? null : this.segments[this.segment]!;
    return {
      i,
      present: p !== null,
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
      blending: this.inertializer.blending() || this.footLock.correcting() || this.legsMoved || this.armsMoved,
      offsets: this.offsets(),
    };
  }
}

function velocity(now: ArrayLike<number>, before: ArrayLike<number>): Float64Array {
  const v = new Float64Array(FEATURE_SIZE);
  for (let c = 0; c < FEATURE_SIZE; c++) v[c] = now[c]! - before[c]!;
  return v;
}
