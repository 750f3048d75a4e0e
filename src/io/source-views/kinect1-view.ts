import {
  add,
  type BoneFrames,
  encodePose,
  FEATURE_SIZE,
  J,
  JOINT_COUNT,
  normalize,
  type Quat,
  type Recording,
  scale,
  sub,
  type Vec3,
} from '../../core/index.js';
import { AZURE_JOINT_NAMES, confidenceLevel } from '../azure-joints.js';
import type { AzureBody } from '../azure-json-writer.js';
import { azureJoints, writeAzureJsonFrames } from '../azure-json-writer.js';
import { Pose, readBack } from './common.js';

/** Kinect v1 (Kinect for Windows SDK 1.x) NUI_SKELETON_POSITION_INDEX order. */
export const KINECT1_JOINT_NAMES = [
  'HipCenter',
  'Spine',
  'ShoulderCenter',
  'Head',
  'ShoulderLeft',
  'ElbowLeft',
  'WristLeft',
  'HandLeft',
  'ShoulderRight',
  'ElbowRight',
  'WristRight',
  'HandRight',
  'HipLeft',
  'KneeLeft',
  'AnkleLeft',
  'FootLeft',
  'HipRight',
  'KneeRight',
  'AnkleRight',
  'FootRight',
] as const;
type K1 = (typeof KINECT1_JOINT_NAMES)[number];
const K = Object.fromEntries(KINECT1_JOINT_NAMES.map((n, i) => [n, i])) as Record<K1, number>;

export const KINECT1_PLACEMENT = {
  /** Spine: Kinect v1's lumbar point, 5 cm up the trunk from HipCenter and 4 cm behind it (v1 fits it to
   * the back's depth surface, not the body's centre line). */
  spineUp: 0.05,
  spineBack: 0.04,
} as const;

/**
 * One pose of our skeleton as Kinect v1's 20 joints (world metres): HipCenter = SpineBase, Spine the
 * lumbar point (KINECT1_PLACEMENT), ShoulderCenter = SpineShoulder (the base of the neck), Head = Head,
 * limbs copied. Kinect v1 has no SpineShoulder/Neck pair, no hand tips and no thumbs.
 */
export function kinect1Points(pos: ArrayLike<number>): Vec3[] {
  const pose = new Pose(pos);
  const at = (j: number): Vec3 => pose.at(j);
  const up = normalize(sub(at(J.SpineShoulder), at(J.SpineBase)));
  const out = new Array<Vec3>(KINECT1_JOINT_NAMES.length);
  out[K.HipCenter] = at(J.SpineBase);
  out[K.Spine] = add(
    add(at(J.SpineBase), scale(up, KINECT1_PLACEMENT.spineUp)),
    scale(pose.forward(), -KINECT1_PLACEMENT.spineBack),
  );
  out[K.ShoulderCenter] = at(J.SpineShoulder);
  out[K.Head] = at(J.Head);
  for (const s of ['Left', 'Right'] as const) {
    for (const p of ['Shoulder', 'Elbow', 'Wrist', 'Hand', 'Hip', 'Knee', 'Ankle', 'Foot'] as const)
      out[K[`${p}${s}`]] = at(J[`${p}${s}`]);
  }
  return out;
}

/**
 * Azure joint <- Kinect v1 joint, as a v1 -> Azure converter fills it: the joints v1 has are copied,
 * the others copy their nearest v1 neighbour and are written LOW (confidence_level 1).
 */
const FROM_K1: [(typeof AZURE_JOINT_NAMES)[number], K1, boolean][] = (() => {
  const m: [(typeof AZURE_JOINT_NAMES)[number], K1, boolean][] = [
    ['PELVIS', 'HipCenter', false],
    ['SPINE_NAVEL', 'Spine', false],
    ['SPINE_CHEST', 'ShoulderCenter', true],
    ['NECK', 'ShoulderCenter', false],
    ['HEAD', 'Head', false],
    ['NOSE', 'Head', true],
    ['EYE_LEFT', 'Head', true],
    ['EAR_LEFT', 'Head', true],
    ['EYE_RIGHT', 'Head', true],
    ['EAR_RIGHT', 'Head', true],
  ];
  for (const [s, S] of [
    ['Left', 'LEFT'],
    ['Right', 'RIGHT'],
  ] as const) {
    m.push([`CLAVICLE_${S}`, 'ShoulderCenter', true]);
    for (const p of ['SHOULDER', 'ELBOW', 'WRIST', 'HAND', 'HIP', 'KNEE', 'ANKLE', 'FOOT'] as const) {
      m.push([`${p}_${S}`, `${p[0]}${p.slice(1).toLowerCase()}${s}` as K1, false]);
    }
    m.push([`HANDTIP_${S}`, `Hand${s}`, true], [`THUMB_${S}`, `Hand${s}`, true]);
  }
  return m;
})();

/** Our joint behind each v1 joint's confidence. */
const K1_SOURCE: number[] = KINECT1_JOINT_NAMES.map((n) => {
  if (n === 'HipCenter') return J.SpineBase;
  if (n === 'Spine') return J.SpineBase;
  if (n === 'ShoulderCenter') return J.SpineShoulder;
  return J[n as keyof typeof J];
});

/**
 * The recording as Kinect v1 saw it (kinect1Points), converted to Azure Kinect JSON the way a v1 ->
 * Azure converter does (FROM_K1: missing joints copy a neighbour, at confidence LOW), and read back
 * through readRecording. Expect zero-length bones (HandTip and Thumb on Hand, Neck on ShoulderCenter)
 * and LOW (0.5) confidence where the converter filled.
 */
export function asKinect1(rec: Recording): Promise<Recording> {
  const features = new Float64Array(FEATURE_SIZE);
  const F: BoneFrames = new Array<Quat>(JOINT_COUNT);
  const index = Object.fromEntries(AZURE_JOINT_NAMES.map((n, i) => [n, i])) as Record<string, number>;
  return readBack(
    rec,
    'kinect1',
    writeAzureJsonFrames({
      frameCount: rec.frameCount,
      timestamps: rec.timestamps,
      bodyId: 1,
      sdkVersion: 'none (Decorum source view: Kinect v1, converted)',
      source: rec.info.source ?? '',
      body(i): AzureBody | null {
        if (!rec.present[i]) return null;
        const pos = rec.positions.subarray(i * FEATURE_SIZE, (i + 1) * FEATURE_SIZE);
        const conf = rec.confidence.subarray(i * JOINT_COUNT, (i + 1) * JOINT_COUNT);
        encodePose(pos, features, F);
        const k1 = kinect1Points(pos);
        const positions = new Array<Vec3>(AZURE_JOINT_NAMES.length);
        const levels = new Array<number>(AZURE_JOINT_NAMES.length);
        for (const [a, k, filled] of FROM_K1) {
          positions[index[a]!] = k1[K[k]]!;
          levels[index[a]!] = filled ? 1 : confidenceLevel(conf[K1_SOURCE[K[k]]!]!);
        }
        return { positions, orientations: azureJoints(pos, F).orientations, levels };
      },
    }),
  );
}
