import {
  angleBetween,
  decodePose,
  DEFAULT_BONE_LENGTH,
  distance,
  FEATURE_SIZE,
  isMeasured,
  JOINT_COUNT,
  jointRotation,
  PARENT,
  type Quat,
  readVec3,
  type RootTransform,
  toRotationVector,
  type Vec3,
  writeVec3,
} from '../core/index.js';
import { GUESSED_LEGS_LIMIT } from './guess-hold.js';
import { anklesApart, copySlot, FOOT_LEGS, paceSlot, solveLeg } from './leg-ik.js';

/** The input foot counts as planted while its ankle moves less than this (m) in a frame (0.3 m/s). */
export const PLANTED_STEP = 0.01;

/** A held foot is let go once the operator's moves this fast (m per frame) or this far from where it was. */
const UNPLANT_STEP = 2 * PLANTED_STEP;
const UNPLANT_DISTANCE = 0.05;

/** Bone lengths outside [1/LENGTH_RANGE, LENGTH_RANGE] x the adult default are glitches, not this person. */
const LENGTH_RANGE = 2;

/**
 * Feet that stay planted. A replaced leg plays a stored segment's leg on the operator's hips, so where
 * the operator stands still and the segment's leg or the operator's hips move, the shown foot slid over
 * the floor (validation: up to 672 mm in one stance). While a replaced leg's input ankle is planted, its
 * shown ankle is held where it stood when the stance began, by two-bone IK on the thigh and shin: the
 * knee bends in the plane the segment's knee points in (never backwards), the foot keeps its own
 * direction, and no joint turns faster than the caller's pace beyond the pose's own step. The
 * correction is part of the shown pose, so the selector sees it and a new blend starts from it
 * (Inertializer.showCorrected); when the stance or the replacement ends, the inertializer blends it out
 * at the operator's own pace (Inertializer.handOver). FrameStep says when a leg may lock. Positions are
 * decoded with this operator's running bone lengths (measured joints only), as the judge decodes the
 * output with the recording's median.
 */
export class FootLock {
  /** Per leg, where the shown ankle is held (world m); null: not locked. */
  private readonly anchor: (Vec3 | null)[] = [null, null];
  private readonly lastInputAnkle: (Vec3 | null)[] = [null, null];
  /** Per leg, where the operator's ankle was when the lock began. */
  private readonly inputAtLock: (Vec3 | null)[] = [null, null];
  private readonly lengths = new RunningBoneLengths();
  /** The lengths the locks decode with (held while any leg is locked). */
  private readonly heldLengths = Float64Array.from(DEFAULT_BONE_LENGTH);
  private wasCorrecting = false;
  /** Last frame's pose as shown (after the locks) and, in the legs' slots, as given (before them). */
  private readonly lastShown = new Float64Array(FEATURE_SIZE);
  private readonly lastGiven = new Float64Array(FEATURE_SIZE);
  private hasLast = false;
  private readonly frames: Quat[] = new Array<Quat>(JOINT_COUNT);
  private readonly pos = new Float64Array(FEATURE_SIZE);
  private readonly check = new Float64Array(FEATURE_SIZE);
  /** Per joint, the locked legs' rotations as given this frame (before the IK). */
  private readonly givenRotations: Quat[] = new Array<Quat>(JOINT_COUNT);
  /** Per joint, the angle (rad) the correction adds to the pose the inertializer gave; 0: none. */
  readonly offsets = new Float32Array(JOINT_COUNT);
  /** Per leg (FOOT_LEGS order), 1 while its ankle is held. */
  readonly locked = new Uint8Array(FOOT_LEGS.length);
  /**
   * Per leg, 1 on the frame its lock ended: the caller hands the last correction to the inertializer
   * (Inertializer.handOver), to blend out at the operator's pace in the same blend as any other on those
   * joints (a fade of its own on top of a blend back moved the knee faster than the operator's 99th
   * percentile).
   */
  readonly released = new Uint8Array(FOOT_LEGS.length);

