import { existsSync, realpathSync } from 'node:fs';
import { resolve } from 'node:path';
import { flagString, parseArgs, UsageError } from '../args.js';
import type { Command } from './command.js';
import type { Recording } from '../../core/recording/recording.js';
import { readRecordingFile } from '../../io/node/read-recording-file.js';
import { writeTextFile } from '../../io/node/write-text-file.js';
import { WRITERS, writerFor } from '../../io/write-recording.js';
import { composeRecording } from '../../pipeline/composed.js';
import type { Method } from '../../pipeline/settings.js';
import { METHODS, validateSettings } from '../../pipeline/settings.js';
import { loadCliModels } from './score.js';

export const convert: Command = {
  name: 'convert',
  summary: 'convert a recording to Azure Kinect JSON, BVH or KinectReader CSV',
  help: `decorum convert <file> -o <out.json|out.bvh|out.csv> [--force]
                  [--motion input|composed] [--method proposed|baseline|both] [--models dir]

Reads any recording \`decorum inspect\` reads and writes it, as the canonical 30 fps 25-joint skeleton,
in the format of the output's extension:
  .json  Azure Kinect offline_processor JSON (32 joints; the 7 Kinect v2 lacks are placed)
  .bvh   BVH for Blender / Maya (centimetres, our joint names, rotations from the pose features)
  .csv   KinectReader CSV (Kinect v2)
An existing output is not replaced unless --force is given; the output is written to a temporary file
and renamed, so a failed write leaves nothing half-written.
--motion composed writes the pipeline's corrected motion instead of the input (unsuitable parts replaced
by library motion, idle motion where nobody was tracked; FK with the recording's median bone lengths),
flagged by --method (default proposed) with the committed models (or those in --models).
Exit 0 on success, 2 with a one-line error on stderr for a bad file or bad usage.`,
  async run(argv) {
    const args = parseArgs(argv, { values: ['output', 'motion', 'method', 'models'], booleans: ['force'], aliases: { o: 'output' } });
    const motion = flagString(args, 'motion') ?? 'input';
    if (motion !== 'input' && motion !== 'composed') throw new UsageError(`--motion must be input or composed, got "${motion}"`);
    const method = flagString(args, 'method') ?? 'proposed';
    if (!METHODS.includes(method as Method)) throw new UsageError(`--method must be one of ${METHODS.join(', ')}, got "${method}"`);
    if (args.positional.length !== 1) throw new UsageError('convert takes exactly one input file (see --help)');
    const input = args.positional[0]!;
    const output = flagString(args, 'output');
    if (!output) throw new UsageError('convert needs -o <out.json|out.bvh|out.csv>');
    if (!writerFor(output)) throw new UsageError(`cannot write "${output}": the extension must be one of ${Object.keys(WRITERS).map((e) => '.' + e).join(', ')}`);
    if (existsSync(output)) {
      if (existsSync(input) && realpathSync(output) === realpathSync(input)) throw new UsageError('the output is the input file');
      if (!args.flags.has('force')) throw new UsageError(`"${output}" exists (use --force to replace it)`);
    }
    let rec = await readRecordingFile(input);
    if (motion === 'composed') rec = (await composeRecording(rec, await loadCliModels(flagString(args, 'models')), validateSettings({ method }))).recording;
    await writeRecording(rec, output);
    process.stdout.write(`wrote ${resolve(output)} (${writerFor(output)!.format}, ${rec.frameCount} frames)\n`);
  },
};

/** Writes a Recording in the format of the path's extension (the output of any later step goes here too). */
export async function writeRecording(rec: Recording, output: string): Promise<void> {
  await writeTextFile(output, writerFor(output)!.write(rec));
}
