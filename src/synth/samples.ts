import { writeAzureJson } from '../io/index.js';
import { serializeLabelFile } from '../labels/index.js';
import type { GenerateOptions } from './generate.js';
import { generate } from './generate.js';

/**
 * The app's built-in samples: generated recordings (compact Azure Kinect JSON in camera space, with
 * their label files) and the real Kinect v2 gestures of the Labanotation Suite (MIT), listed in
 * public/samples/index.json in the shape src/app/open/sample-index.ts reads. `sampleFiles()` is pure (tests
 * compare it with the committed files); `writeSamples()` writes them (CLI: `decorum synth --samples`).
 */
export interface GeneratedSample {
  id: string;
  title: string;
  titles: Record<string, string>;
  description: string;
  options: GenerateOptions;
  default?: boolean;
}

/**
 * The demo samples carry the generator's default sensor noise, which is fitted to real Kinect v2 files
 * (src/synth/sensor.ts), without the hand-tip and thumb flicker (a store display would show it as
 * twitching fingers; the app's own smoothing is not what these files demonstrate).
 */
const SAMPLE_NOISE = { flicker: false } as const;

export const GENERATED_SAMPLES: readonly GeneratedSample[] = [
  {
    id: 'receptionist',
    title: 'Receptionist: bow, greeting, nose scratch, face touch',
    titles: { ja: '受付: お辞儀・挨拶・鼻をかく・顔に触れる' },
    description:
      'Generated, 40 s: idle, a 30-degree bow, a greeting wave, a right-hand nose scratch (about 12-16 s), idle, a face touch, idle. Light Kinect-like noise. Labels mark the inappropriate spans.',
    options: {
      scenario: 'receptionist',
      seconds: 40,
      seed: 1,
      noise: SAMPLE_NOISE,
      distance: 2.2,
      yaw: 12,
      height: 1.68,
      cameraHeight: 1.2,
    },
    default: true,
  },
  {
    id: 'nose-scratch-left',
    title: "Nose scratching with the left hand (the paper's case)",
    titles: { ja: '左手で鼻をかく（論文の例）' },
    description:
      "Generated, 20 s: left-hand nose scratches between idle and polite gestures, as in the paper's test input.",
    options: {
      scenario: 'nose-scratch',
      seconds: 20,
      seed: 7,
      noise: SAMPLE_NOISE,
      hand: 'left',
      distance: 2.6,
      yaw: -8,
      cameraHeight: 1.3,
    },
  },
  {
    id: 'cross-legs',
    title: 'Crossing the legs while standing',
    titles: { ja: '立ったまま足を組む' },
    description: 'Generated, 20 s: standing with the legs crossed, between idle periods and polite gestures.',
    options: {
      scenario: 'cross-legs',
      seconds: 20,
      seed: 11,
      noise: SAMPLE_NOISE,
      distance: 2.8,
      yaw: 20,
      cameraHeight: 1.0,
    },
  },
];

/** The real recordings in public/samples/labanotation (see SOURCE.md there). */
export const LABANOTATION_SAMPLES: readonly { file: string; title: string; titleJa: string }[] = [
  { file: 'Ges01_wavehand.csv', title: 'Real Kinect v2: greeting hand wave', titleJa: '実データ: 手を振る' },
  { file: 'Ges02_balancinghands.csv', title: 'Real Kinect v2: balancing hands', titleJa: '実データ: 両手でバランス' },
  {
    file: 'Ges03_drawlines.csv',
    title: 'Real Kinect v2: drawing lines in the air',
    titleJa: '実データ: 空中に線を描く',
  },
  { file: 'Ges04_comehere.csv', title: 'Real Kinect v2: beckoning "come here"', titleJa: '実データ: 手招き' },
  { file: 'Ges05_demopoint.csv', title: 'Real Kinect v2: pointing / presenting', titleJa: '実データ: 指し示す' },
  { file: 'Ges06_chickenwing.csv', title: 'Real Kinect v2: "chicken wing" arm gesture', titleJa: '実データ: 腕の動き' },
  {
    file: 'KinectReader_sample_joints.csv',
    title: 'Real Kinect v2: KinectReader sample capture',
    titleJa: '実データ: KinectReader サンプル',
  },
];

const LICENCE = {
  licence: 'MIT',
  copyright: 'Copyright (c) Microsoft Corporation',
  licenceFile: 'labanotation/LICENSE_MIT.txt',
  source: 'microsoft/LabanotationSuite at c135c9016783444b112083aad3dd63e851b9f8fe (labanotation/SOURCE.md)',
};

export interface SampleFile {
  /** Relative to public/samples. */
  path: string;
  text: string;
}

/** Every generated sample file and the index, as text (deterministic). */
export function sampleFiles(): SampleFile[] {
  const files: SampleFile[] = [];
  const entries: Record<string, unknown>[] = [];
  for (const s of GENERATED_SAMPLES) {
    // Camera space, as a sensor wrote it; compact to keep the app's download small.
    const { recording, labels } = generate({ ...s.options, view: 'sensor' });
    const file = `generated/${s.id}.json`;
    const labelFile = `generated/${s.id}.labels.json`;
    let text = '';
    for (const chunk of writeAzureJson(recording, { pretty: false })) text += chunk;
    files.push({ path: file, text: text + '\n' }, { path: labelFile, text: serializeLabelFile(labels) });
    entries.push({
      id: s.id,
      title: s.title,
      titles: s.titles,
      file,
      labels: labelFile,
      description: s.description,
      group: 'generated',
      ...(s.default ? { default: true } : {}),
      generator: s.options,
      frames: recording.frameCount,
    });
  }
  for (const r of LABANOTATION_SAMPLES) {
    entries.push({
      id:
        'labanotation-' +
        r.file
          .replace(/\.csv$/, '')
          .toLowerCase()
          .replace(/[^a-z0-9]+/g, '-'),
      title: r.title,
      titles: { ja: r.titleJa },
      file: `labanotation/${r.file}`,
      description:
        'A real Kinect v2 recording of an appropriate gesture (KinectReader CSV), from the Labanotation Suite.',
      group: 'real',
      ...LICENCE,
    });
  }
  files.push({ path: 'index.json', text: JSON.stringify({ version: 1, samples: entries }, null, 2) + '\n' });
  return files;
}