  reset(): void {
    for (let k = 0; k < FOOT_LEGS.length; k++) {
      this.anchor[k] = null;
      this.lastInputAnkle[k] = null;
      this.inputAtLock[k] = null;
    }
    this.lengths.reset();
    this.heldLengths.set(DEFAULT_BONE_LENGTH);
    this.wasCorrecting = false;
    this.hasLast = false;
    this.offsets.fill(0);
    this.locked.fill(0);
    this.released.fill(0);
  }

  /** The bone lengths this frame's pose is decoded with (the locks', held while any leg is locked). */
  get decodeLengths(): ArrayLike<number> {
    return this.heldLengths;
  }

  /**
   * The frame was shown as `pose` after a later stage moved a leg (LegsApart): a lock's pace is from
   * what was shown, so a lock that begins under a moved leg starts from where it was seen.
   */
  shownAs(pose: ArrayLike<number>): void {
    for (let c = 0; c < FEATURE_SIZE; c++) this.lastShown[c] = pose[c]!;
  }

  /** Some leg is locked this frame (its correction is part of the shown pose). */
  correcting(): boolean {
    return this.locked[0]! + this.locked[1]! > 0;
  }

  /**
   * Before the inertializer steps: which legs lock this frame. `input`: the operator's frame (null:
   * nobody tracked); `legActive[k]`: leg k is replaced, or blends back from a lock; `rootSettled`: the
   * root follows the operator (not walking over after a dropout). A leg whose lock ends is marked in
   * `released`, for the inertializer to take its last correction on this very frame (Inertializer.handOver).
   */
  decide(
    input: { positions: ArrayLike<number>; confidence: ArrayLike<number> | null } | null,
    legActive: ArrayLike<boolean>,
    rootSettled: boolean,
  ): void {
    if (input) this.lengths.add(input.positions, input.confidence);
    for (let k = 0; k < FOOT_LEGS.length; k++) {
      const inAnkle = input ? readVec3(input.positions, FOOT_LEGS[k]!.ankle) : null;
      const before = this.lastInputAnkle[k] ?? null;
      this.lastInputAnkle[k] = inAnkle;
      // Hysteresis: a real ankle's jitter crosses PLANTED_STEP now and then, and every release and new
      // anchor moved the shown foot (training KinectReader: 6 -> 88 mm of slide without it).
      const held = this.locked[k] === 1; // inputAtLock[k] is set while locked
      const step = inAnkle !== null && before !== null ? distance(inAnkle, before) : Number.POSITIVE_INFINITY;
      const planted = held
        ? step < UNPLANT_STEP && distance(inAnkle!, this.inputAtLock[k]!) < UNPLANT_DISTANCE
        : step < PLANTED_STEP;
      const lock = legActive[k] === true && planted && rootSettled;
      if (lock && !held) this.inputAtLock[k] = inAnkle;
      if (!lock) this.inputAtLock[k] = null;
      this.released[k] = !lock && this.locked[k] ? 1 : 0;
      this.locked[k] = lock ? 1 : 0;
      if (!lock) this.anchor[k] = null;
    }
  }

