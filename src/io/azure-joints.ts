import { J, JOINT_COUNT } from '../core/index.js';

/** Azure Kinect Body Tracking joints, in k4abt_joint_id_t order, as offline_processor spells them. */
export const AZURE_JOINT_NAMES = [
  'PELVIS',
  'SPINE_NAVEL',
  'SPINE_CHEST',
  'NECK',
  'CLAVICLE_LEFT',
  'SHOULDER_LEFT',
  'ELBOW_LEFT',
  'WRIST_LEFT',
  'HAND_LEFT',
  'HANDTIP_LEFT',
  'THUMB_LEFT',
  'CLAVICLE_RIGHT',
  'SHOULDER_RIGHT',
  'ELBOW_RIGHT',
  'WRIST_RIGHT',
  'HAND_RIGHT',
  'HANDTIP_RIGHT',
  'THUMB_RIGHT',
  'HIP_LEFT',
  'KNEE_LEFT',
  'ANKLE_LEFT',
  'FOOT_LEFT',
  'HIP_RIGHT',
  'KNEE_RIGHT',
  'ANKLE_RIGHT',
  'FOOT_RIGHT',
  'HEAD',
  'NOSE',
  'EYE_LEFT',
  'EAR_LEFT',
  'EYE_RIGHT',
  'EAR_RIGHT',
] as const;
export const AZURE_JOINT_COUNT = 32;

const A = Object.fromEntries(AZURE_JOINT_NAMES.map((n, i) => [n, i])) as Record<
  (typeof AZURE_JOINT_NAMES)[number],
  number
>;

/** Parent of each Azure joint (the SDK's hierarchy), for bone_list. */
export const AZURE_PARENT: readonly number[] = [
  -1,
  A.PELVIS,
  A.SPINE_NAVEL,
  A.SPINE_CHEST,
  A.SPINE_CHEST,
  A.CLAVICLE_LEFT,
  A.SHOULDER_LEFT,
  A.ELBOW_LEFT,
  A.WRIST_LEFT,
  A.HAND_LEFT,
  A.WRIST_LEFT,
  A.SPINE_CHEST,
  A.CLAVICLE_RIGHT,
  A.SHOULDER_RIGHT,
  A.ELBOW_RIGHT,
  A.WRIST_RIGHT,
  A.HAND_RIGHT,
  A.WRIST_RIGHT,
  A.PELVIS,
  A.HIP_LEFT,
  A.KNEE_LEFT,
  A.ANKLE_LEFT,
  A.PELVIS,
  A.HIP_RIGHT,
  A.KNEE_RIGHT,
  A.ANKLE_RIGHT,
  A.NECK,
  A.HEAD,
  A.HEAD,
  A.HEAD,
  A.HEAD,
  A.HEAD,
];

/**
 * Azure joint (32) behind each of our 25 Kinect v2 joints.
 *
 *   SpineBase <- PELVIS          SpineMid <- SPINE_NAVEL      SpineShoulder <- SPINE_CHEST
 *   Neck <- NECK                 Head <- HEAD
 *   Shoulder/Elbow/Wrist/Hand/HandTip/Thumb (L, R) <- SHOULDER/ELBOW/WRIST/HAND/HANDTIP/THUMB (L, R)
 *   Hip/Knee/Ankle/Foot (L, R) <- HIP/KNEE/ANKLE/FOOT (L, R)
 *
 * Dropped: CLAVICLE_LEFT/RIGHT (Kinect v2 hangs the shoulders off SpineShoulder directly) and the face
 * points NOSE, EYE_*, EAR_* (Kinect v2 has one Head point). SPINE_CHEST sits at mid chest, well below
 * Kinect v2's SpineShoulder (the base of the neck), and SPINE_NAVEL and NECK follow the thoracic and
 * cervical curve: read as they are, a polite upright person's trunk bends at every joint. So these three
 * are only read for their confidence; buildRecording places SpineBase, SpineShoulder, SpineMid and Neck from the
 * pelvis and shoulders by the one joint definition (src/core/skeleton/joint-definition.ts), where
 * Kinect v2 puts them.
 */
export const AZURE_FOR_JOINT: readonly number[] = (() => {
  const m = new Array<number>(JOINT_COUNT);
  m[J.SpineBase] = A.PELVIS;
  m[J.SpineMid] = A.SPINE_NAVEL;
  m[J.SpineShoulder] = A.SPINE_CHEST;
  m[J.Neck] = A.NECK;
  m[J.Head] = A.HEAD;
  for (const [side, S] of [
    ['Left', 'LEFT'],
    ['Right', 'RIGHT'],
  ] as const) {
    m[J[`Shoulder${side}`]] = A[`SHOULDER_${S}`];
    m[J[`Elbow${side}`]] = A[`ELBOW_${S}`];
    m[J[`Wrist${side}`]] = A[`WRIST_${S}`];
    m[J[`Hand${side}`]] = A[`HAND_${S}`];
    m[J[`HandTip${side}`]] = A[`HANDTIP_${S}`];
    m[J[`Thumb${side}`]] = A[`THUMB_${S}`];
    m[J[`Hip${side}`]] = A[`HIP_${S}`];
    m[J[`Knee${side}`]] = A[`KNEE_${S}`];
    m[J[`Ankle${side}`]] = A[`ANKLE_${S}`];
    m[J[`Foot${side}`]] = A[`FOOT_${S}`];
  }
  return m;
})();

/** Azure's confidence_level (0 NONE, 1 LOW, 2 MEDIUM, 3 HIGH) as our [0,1] confidence. MEDIUM is the
 * most today's SDK gives for a well-seen joint, so it counts as fully tracked, like Kinect v2 "Tracked". */
export const AZURE_CONFIDENCE: readonly number[] = [0, 0.5, 1, 1];

/** Our confidence back to confidence_level. */
export const confidenceLevel = (c: number): number => (c >= 0.75 ? 2 : c >= 0.25 ? 1 : 0);

/**
 * Camera -> world. Azure camera space: +X right, +Y down, +Z away from the camera, millimetres. A
 * performer facing the camera faces -Z there and has their left at +X. World: metres, Y up, facing +Z,
 * left at +X, i.e. a half turn about X: world = (x, -y, -z) / 1000.
 */
export const MM = 1000;
