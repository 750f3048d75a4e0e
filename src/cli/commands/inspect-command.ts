import { parseArgs, UsageError } from '../args.js';
import type { Command } from './command.js';
import { readRecordingFile } from '../../io/node/read-recording-file.js';
import { summarizeRecording } from '../../io/index.js';

export const inspect: Command = {
  name: 'inspect',
  summary: 'describe a recording (format, frames, bodies, warnings) as one JSON object',
  help: `decorum inspect <file>

Reads a recording (Azure Kinect offline_processor JSON, KinectReader CSV, NTU RGB+D .skeleton or BVH;
the format is detected from the content) and prints one JSON object on stdout:
  file, format, frames, fps, duration_s, source_fps, bodies_seen, body_chosen, frames_without_body,
  resampled, warnings
Exit 0 on success, 2 with a one-line error on stderr for a bad file or bad usage.`,
  async run(argv) {
    const args = parseArgs(argv, { values: [] });
    if (args.positional.length !== 1) throw new UsageError('inspect takes exactly one file (see --help)');
    const rec = await readRecordingFile(args.positional[0]!);
    process.stdout.write(JSON.stringify(summarizeRecording(rec)) + '\n');
  },
};
