import { JOINT_COUNT, MIRROR, type PartName, type Recording } from '../core/index.js';
import { emptyLabelFile, type LabelFile, partMask } from '../labels/index.js';
import { BEHAVIOURS, generate, SCENARIOS, type SynthResult } from '../synth/index.js';
import type { FeatureRows } from './recording-features.js';
import { featuresOfPositions, recordingFeatures } from './recording-features.js';
import { liftHips } from './skeleton-variety.js';
import type { Split } from './labanotation.js';
import { asSource, type SourceView } from '../io/index.js';
import { LABANOTATION_SPLIT, type ReadRealRecording } from './labanotation.js';

/**
 * What the models learn from, with fixed seeds. Splits never share a generator seed, a body height band
 * or a real recording: heights are drawn from interleaved 1 cm bins (train: bins 0-2 of every 5, validation:
 * bin 3, test: bin 4), and every seed's body proportions, speed, camera and noise stream differ anyway.
 */
export const SPLITS: readonly Split[] = ['train', 'validation', 'test'];

export interface DatasetItem {
  name: string;
  split: Split;
  source: 'synth' | 'labanotation';
  scenario: string;
  /** True when the scenario contains no inappropriate behaviour at all. */
  appropriate: boolean;
  seed?: number;
  seconds?: number;
  /** Performer height (synthetic), metres. */
  height?: number;
  /** 'sensor': camera-centred as the readers deliver real files; 'room': floor-aligned. */
  view?: 'sensor' | 'room';
  /** Sensor jitter scale (1 = the generator's Kinect-like default). */
  jitter?: number;
  /** Gesture amplitude (the generator draws 0.75-1.2 when absent). */
  amplitude?: number;
  /** Left-right mirror image of the generated recording (training variety). */
  mirror?: boolean;
  /** Hips lifted by this share of their drop below SpineBase (skeleton-variety.ts; training variety). */
  hipLift?: number;
  /** Hips moved this many metres towards the body's front (skeleton-variety.ts; training variety). */
  hipForward?: number;
  /**
   * Re-expressed as this source would have produced it (src/io/source-views: its joint definition, its
   * placed joints, the webcam's landmark depth noise), so training and calibration see every source we read.
   */
  as?: SourceView;
  file?: string;
}

export interface LoadedItem {
  recording: Recording;
  /** The generator's labels (none for the real, all-appropriate recordings). */
  labels: LabelFile;
  rows: FeatureRows;
  /** Noise-free features (synthetic; the real recordings' own features otherwise). */
  clean: Float32Array;
  /** frames * 6, 1 where the part is labelled inappropriate. */
  parts: Uint8Array;
  /** Per frame: index into BEHAVIOUR_KINDS of the behaviour moving the body, -1 for idle only. */
  activity: Int16Array;
}

export const APPROPRIATE_SCENARIOS = SCENARIOS.filter((s) => s.appropriate).map((s) => s.name);
export const INAPPROPRIATE_SCENARIOS = BEHAVIOURS.filter((b) => !b.appropriate).map((b) => b.name);
export const BEHAVIOUR_KINDS = BEHAVIOURS.map((b) => b.name);
/** Segments cut from these (or from idle stretches of any scenario) may play when nobody is tracked. */
export const IDLE_SCENARIOS = ['idle'];

const SPLIT_BASE: Record<Split, number> = { train: 100_000, validation: 200_000, test: 300_000 };
const HEIGHT_BINS: Record<Split, number[]> = { train: [0, 1, 2], validation: [3], test: [4] };
/** Sensor noise (1 = as measured on real Kinect v2; more for noisier sensors such as a webcam). */
const JITTERS = [0.7, 1, 1.5, 1, 3, 6];
/** Training widens the gestures' size beyond the generator's default range (real gestures are bigger). */
const AMPLITUDES = [0.7, 0.95, 1.2, 1.45, 1.7];
/** Shares of the hip drop removed (0 = the generator's rig; about 1 = real Kinect v2 hips). */
const HIP_LIFTS = [0, 0.5, 0.8, 1, 1.15, 0.3, 1.3];
/** Metres (0 = the generator's rig; about 0.033 = real Kinect v2). Its own period, so lift and shift mix. */
const HIP_FORWARDS = [0, 0.035, 0.02, 0.045, 0.01, 0.03, 0.05, 0.025];
/** Sources a training recording is re-expressed as (null: as generated, a Kinect-like sensor). Its own
 * period (7), so it mixes with the noise, amplitude and hip varieties. Azure and Kinect v2 are left out:
 * after the joint definition they read back as the input. */
