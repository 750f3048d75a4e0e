import {
  type BoneFrames,
  encodePose,
  FEATURE_SIZE,
  J,
  JOINT_COUNT,
  type Quat,
  type Recording,
  rotate,
  type Vec3,
} from '../core/index.js';
import {
  AZURE_FOR_JOINT,
  AZURE_JOINT_COUNT,
  AZURE_JOINT_NAMES,
  AZURE_PARENT,
  confidenceLevel,
  MM,
} from './azure-joints.js';
import { PRIMARY_CHILD } from './skeleton-chains.js';

export interface AzureWriteOptions {
  /** Indent with 4 spaces like offline_processor (nlohmann setw(4)); default true. */
  pretty?: boolean;
  /** Write numbers as nlohmann does (float32 values printed as doubles, ~17 digits) instead of
   * 0.001 mm / 1e-6; only the benchmark wants the size of a real file. */
  fullPrecision?: boolean;
}

/**
 * A Recording as Azure Kinect offline_processor JSON, as a sequence of text chunks (header, one per
 * frame, footer) so a long recording is written without building the document.
 *
 * - Positions: our 25 joints back to camera space (mm, +Y down, +Z away). The 7 Azure joints Kinect v2
 *   lacks are placed, not measured, so the file has the SDK's shape: clavicles a quarter of the way
 *   from NECK to each shoulder, nose/eyes/ears at fixed offsets in the head bone's frame.
 * - joint_orientations ([w,x,y,z], camera space): derived from our bone frames (encodePose), not the
 *   SDK's per-joint axis convention: PELVIS gets the body frame, every other joint the frame of the bone
 *   leaving it along its chain (a leaf: the bone ending at it), clavicles the SpineShoulder->Shoulder
 *   bone, face points the head bone. No joint is left at identity except in a degenerate pose.
 * - confidence_level is written only when some joint's confidence is below 1 (the official tool writes
 *   none), as 2 (>= 0.75), 1 (>= 0.25) or 0.
 * - Frames without a body have num_bodies 0 and an empty bodies array, as the tool writes them.
 */
export function* writeAzureJson(rec: Recording, options: AzureWriteOptions = {}): Generator<string> {
  const withConfidence = rec.confidence.some((c) => c < 1);
  const features = new Float64Array(FEATURE_SIZE);
  const F: BoneFrames = new Array<Quat>(JOINT_COUNT);
  yield* writeAzureJsonFrames(
    {
      frameCount: rec.frameCount,
      timestamps: rec.timestamps,
      bodyId: /^\d{1,9}$/.test(rec.info.bodyChosen ?? '') ? Number(rec.info.bodyChosen) : 1,
      sdkVersion: `none (written by Decorum from ${rec.info.format})`,
      source: rec.info.source ?? '',
      body(i) {
        if (rec.present[i] !== 1) return null;
        const pos = rec.positions.subarray(i * JOINT_COUNT * 3, (i + 1) * JOINT_COUNT * 3);
        encodePose(pos, features, F);
        const { positions, orientations } = azureJoints(pos, F);
        let levels: number[] | null = null;
        if (withConfidence) {
          levels = new Array<number>(AZURE_JOINT_COUNT).fill(confidenceLevel(1));
          for (let j = 0; j < JOINT_COUNT; j++)
            levels[AZURE_FOR_JOINT[j]!] = confidenceLevel(rec.confidence[i * JOINT_COUNT + j]!);
        }
        return { positions, orientations, levels };
      },
    },
    options,
  );
}

/** One body in one frame, for writeAzureJsonFrames: the 32 Azure joints in world metres and world rotations. */
export interface AzureBody {
  positions: readonly Vec3[];
  orientations: readonly Quat[];
  /** confidence_level (0..3) per joint, or null to write none (as the official tool). */
  levels: readonly number[] | null;
}

/** What writeAzureJsonFrames writes: any source of 32-joint bodies, one body (or none) per frame. */
export interface AzureFrames {
  frameCount: number;
  /** Seconds, per frame. */
  timestamps: ArrayLike<number>;
  bodyId: number;
  /** Written as k4abt_sdk_version. */
  sdkVersion: string;
  /** Written as source_file. */
  source: string;
  /** Frame i's body, or null for num_bodies 0. Called once per frame, in order. */
  body(i: number): AzureBody | null;
}

/**
 * The offline_processor document for bodies given joint by joint (writeAzureJson's shape and number
 * formatting, without its placement of the 7 joints Kinect v2 lacks): for a source whose own 32 points
 * are known, e.g. src/io/source-views/azure-view.ts.
 */
