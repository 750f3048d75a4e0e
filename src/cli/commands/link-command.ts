import { flagNumber, flagString, parseArgs, UsageError } from '../args.js';
import { methodFlag, settingsFromFlags } from '../settings-flags.js';
import { readTextFile } from '../text-file.js';
import type { Command } from './command.js';
import { DecorumError } from '../../core/index.js';
import { readRecordingFile } from '../../io/node/read-recording-file.js';
import { readLabels } from '../../labels/index.js';
import { DEFAULT_LINK_CHARS, encodeClipLink, encodeSourceLink } from '../../share/index.js';

export const link: Command = {
  name: 'link',
  summary: 'make a replay link (URL fragment) for a recording or a clip of it',
  help: `decorum link <file> [--start s] [--end s] [--playhead s] [--labels file] [--settings s.json]
                [--method proposed|baseline|both] [--src path] [--max-chars n]

Prints the replay-link fragment "#v=1&d=..." for frames [start, end) of the recording (default: all of
it), carrying the motion, the pipeline settings, the labels (cut to the clip) and the playhead.
Append it to the app's address. The motion is quantised (every joint rotation within 0.5 degrees);
\`decorum score '#v=1&d=...'\` scores exactly what the link's receiver sees.
  --start, --end  clip range in seconds (default: the whole recording)
  --playhead      playhead in seconds (default: the clip's start)
  --labels        a label file (JSON, CSV or ELAN .eaf) for the whole recording
  --settings      a JSON file of pipeline settings; --method overrides its method
  --src           make a source link instead: "#v=1&src=<path>&d=..." with no motion inside, for a file the
                  app serves at that path (e.g. samples/x.json); for recordings too long for a link
  --max-chars     fail (exit 2) if the link is longer than this (default ${DEFAULT_LINK_CHARS}; 0 = no limit)
Exit 0 on success, 2 with a one-line error on stderr for a bad file, range or usage.`,
  async run(argv) {
    const args = parseArgs(argv, {
      values: ['start', 'end', 'playhead', 'labels', 'settings', 'method', 'src', 'max-chars'],
    });
    if (args.positional.length !== 1) throw new UsageError('link takes exactly one recording file (see --help)');
    const file = args.positional[0]!;
    const method = methodFlag(args);
    const maxChars = flagNumber(args, 'max-chars', DEFAULT_LINK_CHARS)!;
    const settings = await settingsFromFlags(args, method);
    const rec = await readRecordingFile(file);
    const toFrame = (name: string, fallback: number): number => {
      const s = flagNumber(args, name);
      return s === undefined ? fallback : Math.round(s * rec.fps);
    };
    const start = toFrame('start', 0);
    const end = toFrame('end', rec.frameCount);
    if (start < 0 || end > rec.frameCount || end <= start) {
      throw new UsageError(
        `--start/--end must give a non-empty range within 0..${(rec.frameCount / rec.fps).toFixed(2)} s`,
      );
    }
    const playhead = toFrame('playhead', start);
    if (playhead < start || playhead >= end) throw new UsageError('--playhead must lie inside the clip');
    const labelsFile = flagString(args, 'labels');
    let labels = null;
    if (labelsFile) {
      labels = readLabels(await readTextFile(labelsFile, 'labels'), labelsFile, rec).labels;
    }
    const name = file.split(/[\\/]/).pop() ?? null;
    const src = flagString(args, 'src');
    const fragment = src
      ? encodeSourceLink({ src, frameCount: rec.frameCount, start, end, settings, labels, playhead, name })
      : encodeClipLink({ recording: rec, start, end, settings, labels, playhead, name });
    if (maxChars > 0 && fragment.length > maxChars) {
      throw new DecorumError(
        `the link would be ${fragment.length} characters (over --max-chars ${maxChars}); ` +
          'choose a shorter --start/--end, or share the file with --src',
        { file },
      );
    }
    process.stdout.write(fragment + '\n');
    process.stderr.write(
      `${fragment.length} characters, ${((end - start) / rec.fps).toFixed(2)} s (frames ${start}..${end})\n`,
    );
  },
};
