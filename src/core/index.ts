// The public surface of src/core: what the rest of the tree imports from it.
export { DecorumError } from './errors.js';
export { boneLengthsOf, medianBoneLengths } from './features/bone-lengths.js';
export {
  CONTACT_CHANNEL_COUNTS,
  CONTACT_CHANNELS,
  CONTACT_CHANNELS_DESCRIPTION,
  CONTACT_KINDS,
  CONTACT_SCORED_WITH,
  anklesPassed,
  contactChannelRows,
  contactChannels,
  contactChannelsOf,
} from './features/contact-channels.js';
export type { ContactKind } from './features/contact-channels.js';
export { canonicalPose } from './features/face-proximity.js';
export type { MeasuredJoints } from './features/face-proximity.js';
export { blendPose, bodyFrame, decodePose, encodePose, headingOf, jointRotation } from './features/pose-features.js';
export type { BoneFrames, RootTransform } from './features/pose-features.js';
export {
  angleBetween,
  conjugate,
  fromAxisAngle,
  fromBasis,
  fromRotationVector,
  fromUnitVectors,
  identity,
  multiply,
  normalizeQuat,
  rotate,
  rotationVectorAngle,
  rotationY,
  slerp,
  toRotationVector,
} from './math/quat.js';
export type { Quat } from './math/quat.js';
export { add, cross, distance, dot, length, normalize, readVec3, scale, sub, writeVec3 } from './math/vec3.js';
export type { Vec3 } from './math/vec3.js';
export { Random } from './random.js';
export { CANONICAL_FPS, emptyRecording } from './recording/recording.js';
export {
  BRIDGE_SECONDS,
  type BridgedRecording,
  bridgeShortGaps,
  longestMeasuredGap,
  MEASURED_GAP_SECONDS,
  PoseBridge,
} from './recording/gap-bridge.js';
export type { Recording, RecordingInfo } from './recording/recording.js';
export {
  applyJointDefinition,
  applyJointDefinitionToFrames,
  isMeasured,
  measuredSlots,
  PLACED_CONFIDENCE,
} from './skeleton/joint-definition.js';
export {
  CHILDREN,
  FEATURE_SIZE,
  J,
  JOINT_COUNT,
  JOINT_NAMES,
  JOINT_PART,
  MIRROR,
  PARENT,
  PART_COUNT,
  PART_JOINTS,
  PART_NAMES,
} from './skeleton/joints.js';
export type { JointName, PartName } from './skeleton/joints.js';
export { BONES, DEFAULT_BONE_LENGTH, REST_DIRECTION } from './skeleton/rest.js';
export {
  ARM_BONES,
  armPenetration,
  BODY,
  closestPoints,
  FOREARM_RADIUS,
  HAND_RADIUS,
  HEAD_RADIUS,
  segmentDistance,
  TORSO_RADIUS,
} from './skeleton/body-capsules.js';
