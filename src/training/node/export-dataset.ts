/*
 * Builds the training data for models/train/*.py: every recording of the plan (dataset-plan.ts) is
 * converted with encodePose (recording-features.ts) and written per split as flat little-endian float32
 * files plus a JSON manifest (shapes, sources, seeds, frame counts, sha256). Python reads only these, so
 * all skeleton maths stays in TypeScript.
 *
 *   npx tsx src/training/node/export-dataset.ts --out models/build/data [--quick]
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  CONTACT_CHANNELS,
  CONTACT_CHANNELS_DESCRIPTION,
  CONTACT_KINDS,
  CONTACT_SCORED_WITH,
  contactChannelRows,
  FEATURE_SIZE,
  JOINT_COUNT,
  JOINT_NAMES,
  PART_COUNT,
  PART_NAMES,
} from '../../core/index.js';
import type { FlatFileEntry } from './flat-file.js';
import { writeFlatFloat32 } from './flat-file.js';
import type { DatasetItem, LoadedItem } from '../dataset-plan.js';
import { BEHAVIOUR_KINDS, IDLE_SCENARIOS, SPLITS, loadItem, planDataset } from '../dataset-plan.js';
import type { Split } from '../labanotation.js';
import { readLabanotation } from './labanotation-files.js';

export const MANIFEST_VERSION = 1;

export interface ManifestRecording extends Omit<DatasetItem, 'split'> {
  /** First row of this recording in the split's arrays. */
  start: number;
  frames: number;
  trackedFrames: number;
  inappropriateFrames: number;
}

export interface SplitManifest {
  frames: number;
  features: FlatFileEntry;
  /** frames x 6: 1 where the body part is labelled inappropriate. */
  parts: FlatFileEntry;
  /** frames: 1 where a body was tracked (untracked rows repeat the last tracked pose). */
  tracked: FlatFileEntry;
  /** frames x 75: the same motion without sensor noise (synthetic; real recordings: as tracked). */
  clean: FlatFileEntry;
  /** frames x contact.channels: the contact channels (src/core/features/contact-channels.ts) of the
   * `features` rows, the reliability model's second input, computed by the same function the runtime uses. */
  proximity: FlatFileEntry;
  /** frames: index into behaviourKinds of the behaviour moving the body, -1 where only idle motion runs. */
  activity: FlatFileEntry;
  recordings: ManifestRecording[];
}

export interface DatasetManifest {
  version: number;
  quick: boolean;
  fps: number;
  featureSize: number;
  jointNames: readonly string[];
  partNames: readonly string[];
  generator: string;
  behaviourKinds: readonly string[];
  idleScenarios: readonly string[];
  /** What the `proximity` channels are, so that Python builds the graph's scoring and the card from
   * TypeScript's facts rather than its own copy: per channel, the joint it scores and its kind. */
  contact: { channels: number; scoredWith: readonly string[]; kinds: readonly string[]; description: string };
  splits: Record<Split, SplitManifest>;
}

export async function exportDataset(
  outDir: string,
  opts: { quick: boolean; log?: (s: string) => void },
): Promise<DatasetManifest> {
  mkdirSync(outDir, { recursive: true });
  const plan = planDataset(opts.quick);
  const splits = {} as Record<Split, SplitManifest>;
  for (const split of SPLITS) {
    const items = plan.filter((i) => i.split === split);
    const loaded: LoadedItem[] = [];
    for (const item of items) loaded.push(await loadItem(item, readLabanotation));
    const frames = loaded.reduce((a, l) => a + l.rows.frames, 0);
    const features = new Float32Array(frames * FEATURE_SIZE);
    const parts = new Float32Array(frames * PART_COUNT);
    const tracked = new Float32Array(frames);
    const measured = new Uint8Array(frames * JOINT_COUNT);
    const clean = new Float32Array(frames * FEATURE_SIZE);
    const activity = new Float32Array(frames);
    const recordings: ManifestRecording[] = [];
    let at = 0;
    loaded.forEach((l, k) => {
      const { split: _s, ...item } = items[k]!;
      const n = l.rows.frames;
      features.set(l.rows.features, at * FEATURE_SIZE);
      measured.set(l.rows.measured, at * JOINT_COUNT);
      parts.set(l.parts, at * PART_COUNT);
      clean.set(l.clean, at * FEATURE_SIZE);
      activity.set(l.activity, at);
      let trackedFrames = 0;
      let bad = 0;
      for (let f = 0; f < n; f++) {
        tracked[at + f] = l.rows.tracked[f]!;
        trackedFrames += l.rows.tracked[f]!;
        let any = 0;
        for (let p = 0; p < PART_COUNT; p++) any |= l.parts[f * PART_COUNT + p]!;
        bad += any;
      }
      recordings.push({ ...item, start: at, frames: n, trackedFrames, inappropriateFrames: bad });
      at += n;
    });
    splits[split] = {
      frames,
      features: writeFlatFloat32(outDir, `${split}.features.f32`, features, [frames, FEATURE_SIZE]),
      parts: writeFlatFloat32(outDir, `${split}.parts.f32`, parts, [frames, PART_COUNT]),
      tracked: writeFlatFloat32(outDir, `${split}.tracked.f32`, tracked, [frames]),
      clean: writeFlatFloat32(outDir, `${split}.clean.f32`, clean, [frames, FEATURE_SIZE]),
      proximity: writeFlatFloat32(
        outDir,
        `${split}.proximity.f32`,
        contactChannelRows(features, frames, CONTACT_CHANNELS, measured),
        [frames, CONTACT_CHANNELS],
      ),
      activity: writeFlatFloat32(outDir, `${split}.activity.f32`, activity, [frames]),
      recordings,
    };
    opts.log?.(`${split}: ${recordings.length} recordings, ${frames} frames`);
  }
  const manifest: DatasetManifest = {
    version: MANIFEST_VERSION,
    quick: opts.quick,
    fps: 30,
    featureSize: FEATURE_SIZE,
    jointNames: JOINT_NAMES,
    partNames: PART_NAMES,
    generator: 'src/synth/generate.ts',
    behaviourKinds: BEHAVIOUR_KINDS,
    idleScenarios: IDLE_SCENARIOS,
    contact: {
      channels: CONTACT_CHANNELS,
      scoredWith: CONTACT_SCORED_WITH.map((j) => JOINT_NAMES[j]!),
      kinds: CONTACT_KINDS,
      description: CONTACT_CHANNELS_DESCRIPTION,
    },
    splits,
  };
  writeFileSync(join(outDir, 'manifest.json'), JSON.stringify(manifest, null, 1) + '\n');
  return manifest;
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const args = process.argv.slice(2);
  const outAt = args.indexOf('--out');
  const out = outAt >= 0 ? args[outAt + 1] : undefined;
  if (!out) {
    console.error('usage: tsx src/training/node/export-dataset.ts --out <dir> [--quick]');
    process.exit(2);
  }
  await exportDataset(out, { quick: args.includes('--quick'), log: (s) => console.log(s) });
}
