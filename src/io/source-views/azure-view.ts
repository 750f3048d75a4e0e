import {
  add,
  type BoneFrames,
  encodePose,
  FEATURE_SIZE,
  J,
  JOINT_COUNT,
  type Quat,
  type Recording,
  scale,
  type Vec3,
} from '../../core/index.js';
import { AZURE_FOR_JOINT, AZURE_JOINT_COUNT, AZURE_JOINT_NAMES, confidenceLevel } from '../azure-joints.js';
import type { AzureBody } from '../azure-json-writer.js';
import { azureJoints, writeAzureJsonFrames } from '../azure-json-writer.js';
import { lerp, Pose, readBack, spineMidAt } from './common.js';

type AzureName = (typeof AZURE_JOINT_NAMES)[number];
const A = Object.fromEntries(AZURE_JOINT_NAMES.map((n, i) => [n, i])) as Record<AzureName, number>;

/**
 * Where Azure Kinect Body Tracking puts its 32 points (the SDK's joint figure,
 * learn.microsoft.com/azure/kinect-dk/body-joints), made from our Kinect v2 skeleton. Fractions are of
 * SpineBase -> SpineShoulder along the trunk curve (common.ts, Pose.trunk); offsets in metres in the body
 * frame (forward = where the performer faces) or the head frame (Pose.headAxes).
 */
export const AZURE_PLACEMENT = {
  /** SPINE_NAVEL: at the navel, about a third of the way up the trunk (SDK figure: on the belly, well below
   * Kinect v2's mid-back SpineMid), ... */
  navelAt: 0.35,
  /** ... and a little forward of the trunk line: the lumbar lordosis carries the lower spine forward. */
  navelForward: 0.015,
  /** SPINE_CHEST: mid chest, two thirds up (SDK figure: at the sternum's middle, clearly below the base
   * of the neck where Kinect v2 has SpineShoulder), ... */
  chestAt: 0.65,
  /** ... a little behind the trunk line: the thoracic kyphosis bows the upper back backwards. */
  chestForward: -0.01,
  /** NECK: at the base of the neck, a little above Kinect v2's SpineShoulder (fraction of SpineShoulder -> Neck). */
  neckAt: 0.4,
  /** CLAVICLE_*: near the sternoclavicular joints: a fifth of the way from the base of the neck to each
   * shoulder, in front of the spine and a little below the neck's base. */
  clavicleAt: 0.2,
  clavicleForward: 0.02,
  clavicleDown: 0.01,
  /** NOSE: in front of the head centre (HEAD = Kinect v2's Head, the centre of the skull). */
  nose: [0, -0.01, 0.1] as Vec3,
  /** EYE_*: in front, above the nose, 6.4 cm apart (a typical interpupillary distance). [left, up, forward] */
  eye: [0.032, 0.035, 0.085] as Vec3,
  /** EAR_*: at the head's sides, 15 cm apart, level with the head centre. */
  ear: [0.075, 0.01, 0] as Vec3,
} as const;

/**
 * Our 25-joint pose (world metres) -> Azure's 32 points, each placed where the SDK defines it (see
 * AZURE_PLACEMENT for the why of each). Copied: PELVIS (= SpineBase), HEAD, and the shoulders, elbows,
 * wrists, hands, hand tips, thumbs, hips, knees, ankles and feet. Orientations are our bone frames (as
 * writeAzureJson writes them).
 */