  /**
   * After the inertializer: the locked legs' IK, in place on `shown` (its pose, 75) at `root`. `pace(j)`:
   * the fastest (rad per frame) joint j's correction may change, so that the IK moves a knee no faster
   * than the operator's own motion does beyond the pose's own step (where it would, the foot gives).
   */
  apply(
    shown: Float64Array,
    root: RootTransform,
    pace: (j: number) => number,
    switched: ArrayLike<number> | null = null,
  ): void {
    // The lengths a lock holds its foot with stay as they were when it began: a running estimate that
    // moved under a held foot turned the leg to keep the ankle in its own space, and moved it in anyone
    // else's (the judge's median lengths, the avatar's).
    const L = this.heldLengths;
    if (!this.correcting() || !this.wasCorrecting) L.set(this.lengths.lengths);
    this.wasCorrecting = this.correcting();
    this.offsets.fill(0);
    // Nothing held (most frames): no pose to decode.
    if (this.correcting()) decodePose(shown, root, L, this.pos, this.frames);
    const given = this.correcting() ? anklesApart(this.pos) : 0;
    const givenNow = this.givenRotations;
    for (let k = 0; k < FOOT_LEGS.length; k++) {
      const leg = FOOT_LEGS[k]!;
      const slots = leg.slots;
      if (!this.locked[k]) {
        for (const j of slots) copySlot(shown, this.lastGiven, j);
        continue;
      }
      // Where the ankle is shown now: the lock's first frame changes nothing (a foot held where it was a
      // frame before, decoded with other lengths, jumped 9 cm on a real Kinect recording).
      this.anchor[k] ??= readVec3(this.pos, leg.ankle);
      const was = slots.map((j) => jointRotation(shown, 0, j));
      solveLeg(k, shown, this.pos, this.frames, L, this.anchor[k]!);
      if (this.hasLast)
        for (let s = 0; s < slots.length; s++)
          paceSlot(shown, slots[s]!, was[s]!, this.lastShown, this.lastGiven, switched, pace);
      for (let s = 0; s < slots.length; s++) {
        givenNow[slots[s]!] = was[s]!;
        writeVec3(this.lastGiven, slots[s]!, toRotationVector(was[s]!));
      }
    }
    if (this.correcting()) {
      this.keepUncrossed(shown, root, L, given);
      for (let k = 0; k < FOOT_LEGS.length; k++)
        if (this.locked[k])
          for (const j of FOOT_LEGS[k]!.slots) this.offsets[j] = angleBetween(givenNow[j]!, jointRotation(shown, 0, j));
    }
    for (let c = 0; c < FEATURE_SIZE; c++) this.lastShown[c] = shown[c]!;
    this.hasLast = true;
  }

  /**
   * Held feet never bring the legs nearer crossing than the pose they correct does, or than the edge of
   * feet together (GUESSED_LEGS_LIMIT; c as anklesPassed, along the hips), whichever is nearer. Near a
   * straight knee the IK's answer turns fast for a small sink of the hips, faster than the operator's still
   * pace lets the shown leg follow, and the foot that gives drifted inwards: at development cross-legs
   * 610052 the held ankles went from c = -0.50 to +0.20 in 0.7 s while the stored pose stood at -0.55, and
   * our own detector, reading the output, saw crossed legs. Where the correction would pass that bound and
   * come nearer than last frame's, the locked legs keep what they showed last frame: a still leg, no seam.
   */
  private keepUncrossed(shown: Float64Array, root: RootTransform, L: ArrayLike<number>, given: number): void {
    if (!this.hasLast) return;
    const bound = Math.max(given, GUESSED_LEGS_LIMIT);
    const now = anklesApart(decodePose(shown, root, L, this.check));
    if (!(now > bound)) return;
    const before = anklesApart(decodePose(this.lastShown, root, L, this.check));
    if (!(now > before)) return;
    for (let k = 0; k < FOOT_LEGS.length; k++)
      if (this.locked[k]) for (const j of FOOT_LEGS[k]!.slots) copySlot(this.lastShown, shown, j);
  }
}

/**
 * This operator's bone lengths as far as seen: the mean over frames where both ends of a bone were
 * measured (all frames without confidences), the adult default until then. A mean, not a median, so
 * memory is fixed; lengths far from any adult's (a glitch) are left out.
 */
export class RunningBoneLengths {
  readonly lengths = Float64Array.from(DEFAULT_BONE_LENGTH);
  private readonly sum = new Float64Array(JOINT_COUNT);
  private readonly count = new Uint32Array(JOINT_COUNT);

  reset(): void {
    this.lengths.set(DEFAULT_BONE_LENGTH);
    this.sum.fill(0);
    this.count.fill(0);
  }

  add(positions: ArrayLike<number>, confidence: ArrayLike<number> | null): void {
    for (let j = 0; j < JOINT_COUNT; j++) {
      const p = PARENT[j]!;
      if (p < 0) continue;
      if (confidence && !(isMeasured(confidence[j]!) && isMeasured(confidence[p]!))) continue;
      const l = distance(readVec3(positions, j), readVec3(positions, p));
      const ref = DEFAULT_BONE_LENGTH[j]!;
      if (!(l > ref / LENGTH_RANGE && l < ref * LENGTH_RANGE)) continue;
      this.sum[j]! += l;
      this.count[j]!++;
      this.lengths[j] = this.sum[j]! / this.count[j]!;
    }
  }
}