export function* writeAzureJsonFrames(input: AzureFrames, options: AzureWriteOptions = {}): Generator<string> {
  const pretty = options.pretty ?? true;
  const num = options.fullPrecision ? (v: number) => Math.fround(v) : (v: number) => Math.round(v * 1e3) / 1e3;
  const unit = options.fullPrecision ? (v: number) => Math.fround(v) : (v: number) => Math.round(v * 1e6) / 1e6;

  const top = {
    bone_list: AZURE_PARENT.flatMap((p, c) => (p >= 0 ? [[AZURE_JOINT_NAMES[p], AZURE_JOINT_NAMES[c]]] : [])),
    frames: 0,
    joint_names: AZURE_JOINT_NAMES,
    k4abt_sdk_version: input.sdkVersion,
    source_file: input.source,
  };
  // Everything but the frames comes from JSON.stringify; the frames array is spliced in at its key.
  const marker = pretty ? '"frames": 0' : '"frames":0';
  const [head, tail] = (pretty ? JSON.stringify(top, null, 4) : JSON.stringify(top)).split(marker);
  yield head + marker.replace('0', '[');

  for (let i = 0; i < input.frameCount; i++) {
    const b = input.body(i);
    const frame: Record<string, unknown> = {
      bodies: [] as unknown[],
      frame_id: i,
      num_bodies: b ? 1 : 0,
      timestamp_usec: Math.round(input.timestamps[i]! * 1e6),
    };
    if (b) {
      const body: Record<string, unknown> = { body_id: input.bodyId };
      if (b.levels) body.confidence_level = [...b.levels];
      // Camera space is a half turn about X from world: (x, y, z) -> (x, -y, -z), and a rotation q
      // becomes (qx, -qy, -qz, qw) there.
      body.joint_orientations = b.orientations.map((q) =>
        [unit(q[3]), unit(q[0]), unit(-q[1]), unit(-q[2])].map(noNegZero),
      );
      body.joint_positions = b.positions.map((p) => [num(p[0] * MM), num(-p[1] * MM), num(-p[2] * MM)].map(noNegZero));
      (frame.bodies as unknown[]).push(body);
    }
    const text = pretty ? JSON.stringify(frame, null, 4).replace(/\n/g, '\n        ') : JSON.stringify(frame);
    yield (i > 0 ? ',' : '') + (pretty ? '\n        ' : '') + text;
  }
  yield (input.frameCount > 0 && pretty ? '\n    ]' : ']') + tail;
}

/**
 * The 32 Azure joints of one pose (world metres) and their world orientations, as writeAzureJson places
 * them (F: the pose's bone frames from encodePose).
 */
export function azureJoints(pos: ArrayLike<number>, F: BoneFrames): { positions: Vec3[]; orientations: Quat[] } {
  const at = (j: number): Vec3 => [pos[j * 3]!, pos[j * 3 + 1]!, pos[j * 3 + 2]!];
  const positions = new Array<Vec3>(AZURE_JOINT_COUNT);
  const orientations = new Array<Quat>(AZURE_JOINT_COUNT);
  for (let j = 0; j < JOINT_COUNT; j++) {
    const a = AZURE_FOR_JOINT[j]!;
    positions[a] = at(j);
    const c = PRIMARY_CHILD[j]!;
    orientations[a] = j === J.SpineBase ? F[J.SpineBase]! : F[c >= 0 ? c : j]!;
  }
  const neck = at(J.Neck);
  const head = at(J.Head);
  const Fh = F[J.Head]!;
  const place = (name: (typeof AZURE_JOINT_NAMES)[number], p: Vec3, q: Quat): void => {
    const a = AZURE_JOINT_NAMES.indexOf(name);
    positions[a] = p;
    orientations[a] = q;
  };
  const lerp = (a: Vec3, b: Vec3, t: number): Vec3 => [
    a[0] + (b[0] - a[0]) * t,
    a[1] + (b[1] - a[1]) * t,
    a[2] + (b[2] - a[2]) * t,
  ];
  const inHead = (x: number, y: number, z: number): Vec3 => {
    const d = rotate(Fh, [x, y, z]);
    return [head[0] + d[0], head[1] + d[1], head[2] + d[2]];
  };
  place('CLAVICLE_LEFT', lerp(neck, at(J.ShoulderLeft), 0.25), F[J.ShoulderLeft]!);
  place('CLAVICLE_RIGHT', lerp(neck, at(J.ShoulderRight), 0.25), F[J.ShoulderRight]!);
  // Head bone frame: x = the performer's left, y = up the head, z = forward.
  place('NOSE', inHead(0, 0, 0.1), Fh);
  place('EYE_LEFT', inHead(0.032, 0.035, 0.085), Fh);
  place('EYE_RIGHT', inHead(-0.032, 0.035, 0.085), Fh);
  place('EAR_LEFT', inHead(0.075, 0.01, 0), Fh);
  place('EAR_RIGHT', inHead(-0.075, 0.01, 0), Fh);
  return { positions, orientations };
}

const noNegZero = (v: number): number => (v === 0 ? 0 : v);

/** Joins the chunks of a writer (tests, small files). */
export function collectText(chunks: Iterable<string>): string {
  let s = '';
  for (const c of chunks) s += c;
  return s;
}
