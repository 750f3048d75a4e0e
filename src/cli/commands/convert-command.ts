import { existsSync, realpathSync } from 'node:fs';
import { resolve } from 'node:path';
import type { ParsedArgs } from '../args.js';
import { flagString, parseArgs, UsageError } from '../args.js';
import type { Command } from './command.js';
import type { Recording } from '../../core/index.js';
import { readRecordingFile } from '../../io/node/read-recording-file.js';
import { writeTextFile } from '../../io/node/write-text-file.js';
import { asSource, isSourceView, SOURCE_VIEWS, type SourceView, writerFor, WRITERS } from '../../io/index.js';
import { composeRecording, type Method, METHODS, validateSettings } from '../../pipeline/index.js';
import { loadCliModels, threadsFor } from './score-command.js';

export const convert: Command = {
  name: 'convert',
  summary: 'convert a recording to Azure Kinect JSON, BVH or KinectReader CSV',
  help: `decorum convert <file> -o <out.json|out.bvh|out.csv> [--force]
                  [--as webcam|azure|kinect2|bvh|kinect1] [--depth-noise m]
                  [--motion input|composed] [--method proposed|baseline|both] [--models dir]

Reads any recording \`decorum inspect\` reads and writes it, as the canonical 30 fps 25-joint skeleton,
in the format of the output's extension:
  .json  Azure Kinect offline_processor JSON (32 joints; the 7 Kinect v2 lacks are placed)
  .bvh   BVH for Blender / Maya (centimetres, our joint names, rotations from the pose features)
  .csv   KinectReader CSV (Kinect v2)
An existing output is not replaced unless --force is given; the output is written to a temporary file
and renamed, so a failed write leaves nothing half-written.
--as re-expresses the recording as another source would have produced it (before --motion composed),
then writes it (any of the extensions above), e.g. \`convert rec.csv --as webcam -o rec-webcam.json\` (src/io/source-views/):
  webcam   BlazePose's 33 world landmarks made from the skeleton, mapped back as the live view does
  azure    Azure Kinect Body Tracking's own 32 points (SPINE_CHEST at mid chest, ...), read back
  kinect2  KinectReader CSV (Kinect v2), read back
  bvh      an optical mocap rig's BVH (curved spine, neck joint, no finger joints, rigid bones), read back
  kinect1  Kinect v1's 20 joints, converted to Azure JSON as a converter would (filled joints LOW)
--depth-noise m (with --as webcam): Gaussian landmark noise, m metres sd along the camera's depth axis
(a fifth of it across the image); seeded, so the same every run.
--motion composed writes the pipeline's corrected motion instead of the input (unsuitable parts replaced
by library motion, idle motion where nobody was tracked; FK with the recording's median bone lengths),
flagged by --method (default proposed) with the committed models (or those in --models).
Exit 0 on success, 2 with a one-line error on stderr for a bad file or bad usage.`,
  async run(argv) {
    const args = parseArgs(argv, {
      values: ['output', 'motion', 'method', 'models', 'as', 'depth-noise'],
      booleans: ['force'],
      aliases: { o: 'output' },
    });
    const motion = flagString(args, 'motion') ?? 'input';
    if (motion !== 'input' && motion !== 'composed')
      throw new UsageError(`--motion must be input or composed, got "${motion}"`);
    const method = flagString(args, 'method') ?? 'proposed';
    if (!METHODS.includes(method as Method))
      throw new UsageError(`--method must be one of ${METHODS.join(', ')}, got "${method}"`);
    const view = sourceViewFlag(args);
    const depthNoise = depthNoiseFlag(args, view);
    if (args.positional.length !== 1) throw new UsageError('convert takes exactly one input file (see --help)');
    const input = args.positional[0]!;
    const output = flagString(args, 'output');
    if (!output) throw new UsageError('convert needs -o <out.json|out.bvh|out.csv>');
    if (!writerFor(output))
      throw new UsageError(
        `cannot write "${output}": the extension must be one of ${Object.keys(WRITERS)
          .map((e) => '.' + e)
          .join(', ')}`,
      );
    if (existsSync(output)) {
      if (existsSync(input) && realpathSync(output) === realpathSync(input))
        throw new UsageError('the output is the input file');
      if (!args.flags.has('force')) throw new UsageError(`"${output}" exists (use --force to replace it)`);
    }
    let rec = await readRecordingFile(input);
    if (view) rec = await asSource(rec, view, { depthNoise });
    if (motion === 'composed')
      rec = (
        await composeRecording(
          rec,
          await loadCliModels(flagString(args, 'models'), threadsFor(rec.frameCount)),
          validateSettings({ method }),
        )
      ).recording;
    await writeRecording(rec, output);
    process.stdout.write(`wrote ${resolve(output)} (${writerFor(output)!.format}, ${rec.frameCount} frames)\n`);
  },
};

/** `--as <view>`, checked; undefined when not given. */
export function sourceViewFlag(args: ParsedArgs): SourceView | undefined {
  const v = flagString(args, 'as');
  if (v === undefined) return undefined;
  if (!isSourceView(v)) throw new UsageError(`--as must be one of ${SOURCE_VIEWS.join(', ')}, got "${v}"`);
  return v;
}

/** `--depth-noise <m>`: metres (>= 0, at most 1), only with the webcam view. */
export function depthNoiseFlag(
  args: ParsedArgs,
  view: SourceView | 'all' | readonly string[] | undefined,
): number | undefined {
  const v = flagString(args, 'depth-noise');
  if (v === undefined) return undefined;
  const webcam = view === 'webcam' || view === 'all' || (Array.isArray(view) && view.includes('webcam'));
  if (!webcam) throw new UsageError('--depth-noise is for the webcam view (--as webcam)');
  const n = Number(v);
  if (v.trim() === '' || !Number.isFinite(n) || n < 0 || n > 1)
    throw new UsageError(`--depth-noise must be metres between 0 and 1, got "${v}"`);
  return n;
}

/** Writes a Recording in the format of the path's extension (the output of any later step goes here too). */
export async function writeRecording(rec: Recording, output: string): Promise<void> {
  await writeTextFile(output, writerFor(output)!.write(rec));
}
