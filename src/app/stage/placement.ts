import { type BoneFrames, J, type Quat, REST_DIRECTION, rotate, rotationY, slerp } from '../../core/index.js';

/**
 * Where a figure stands. Recordings put the floor anywhere (Kinect: camera height below the sensor,
 * MediaPipe: hips at 0), so the floor is estimated from the pose itself: the lowest foot joint, followed
 * at once when it drops and only slowly when it rises, so a step or a jump lifts the figure while noise
 * and a raised leg do not. Figures are then placed with their soles on the stage floor (y = 0).
 */
export class FloorTracker {
  private floor: number | null = null;

  /** Lowest foot joint (world Y) of a pose -> how high that foot is above the floor, >= 0, metres. */
  elevation(lowestFoot: number, dt = 1 / 60): number {
    if (this.floor === null || lowestFoot - this.floor > 0.6 || !Number.isFinite(this.floor)) this.floor = lowestFoot;
    else if (lowestFoot < this.floor) this.floor = lowestFoot;
    // A couple of centimetres of tracking noise should not make the figure hover.
    const lift = Math.max(0, lowestFoot - this.floor - 0.02);
    this.floor += (lowestFoot - this.floor) * Math.min(1, dt / 1.5);
    return lift;
  }

  /** The current floor estimate (world Y of the lowest foot joint when standing), or null before any pose. */
  get level(): number | null {
    return this.floor;
  }

  reset(): void {
    this.floor = null;
  }
}

/**
 * A foot standing on the floor is flat: depth cameras put the foot joint low, so raw feet point their
 * toes down by 20-30 degrees, which reads as tiptoeing. Within a few centimetres of the floor the foot's
 * frame is blended to the flat one with the same heading; a raised foot keeps its tracked rotation.
 */
export function flattenPlantedFeet(frames: BoneFrames, positions: ArrayLike<number>, floor: number): void {
  for (const [ankle, foot] of [
    [J.AnkleLeft, J.FootLeft],
    [J.AnkleRight, J.FootRight],
  ] as const) {
    const f = frames[foot];
    if (!f) continue;
    const height = Math.min(positions[ankle * 3 + 1]!, positions[foot * 3 + 1]!) - floor;
    const w = 1 - Math.min(1, Math.max(0, (height - 0.04) / 0.1));
    if (w <= 0) continue;
    const d = rotate(f, REST_DIRECTION[foot]!);
    if (Math.hypot(d[0], d[2]) < 1e-3) continue;
    const flat: Quat = rotationY(Math.atan2(d[0], d[2]));
    frames[foot] = slerp(f, flat, w);
  }
}

export function lowestFootJoint(positions: ArrayLike<number>): number {
  return Math.min(
    positions[J.AnkleLeft * 3 + 1]!,
    positions[J.AnkleRight * 3 + 1]!,
    positions[J.FootLeft * 3 + 1]!,
    positions[J.FootRight * 3 + 1]!,
  );
}

/** Performer's hip-joint-to-sole length from bone lengths (ankles sit about 8 cm above the sole). */
export function performerLegLength(L: ArrayLike<number>): number {
  const side = (hip: number, knee: number, ankle: number): number => 0.5 * L[hip]! + L[knee]! + L[ankle]!;
  return 0.5 * (side(J.HipLeft, J.KneeLeft, J.AnkleLeft) + side(J.HipRight, J.KneeRight, J.AnkleRight)) + 0.08;
}

/**
 * Keeps the performer's steps (scaled to the avatar) but around the stage's mark: the first root seen is
 * the mark, and a jump of more than a metre between two frames (a new recording, a new person) makes
 * the new position the mark.
 */
export class Anchor {
  private mark: [number, number] | null = null;
  private last: [number, number] | null = null;

  offset(x: number, z: number, scale: number, limit = 1.5): [number, number] {
    if (!this.mark || !this.last || Math.hypot(x - this.last[0], z - this.last[1]) > 1) this.mark = [x, z];
    this.last = [x, z];
    const clamp = (v: number): number => Math.max(-limit, Math.min(limit, v));
    return [clamp((x - this.mark[0]) * scale), clamp((z - this.mark[1]) * scale)];
  }

  reset(): void {
    this.mark = null;
    this.last = null;
  }
}