const TRAIN_VIEWS: readonly (SourceView | null)[] = [null, 'webcam', null, 'bvh', null, 'kinect1', 'webcam'];
/** Every real training and validation recording is also used as these sources would have seen it. */
export const REAL_VIEWS: readonly SourceView[] = ['webcam', 'bvh', 'kinect1'];

function height(split: Split, k: number): number {
  const bins = HEIGHT_BINS[split];
  const bin = Math.floor(k / bins.length) % 9; // 9 bands of 5 cm: 1.50 .. 1.95 m
  return Math.round((1.5 + bin * 0.05 + bins[k % bins.length]! * 0.01 + 0.005) * 1000) / 1000;
}

export function planDataset(quick: boolean): DatasetItem[] {
  const items: DatasetItem[] = [];
  const counters: Record<Split, number> = { train: 0, validation: 0, test: 0 };
  const add = (
    split: Split,
    scenario: string,
    seconds: number,
    copies: number,
    opts: { varied?: boolean; mirror?: boolean; as?: SourceView } = {},
  ): void => {
    const appropriate = SCENARIOS.find((s) => s.name === scenario)!.appropriate;
    for (let c = 0; c < copies; c++) {
      const k = counters[split]++;
      const seed = SPLIT_BASE[split] + k;
      // training varies the view and the noise; validation and test use what the readers deliver
      const view = opts.varied && k % 3 === 2 ? 'room' : 'sensor';
      const jitter = opts.varied ? JITTERS[k % JITTERS.length]! : 1;
      const item: DatasetItem = {
        name: `synth/${split}/${scenario}/${seed}`,
        split,
        source: 'synth',
        scenario,
        appropriate,
        seed,
        seconds,
        height: height(split, k),
        view,
        jitter,
      };
      if (opts.as) {
        item.as = opts.as;
        item.name += `/as-${opts.as}`;
      }
      if (opts.varied) {
        item.amplitude = AMPLITUDES[k % AMPLITUDES.length]!;
        item.hipLift = HIP_LIFTS[k % HIP_LIFTS.length]!;
        item.hipForward = HIP_FORWARDS[k % HIP_FORWARDS.length]!;
        const as = TRAIN_VIEWS[k % TRAIN_VIEWS.length];
        if (as) {
          item.as = as;
          item.name += `/as-${as}`;
        }
      }
      items.push(item);
      if (opts.mirror) items.push({ ...item, name: `${item.name}/mirror`, mirror: true });
    }
  };
  if (quick) {
    for (const s of ['idle', 'bow-30', 'wave', 'talk']) add('train', s, 20, 1, { varied: true, mirror: s === 'wave' });
    for (const s of ['idle', 'wave']) add('validation', s, 15, 1);
    add('validation', 'nose-scratch', 15, 1);
    add('test', 'nose-scratch', 15, 1);
    add('test', 'talk', 15, 1);
  } else {
    // Free gestures get three times the share: they carry most of the arm-pose variety real people show.
    for (const s of APPROPRIATE_SCENARIOS)
      add('train', s, 60, s === 'gesture' ? 18 : 6, { varied: true, mirror: true });
    add('train', 'day', 90, 6, { varied: true }); // its appropriate stretches only (the AE trains on appropriate windows)
    for (const s of APPROPRIATE_SCENARIOS) add('validation', s, 60, s === 'gesture' ? 4 : 2);
    for (const s of INAPPROPRIATE_SCENARIOS) add('validation', s, 60, 1);
    // two more of the paper's case, appended so no other seed moves: model choices rest on more than one scratch recording
    add('validation', 'nose-scratch', 60, 2);
    for (const s of APPROPRIATE_SCENARIOS) add('test', s, 60, s === 'gesture' ? 2 : 1);
    add('test', 'nose-scratch', 60, 6);
    for (const s of INAPPROPRIATE_SCENARIOS.filter((x) => x !== 'nose-scratch')) add('test', s, 60, 3);
    add('test', 'day', 120, 2);
  }
  for (const [file, split] of Object.entries(LABANOTATION_SPLIT)) {
    const item: DatasetItem = {
      name: `labanotation/${file}`,
      split,
      source: 'labanotation',
      scenario: 'labanotation',
      appropriate: true,
      file,
    };
    items.push(item);
    // mirror images double the real gestures for training and calibration (both arms); the test keeps the originals only
    if (split !== 'test') items.push({ ...item, name: `${item.name}/mirror`, mirror: true });
    // ... and so do the other sources' views of them (the test's views are measured in the card instead)
    if (split !== 'test' && !quick)
      for (const as of REAL_VIEWS) items.push({ ...item, name: `${item.name}/as-${as}`, as });
  }
  return items;
}

