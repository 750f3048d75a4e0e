import * as THREE from 'three';
import type { VRMHumanBoneName } from '@pixiv/three-vrm';
import { type BoneFrames, J, type PartName, REST_DIRECTION } from '../../core/index.js';

/**
 * Retargeting our 25-joint bone frames to a VRM's normalized humanoid bones.
 *
 * Our frames F[j] are world rotations relative to our T-pose; a normalized VRM bone has identity rotation
 * in its T-pose too, so F[j] is already the bone's rotation relative to rest. For the limbs we go one step
 * further, because a VRM's arm or leg at rest need not point exactly where ours does: we rotate the VRM
 * bone's own rest direction (towards its child bone) onto our current bone direction, keeping the twist
 * our frame carries. Trunk, clavicles, hands and feet keep the avatar's designed shape and just take our
 * rotation relative to rest.
 */
export interface BoneMapping {
  bone: VRMHumanBoneName;
  /** Our joint whose frame drives it (the segment PARENT[joint] -> joint). */
  joint: number;
  /** Child bone that gives the VRM bone's rest direction; when set, the direction is matched to ours. */
  aimAt?: VRMHumanBoneName;
}

export const BONE_MAP: readonly BoneMapping[] = [
  { bone: 'hips', joint: J.SpineBase },
  { bone: 'spine', joint: J.SpineMid },
  { bone: 'chest', joint: J.SpineShoulder },
  { bone: 'upperChest', joint: J.SpineShoulder },
  { bone: 'neck', joint: J.Neck },
  { bone: 'head', joint: J.Head },
  ...(['left', 'right'] as const).flatMap((s) => {
    const S = s === 'left' ? 'Left' : 'Right';
    return [
      { bone: `${s}Shoulder`, joint: J[`Shoulder${S}`] },
      { bone: `${s}UpperArm`, joint: J[`Elbow${S}`], aimAt: `${s}LowerArm` },
      { bone: `${s}LowerArm`, joint: J[`Wrist${S}`], aimAt: `${s}Hand` },
      { bone: `${s}Hand`, joint: J[`Hand${S}`] },
      { bone: `${s}UpperLeg`, joint: J[`Knee${S}`], aimAt: `${s}LowerLeg` },
      { bone: `${s}LowerLeg`, joint: J[`Ankle${S}`], aimAt: `${s}Foot` },
      { bone: `${s}Foot`, joint: J[`Foot${S}`] },
    ] as BoneMapping[];
  }),
];

/** Bones a VRM must have for us to drive it (the VRM 1.0 required set). */
export const REQUIRED_BONES: readonly VRMHumanBoneName[] = [
  'hips',
  'spine',
  'head',
  'leftUpperArm',
  'leftLowerArm',
  'leftHand',
  'rightUpperArm',
  'rightLowerArm',
  'rightHand',
  'leftUpperLeg',
  'leftLowerLeg',
  'leftFoot',
  'rightUpperLeg',
  'rightLowerLeg',
  'rightFoot',
];

/** A relaxed hand: fingers curled a little, as people hold them (VRM T-poses have them straight). */
export const FINGER_CURL: readonly { bone: VRMHumanBoneName; angle: number }[] = (['left', 'right'] as const).flatMap(
  (s) =>
    (['Index', 'Middle', 'Ring', 'Little'] as const).flatMap((f, i) => [
      { bone: `${s}${f}Proximal` as VRMHumanBoneName, angle: 0.22 + 0.06 * i },
      { bone: `${s}${f}Intermediate` as VRMHumanBoneName, angle: 0.32 + 0.05 * i },
      { bone: `${s}${f}Distal` as VRMHumanBoneName, angle: 0.22 },
    ]),
);

export function partOfBone(name: string): PartName {
  if (/^(neck|head|leftEye|rightEye|jaw)$/.test(name)) return 'head';
  if (/^(hips|spine|chest|upperChest)$/.test(name)) return 'torso';
  const side = name.startsWith('left') ? 'left' : 'right';
  return /(Leg|Foot|Toes)$/.test(name) ? `${side}_leg` : `${side}_arm`;
}

export interface RigBone {
  mapping: BoneMapping;
  node: THREE.Object3D;
  /** Rest direction towards aimAt, in world space (avatar facing +Z), when aimed. */
  restDir: THREE.Vector3 | null;
  /** Index into the rig's bone list of the normalized parent, or -1 for the rig root. */
  parent: number;
}

const qa = new THREE.Quaternion();
const qb = new THREE.Quaternion();
const va = new THREE.Vector3();
const vb = new THREE.Vector3();

/**
 * Computes every mapped bone's world rotation (relative to rest, avatar facing +Z) from our frames and
 * writes each normalized bone's local rotation. `toModel` is the rotation of the VRM scene (a half turn
 * for VRM 0.x after rotateVRM0): local rotations live in the model's own frame, so each is conjugated.
 */
export function retarget(
  rig: readonly RigBone[],
  F: BoneFrames,
  toModel: THREE.Quaternion,
  world: THREE.Quaternion[],
): void {
  const inv = qb.copy(toModel).invert();
  for (let i = 0; i < rig.length; i++) {
    const r = rig[i]!;
    const f = F[r.mapping.joint];
    const W = world[i]!;
    if (!f) {
      W.identity();
    } else {
      W.fromArray(f);
      if (r.restDir) {
        // Where our frame would send the VRM bone, and where our bone actually points.
        va.copy(r.restDir).applyQuaternion(W);
        const d = REST_DIRECTION[r.mapping.joint]!;
        vb.set(d[0], d[1], d[2]).applyQuaternion(W);
        W.premultiply(qa.setFromUnitVectors(va.normalize(), vb.normalize()));
      }
    }
    const parentW = r.parent >= 0 ? world[r.parent]! : null;
    const local = r.node.quaternion;
    if (parentW) local.copy(parentW).invert().multiply(W);
    else local.copy(W);
    // Into the model's frame: q' = R^-1 q R.
    local.premultiply(inv).multiply(toModel);
  }
}
