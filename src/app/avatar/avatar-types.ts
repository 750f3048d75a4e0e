import type * as THREE from 'three';
import type { BoneFrames, PartName, RootTransform } from '../../core/index.js';

/** One frame for the stage: the 75 pose features, the root, and optionally the performer's bone lengths. */
export interface AvatarPose {
  features: Float32Array;
  root: RootTransform;
  /** Indexed by child joint (25); adult defaults when absent. Used for the ghost and for grounding. */
  boneLengths?: ArrayLike<number>;
}

/**
 * What the stage needs from any avatar (the built-in one or a VRM). Rotations only: every avatar keeps
 * its own proportions; the stage places `object` (translation) so that its lowest sole is on the floor.
 */
export interface Avatar {
  readonly kind: 'default' | 'vrm';
  readonly name: string;
  /** Placed by the stage; the avatar never moves it itself. */
  readonly object: THREE.Object3D;
  /** Standing height at rest, metres (for camera framing). */
  readonly height: number;
  /** Hip joint to sole at rest, metres (for scaling the performer's elevation and steps). */
  readonly legLength: number;
  /**
   * Poses the avatar from our bone world frames (decodePose's frames: rotations relative to the T-pose,
   * indexed by child joint). Leaves world matrices up to date.
   */
  applyFrames(frames: BoneFrames): void;
  /** Lowest sole point in world Y after applyFrames (heels and toes of both feet). */
  lowestSole(): number;
  /** Per-frame animation that is not driven by the pose (spring bones, blinking). */
  update(dt: number): void;
  highlight(parts: readonly PartName[]): void;
  /** World rotations [x, y, z, w] and positions of the humanoid bones, for tests and debugging. */
  inspectBones(): BoneInspection;
  dispose(): void;
}

export interface BoneInspection {
  /** Keyed by our joint names (built-in avatar: the segment ending at that joint) or VRM bone names. */
  rotations: Record<string, [number, number, number, number]>;
  /** Joint positions, world metres, same keys. */
  positions: Record<string, [number, number, number]>;
}