/** One planned recording, generated or (real ones) read with `readReal` (node/labanotation-files.ts). */
export async function loadItem(item: DatasetItem, readReal: ReadRealRecording): Promise<LoadedItem> {
  if (item.source === 'labanotation') {
    const read = readReal(item.file!);
    const mirrored = item.mirror ? mirrorRecording(read) : read;
    const recording = item.as ? await asSource(mirrored, item.as, SOURCE_VIEW_OPTIONS) : mirrored;
    const rows = recordingFeatures(recording);
    return {
      recording,
      labels: emptyLabelFile(rows.frames),
      rows,
      clean: rows.features,
      parts: new Uint8Array(rows.frames * 6),
      activity: new Int16Array(rows.frames).fill(-1),
    };
  }
  const generated = generate({
    scenario: item.scenario,
    seconds: item.seconds!,
    seed: item.seed!,
    height: item.height!,
    view: item.view!,
    noise: { jitter: item.jitter ?? 1 },
    ...(item.amplitude !== undefined ? { amplitude: item.amplitude } : {}),
  });
  const mirrored = item.mirror ? mirrorResult(generated) : generated;
  const lifted =
    item.hipLift || item.hipForward ? liftResult(mirrored, item.hipLift ?? 0, item.hipForward ?? 0) : mirrored;
  const { labels, truth } = lifted;
  const recording = item.as
    ? await asSource(lifted.recording, item.as, { ...SOURCE_VIEW_OPTIONS, seed: item.seed })
    : lifted.recording;
  const rows = recordingFeatures(recording);
  const activity = new Int16Array(rows.frames).fill(-1);
  for (const e of truth.events) {
    const kind = BEHAVIOUR_KINDS.indexOf(e.kind);
    for (let f = e.startFrame; f < e.endFrame; f++) activity[f] = kind;
  }
  return {
    recording,
    labels,
    rows,
    clean: featuresOfPositions(truth.clean, rows.frames),
    parts: partMask(labels),
    activity,
  };
}

/** The webcam view with its landmark depth noise on: a webcam's depth is its weakest axis. */
const SOURCE_VIEW_OPTIONS = { depthNoise: true } as const;

function liftResult(r: SynthResult, fraction: number, forward: number): SynthResult {
  const n = r.recording.frameCount;
  return {
    ...r,
    recording: { ...r.recording, positions: liftHips(r.recording.positions, n, fraction, forward) },
    truth: { ...r.truth, clean: liftHips(r.truth.clean, n, fraction, forward) },
  };
}

const MIRROR_PART: Record<string, PartName> = {
  left_arm: 'right_arm',
  right_arm: 'left_arm',
  left_leg: 'right_leg',
  right_leg: 'left_leg',
};

function mirrorPositions(p: Float32Array, frames: number): Float32Array {
  const out = new Float32Array(p.length);
  for (let f = 0; f < frames; f++) {
    for (let j = 0; j < JOINT_COUNT; j++) {
      const src = (f * JOINT_COUNT + MIRROR[j]!) * 3;
      const dst = (f * JOINT_COUNT + j) * 3;
      out[dst] = -p[src]!;
      out[dst + 1] = p[src + 1]!;
      out[dst + 2] = p[src + 2]!;
    }
  }
  return out;
}

/** Left-right mirror image of a recording: x negated, Left and Right joints swapped. */
export function mirrorRecording(rec: Recording): Recording {
  const n = rec.frameCount;
  const confidence = new Float32Array(rec.confidence.length);
  for (let f = 0; f < n; f++)
    for (let j = 0; j < JOINT_COUNT; j++)
      confidence[f * JOINT_COUNT + j] = rec.confidence[f * JOINT_COUNT + MIRROR[j]!]!;
  return {
    ...rec,
    positions: mirrorPositions(rec.positions, n),
    confidence,
    info: { ...rec.info, source: `${rec.info.source ?? ''}:mirror` },
  };
}

/** Left-right mirror image of a generated recording and its labels (parts swapped too). */
export function mirrorResult(r: SynthResult): SynthResult {
  const n = r.recording.frameCount;
  return {
    recording: mirrorRecording(r.recording),
    labels: {
      ...r.labels,
      segments: r.labels.segments.map((s) => ({
        ...s,
        ...(s.parts ? { parts: s.parts.map((p) => MIRROR_PART[p] ?? p) } : {}),
      })),
    },
    truth: { ...r.truth, clean: mirrorPositions(r.truth.clean, n) },
  };
}
