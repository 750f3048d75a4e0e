import { J } from '../../core/skeleton/joints.js';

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

  reset(): void {
    this.floor = null;
  }
}

export function lowestFootJoint(positions: ArrayLike<number>): number {
  return Math.min(
    positions[J.AnkleLeft * 3 + 1]!, positions[J.AnkleRight * 3 + 1]!,
    positions[J.FootLeft * 3 + 1]!, positions[J.FootRight * 3 + 1]!,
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
