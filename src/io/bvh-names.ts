import { JOINT_NAMES, type JointName } from '../core/index.js';

/**
 * Which BVH joint stands for each of our 25 joints. Studios name joints differently (Hips/Spine/Chest,
 * LeftArm, UpperArm_L, mixamorig:LeftForeArm, ...), so names are normalised (namespace before ":"
 * and a Biped "Bip01" prefix dropped, lower case, only letters and digits: "UpperArm_L" -> "upperarml")
 * and looked up in profiles.
 *
 * A rule may point between a BVH joint and its first child (or End Site): `along` 0 is the joint itself,
 * 1 its child. BVH joints sit at the start of their bone, so e.g. Mixamo's "LeftHand" is at the wrist,
 * and Kinect's Head point (the middle of the head) is halfway along the BVH "Head" bone.
 *
 * Extend with extendBvhNames (your rules first, then the common table) passed in the reader's
 * `profiles` option or pushed onto BVH_NAME_PROFILES: the profile that resolves the most of our joints
 * wins (the first one on a tie), and within it the first rule found in the file wins for each joint. Joints no
 * rule finds are placed from their neighbours (see bvh.ts), at confidence 0.5.
 */
export interface BvhNameRule {
  joint: JointName;
  /** Normalised BVH joint name (see normalizeBvhName). */
  name: string;
  along?: number;
}

export interface BvhNameProfile {
  name: string;
  rules: BvhNameRule[];
}

export function normalizeBvhName(name: string): string {
  // "mixamorig:LeftArm" -> "leftarm", "Bip01 L UpperArm" (3ds Max Biped) -> "lupperarm".
  return name
    .slice(name.lastIndexOf(':') + 1)
    .toLowerCase()
    .replace(/[^a-z0-9]/g, '')
    .replace(/^bip0*1(?=[a-z])/, '');
}

/** Our own names, as the BVH writer writes them. */
const KINECT: BvhNameProfile = {
  name: 'kinect',
  rules: JOINT_NAMES.map((j) => ({ joint: j, name: normalizeBvhName(j) })),
};

/** Side-specific base names in the styles "LeftArm", "ArmLeft", "L_Arm"/"lArm", "Arm_L"/"arm.L". */
const sided = (joint: 'Left' | 'Right', bases: (string | [string, number])[]): [string, number][] => {
  const s = joint.toLowerCase();
  const c = s[0]!;
  return bases.flatMap((b) => {
    const [base, along] = typeof b === 'string' ? [b, 0] : b;
    return [`${s}${base}`, `${base}${s}`, `${c}${base}`, `${base}${c}`].map((n) => [n, along] as [string, number]);
  });
};

const COMMON_CENTRE: [JointName, (string | [string, number])[]][] = [
  ['SpineBase', ['hips', 'pelvis', 'hip', 'root']],
  ['SpineMid', ['spine1', 'spine02', 'spine', 'spine01', 'lowerback', 'abdomen', 'torso']],
  // The base of the neck is where Kinect v2 puts SpineShoulder; Neck is halfway up the neck bone.
  [
    'SpineShoulder',
    [
      ['neck', 0],
      ['neck01', 0],
      ['upperchest', 1],
      ['chest', 1],
      ['spine03', 1],
      ['spine2', 1],
    ],
  ],
  [
    'Neck',
    [
      ['neck', 0.5],
      ['neck01', 0.5],
      ['neck1', 0],
    ],
  ],
  ['Head', [['head', 0.5]]],
];

const COMMON_SIDE: [string, (string | [string, number])[]][] = [
  // Not "Shoulder": in Mixamo, CMU and most rigs LeftShoulder is the clavicle.
  ['Shoulder', ['arm', 'upperarm', 'uparm', 'humerus']],
  ['Elbow', ['forearm', 'lowerarm', 'loarm', 'elbow', 'radius']],
  ['Wrist', ['hand', 'wrist']],
  ['Hand', ['handmiddle1', 'middle1', 'middle01', 'fingerbase', 'handindex1']],
  [
    'HandTip',
    [
      'handmiddle4',
      ['handmiddle3', 1],
      ['middle3', 1],
      ['middle03', 1],
      ['handmiddle1', 1],
      ['handindex1', 1],
      ['fingers', 1],
    ],
  ],
  ['Thumb', ['handthumb4', ['handthumb3', 1], ['thumb3', 1], ['thumb03', 1], ['thumb', 1]]],
  ['Hip', ['upleg', 'thigh', 'upperleg', 'femur', 'hip']],
  ['Knee', ['leg', 'shin', 'calf', 'lowerleg', 'tibia', 'knee']],
  ['Ankle', ['foot', 'ankle']],
  ['Foot', ['toebase', 'toe', 'toes', 'toe0', 'ball', ['foot', 1]]],
];

/** Mixamo, CMU, Blender/Rigify-like, Unreal-like and 3ds Max Biped-like names. */
const COMMON: BvhNameProfile = {
  name: 'common',
  rules: [
    ...COMMON_CENTRE.flatMap(([joint, names]) =>
      names.map((n) => (typeof n === 'string' ? { joint, name: n } : { joint, name: n[0], along: n[1] })),
    ),
    ...COMMON_SIDE.flatMap(([part, bases]) =>
      (['Left', 'Right'] as const).flatMap((side) =>
        sided(side, bases).map(([name, along]) => ({ joint: `${part}${side}` as JointName, name, along })),
      ),
    ),
  ],
};

export const BVH_NAME_PROFILES: BvhNameProfile[] = [KINECT, COMMON];

/**
 * A profile that tries `rules` first and then everything the common table knows, e.g. for a studio
 * whose pelvis is called "Becken": `extendBvhNames('studio', [{ joint: 'SpineBase', name: 'becken' }])`.
 */
export function extendBvhNames(name: string, rules: BvhNameRule[], base: BvhNameProfile = COMMON): BvhNameProfile {
  return { name, rules: [...rules.map((r) => ({ ...r, name: normalizeBvhName(r.name) })), ...base.rules] };
}

export interface ResolvedName {
  bvhIndex: number;
  along: number;
}

/** Our joint index -> BVH joint (or null), using the profile that finds the most joints. */
export function resolveBvhNames(
  bvhNames: readonly string[],
  profiles: readonly BvhNameProfile[] = BVH_NAME_PROFILES,
): { profile: string; joints: (ResolvedName | null)[] } {
  const index = new Map<string, number>();
  bvhNames.forEach((n, i) => {
    const k = normalizeBvhName(n);
    if (!index.has(k)) index.set(k, i);
  });
  let best: { profile: string; joints: (ResolvedName | null)[]; found: number } | null = null;
  for (const p of profiles) {
    const joints = JOINT_NAMES.map((j) => {
      for (const r of p.rules) {
        if (r.joint !== j) continue;
        const i = index.get(r.name);
        if (i !== undefined) return { bvhIndex: i, along: r.along ?? 0 };
      }
      return null;
    });
    const found = joints.filter((x) => x !== null).length;
    if (!best || found > best.found) best = { profile: p.name, joints, found };
  }
  return { profile: best!.profile, joints: best!.joints };
}
