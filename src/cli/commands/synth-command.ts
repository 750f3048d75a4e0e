import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { flagNumber, flagString, parseArgs, UsageError } from '../args.js';
import type { Command } from './command.js';
import { writeTextFile } from '../../io/node/write-text-file.js';
import { writeAzureJson, writerFor, WRITERS } from '../../io/index.js';
import { serializeLabelFile } from '../../labels/index.js';
import { generate, type GenerateOptions, SCENARIOS } from '../../synth/index.js';
import { writeSamples } from '../../synth/node/write-samples.js';

export const synth: Command = {
  name: 'synth',
  summary: 'generate a synthetic recording of a scenario, with its label file',
  help: `decorum synth --scenario <name> [--seconds N] [--seed S] -o <rec.json> [options]
decorum synth --list
decorum synth --samples [dir]

Generates a performer doing a scenario of a receptionist's day (see --list) and writes it as an Azure
Kinect offline_processor JSON recording in camera space (or .csv / .bvh by extension), plus the labels
beside it: rec.json -> rec.labels.json (frames in [start, end), per body part, annotator "synth").
The same options and seed always give the same bytes.

  --seconds N         length (default 30)
  --seed S            whole number (default 1): performer, camera, motion and noise all follow it
  --hand left|right   hand for one-handed behaviours (default: mostly the dominant one)
  --height M          performer height in metres (default: drawn from 1.50-1.95)
  --distance M        distance from the camera (default: drawn from 1.5-3.5)
  --yaw DEG           performer's turn away from the camera (default: drawn from +-35)
  --camera-height M   lens height (default: drawn from 0.9-1.6)
  --camera-tilt DEG   camera pitch down (default: aimed at the chest)
  --no-noise          exact motion: no jitter, inferred joints, flicker or dropouts
  --compact           one-line JSON (about 5x smaller than offline_processor's indented layout)
  --force             replace existing files
--samples writes the app's built-in samples and public/samples/index.json (default dir public/samples).
Prints one JSON line: the files written, frames, labelled frames and the behaviours placed.`,
  async run(argv) {
    const args = parseArgs(argv, {
      values: [
        'scenario',
        'seconds',
        'seed',
        'output',
        'hand',
        'height',
        'distance',
        'yaw',
        'camera-height',
        'camera-tilt',
      ],
      booleans: ['list', 'samples', 'no-noise', 'compact', 'force'],
      aliases: { o: 'output', s: 'scenario' },
    });
    if (args.flags.has('list')) {
      const lines = SCENARIOS.map((s) => {
        const kind = s.appropriate ? 'appropriate  ' : 'inappropriate';
        const parts = s.parts.length ? ` [labels: ${s.parts.join(', ')}]` : '';
        return `${s.name.padEnd(14)} ${kind} ${s.description}${parts}\n`;
      });
      process.stdout.write(lines.join(''));
      return 0;
    }
    if (args.flags.has('samples')) {
      if (args.positional.length > 1) throw new UsageError('--samples takes at most one directory');
      const files = await writeSamples(args.positional[0] ?? 'public/samples');
      process.stdout.write(JSON.stringify({ wrote: files }) + '\n');
      return 0;
    }
    if (args.positional.length) throw new UsageError(`unexpected argument "${args.positional[0]}" (see --help)`);
    const scenario = flagString(args, 'scenario');
    if (!scenario) throw new UsageError('synth needs --scenario <name> (see --list)');
    const output = flagString(args, 'output');
    if (!output) throw new UsageError('synth needs -o <rec.json>');
    const writer = writerFor(output);
    if (!writer)
      throw new UsageError(
        `cannot write "${output}": the extension must be one of ${Object.keys(WRITERS)
          .map((e) => '.' + e)
          .join(', ')}`,
      );
    const labelsPath = output.replace(/\.[a-z0-9]+$/i, '') + '.labels.json';
    for (const p of [output, labelsPath]) {
      if (existsSync(p) && !args.flags.has('force')) throw new UsageError(`"${p}" exists (use --force to replace it)`);
    }
    const hand = flagString(args, 'hand');
    if (hand !== undefined && hand !== 'left' && hand !== 'right')
      throw new UsageError(`--hand must be left or right, got "${hand}"`);
    const seed = flagNumber(args, 'seed', 1)!;
    if (!Number.isSafeInteger(seed) || seed < 0)
      throw new UsageError(`--seed must be a whole number >= 0, got "${flagString(args, 'seed')}"`);
    const opts: GenerateOptions = {
      scenario,
      seconds: flagNumber(args, 'seconds', 30)!,
      seed,
      // The file is what the camera saw: readers turn camera space into the world themselves.
      view: 'sensor',
      noise: !args.flags.has('no-noise'),
    };
    if (hand) opts.hand = hand;
    const num = (flag: string, key: 'height' | 'distance' | 'yaw' | 'cameraHeight' | 'cameraTilt') => {
      const v = flagNumber(args, flag);
      if (v !== undefined) opts[key] = v;
    };
    num('height', 'height');
    num('distance', 'distance');
    num('yaw', 'yaw');
    num('camera-height', 'cameraHeight');
    num('camera-tilt', 'cameraTilt');

    const { recording, labels, truth } = generate(opts);
    const chunks = output.toLowerCase().endsWith('.json')
      ? writeAzureJson(recording, { pretty: !args.flags.has('compact') })
      : writer.write(recording);
    await writeTextFile(output, chunks);
    await writeTextFile(labelsPath, [serializeLabelFile(labels)]);
    let labelled = 0;
    const mask = new Uint8Array(labels.frameCount);
    for (const s of labels.segments) mask.fill(1, s.start, s.end);
    for (const m of mask) labelled += m;
    process.stdout.write(
      JSON.stringify({
        recording: resolve(output),
        labels: resolve(labelsPath),
        scenario,
        seed,
        frames: recording.frameCount,
        labelledFrames: labelled,
        framesWithoutBody: recording.present.reduce((a, p) => a + (p ? 0 : 1), 0),
        height: Math.round(truth.performer.height * 1000) / 1000,
        distance: Math.round(truth.placement.distance * 1000) / 1000,
        behaviours: truth.events.map((e) => ({ kind: e.kind, note: e.note, frames: [e.startFrame, e.endFrame] })),
      }) + '\n',
    );
    return 0;
  },
};