export function azurePoints(pos: ArrayLike<number>, F: BoneFrames): { positions: Vec3[]; orientations: Quat[] } {
  const P = AZURE_PLACEMENT;
  const pose = new Pose(pos);
  const { orientations } = azureJoints(pos, F);
  const positions = new Array<Vec3>(AZURE_JOINT_COUNT);
  for (let j = 0; j < JOINT_COUNT; j++) positions[AZURE_FOR_JOINT[j]!] = pose.at(j);
  const forward = pose.forward();
  const tMid = spineMidAt(pose);
  positions[A.SPINE_NAVEL] = add(pose.trunk(P.navelAt, tMid), scale(forward, P.navelForward));
  positions[A.SPINE_CHEST] = add(pose.trunk(P.chestAt, tMid), scale(forward, P.chestForward));
  const ss = pose.at(J.SpineShoulder);
  positions[A.NECK] = lerp(ss, pose.at(J.Neck), P.neckAt);
  const up = pose.headAxes().up;
  for (const [side, S] of [
    ['Left', 'LEFT'],
    ['Right', 'RIGHT'],
  ] as const) {
    const c = lerp(ss, pose.at(J[`Shoulder${side}`]), P.clavicleAt);
    positions[A[`CLAVICLE_${S}`]] = add(add(c, scale(forward, P.clavicleForward)), scale(up, -P.clavicleDown));
  }
  const head = pose.at(J.Head);
  const h = pose.headAxes();
  const inHead = (v: Vec3, side = 1): Vec3 =>
    add(add(add(head, scale(h.left, v[0] * side)), scale(h.up, v[1])), scale(h.forward, v[2]));
  positions[A.NOSE] = inHead(P.nose);
  positions[A.EYE_LEFT] = inHead(P.eye);
  positions[A.EYE_RIGHT] = inHead(P.eye, -1);
  positions[A.EAR_LEFT] = inHead(P.ear);
  positions[A.EAR_RIGHT] = inHead(P.ear, -1);
  return { positions, orientations };
}

/** Each Azure point's sources among our joints, for its confidence (the weakest of them). */
const SOURCES: number[][] = (() => {
  const s: number[][] = AZURE_JOINT_NAMES.map(() => []);
  for (let j = 0; j < JOINT_COUNT; j++) s[AZURE_FOR_JOINT[j]!]!.push(j);
  s[A.SPINE_NAVEL] = [J.SpineBase, J.SpineMid, J.SpineShoulder];
  s[A.SPINE_CHEST] = [J.SpineBase, J.SpineMid, J.SpineShoulder];
  s[A.NECK] = [J.SpineShoulder, J.Neck];
  s[A.CLAVICLE_LEFT] = [J.SpineShoulder, J.ShoulderLeft];
  s[A.CLAVICLE_RIGHT] = [J.SpineShoulder, J.ShoulderRight];
  for (const n of ['NOSE', 'EYE_LEFT', 'EYE_RIGHT', 'EAR_LEFT', 'EAR_RIGHT'] as const)
    s[A[n]] = [J.Neck, J.Head, J.ShoulderLeft, J.ShoulderRight];
  return s;
})();

/** confidence_level per Azure point from our confidences (null when every joint is fully confident). */
export function azureLevels(conf: ArrayLike<number>, sources: readonly (readonly number[])[] = SOURCES): number[] {
  return sources.map((src) => confidenceLevel(Math.min(...src.map((j) => conf[j]!))));
}

/**
 * The recording as Azure Kinect Body Tracking gives it: its own 32 points (azurePoints) written as the
 * offline_processor JSON (writeAzureJsonFrames) and read back through readRecording, which places the
 * trunk points by the joint definition (SPINE_NAVEL, SPINE_CHEST and NECK give only their confidence).
 */
export function asAzure(rec: Recording): Promise<Recording> {
  const withConfidence = rec.confidence.some((c) => c < 1);
  const features = new Float64Array(FEATURE_SIZE);
  const F: BoneFrames = new Array<Quat>(JOINT_COUNT);
  return readBack(
    rec,
    'azure',
    writeAzureJsonFrames({
      frameCount: rec.frameCount,
      timestamps: rec.timestamps,
      bodyId: 1,
      sdkVersion: 'none (Decorum source view: Azure Kinect joint definition)',
      source: rec.info.source ?? '',
      body(i): AzureBody | null {
        if (!rec.present[i]) return null;
        const pos = rec.positions.subarray(i * FEATURE_SIZE, (i + 1) * FEATURE_SIZE);
        encodePose(pos, features, F);
        const conf = rec.confidence.subarray(i * JOINT_COUNT, (i + 1) * JOINT_COUNT);
        return { ...azurePoints(pos, F), levels: withConfidence ? azureLevels(conf) : null };
      },
    }),
  );
}
