import { unzipSync, zipSync } from 'fflate';
import { tfliteMetadata, withTfliteMetadata } from './tflite-metadata.js';

/**
 * The pose estimation models the live view can run (MediaPipe Pose Landmarker bundles, Google,
 * Apache-2.0), served by the app from public/vendor/mediapipe/ and installed at `npm ci` by
 * scripts/fetch-assets.ts, each checked by sha256. "lite" is for weak PCs: the same detector with
 * Google's lite landmark network, about a third faster a frame on the CPU (bench/pose-models.bench.ts
 * measures it against full on the fake-camera clips).
 */
export const POSE_MODEL_NAMES = ['full', 'lite'] as const;
export type PoseModelName = (typeof POSE_MODEL_NAMES)[number];

/** `x` names a shipped pose model (a URL parameter, a stored preference, a select's value). */
export const isPoseModelName = (x: unknown): x is PoseModelName => (POSE_MODEL_NAMES as readonly unknown[]).includes(x);

export const POSE_MODELS: Record<PoseModelName, { file: string; sha256: string }> = {
  full: {
    file: 'pose_landmarker_full.task',
    sha256: '5134a3aad27a58b93da0088d431f366da362b44e3ccfbe3462b3827a839011b1',
  },
  lite: {
    file: 'pose_landmarker_lite.task',
    sha256: '931f9d2b331c5789f631ca5f02ef9be544b513237407e3bded4f51d06e4c1056',
  },
};

/** The bundle's two files, as MediaPipe Tasks names them. */
const DETECTOR = 'pose_detector.tflite';
const LANDMARKS = 'pose_landmarks_detector.tflite';

/**
 * How the pose landmarker runs, the app's live worker and the pose-model bench alike (so the bench
 * measures what the app runs): video frames, one person, MediaPipe's default confidences, no masks.
 */
export const LANDMARKER_OPTIONS = {
  runningMode: 'VIDEO',
  numPoses: 1,
  minPoseDetectionConfidence: 0.5,
  minPosePresenceConfidence: 0.5,
  minTrackingConfidence: 0.5,
  outputSegmentationMasks: false,
} as const;

/**
 * The lite bundle, assembled from openly licensed Google files: the full bundle's detector as it is,
 * and the lite landmark network of @mediapipe/pose (pose_landmark_lite.tflite) with the full bundle's
 * landmark metadata added (the input normalization and output names MediaPipe Tasks needs; the two
 * networks take and give the same tensors). Stored, not deflated, as Google's bundles are, with fixed
 * dates, so the same inputs give the same bytes (and sha256).
 */
export function assembleLiteBundle(fullBundle: Uint8Array, liteLandmarks: Uint8Array): Uint8Array {
  const full = unzipSync(fullBundle);
  const detector = full[DETECTOR];
  const landmarks = full[LANDMARKS];
  if (!detector || !landmarks) throw new Error(`the full pose bundle lacks ${detector ? LANDMARKS : DETECTOR}`);
  const metadata = tfliteMetadata(landmarks);
  if (!metadata) throw new Error(`the full bundle's ${LANDMARKS} has no TFLITE_METADATA`);
  if (tfliteMetadata(liteLandmarks))
    throw new Error('the lite landmark model already has metadata: not the pinned file');
  const lite = withTfliteMetadata(liteLandmarks, 'TFLITE_METADATA', metadata);
  return storedZip([
    [DETECTOR, detector],
    [LANDMARKS, lite],
  ]);
}

/** Zip's local header before a file's name (PKZIP APPNOTE 4.3.7). */
const LOCAL_HEADER = 30;
/** Android zipalign's extra field id: padding, so a stored file starts at an aligned offset. */
const ALIGN_FIELD = 0xd935;

/**
 * Stored (not deflated) entries, each file's data 16-byte aligned in the zip, as zipalign lays out an
 * APK: MediaPipe reads a model in place from its bundle, and TFLite copies any tensor whose bytes are
 * not aligned (and says so on the console). Dated with a fixed local date: zip stores local time, so
 * the bytes do not depend on the machine's time zone.
 */
function storedZip(files: [string, Uint8Array][]): Uint8Array {
  const entries: Record<string, [Uint8Array, { level: 0; mtime: Date; extra?: Record<number, Uint8Array> }]> = {};
  let offset = 0;
  for (const [name, data] of files) {
    const nameLength = new TextEncoder().encode(name).length;
    const bare = offset + LOCAL_HEADER + nameLength;
    // An extra field is 4 bytes of id and size, then its data: at least 4 bytes of padding.
    let pad = (16 - (bare % 16)) % 16;
    if (pad > 0 && pad < 4) pad += 16;
    const extra = pad ? { [ALIGN_FIELD]: new Uint8Array(pad - 4) } : undefined;
    entries[name] = [data, { level: 0, mtime: new Date(2023, 3, 28, 0, 45), ...(extra ? { extra } : {}) }];
    offset = bare + pad + data.length;
  }
  return zipSync(entries);
}
