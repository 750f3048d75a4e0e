import { existsSync } from 'node:fs';
import { flagNumber, flagString, parseArgs, UsageError } from '../args.js';
import { lookaheadFlag, settingsFromFlags } from '../settings-flags.js';
import { readTextFile, writeTextFile } from '../text-file.js';
import type { Command } from './command.js';
import { loadCliModels, threadsFor } from './score-command.js';
import { DecorumError, JOINT_NAMES } from '../../core/index.js';
import { readRecordingFile } from '../../io/node/read-recording-file.js';
import { frameMask, readLabels } from '../../labels/index.js';
import {
  calibrateThresholds,
  DEFAULT_CALIBRATION_RATE,
  effectiveThresholds,
  MIN_CALIBRATION_FRAMES,
  scoreRecording,
  serializeSettings,
} from '../../pipeline/index.js';

export const calibrate: Command = {
  name: 'calibrate',
  summary: 'lift the thresholds to one operator: settings in which their own appropriate take is not flagged',
  help: `decorum calibrate <recording> [--labels labels.json] [--settings s.json] [--rate r] [-o settings.json]
                    [--models dir] [--lookahead n] [--force]

Scores a take of one operator's normal, appropriate work (a minute or more is best) and writes pipeline
settings whose per-joint "thresholds" are lifted just enough that at most --rate of the take's tracked
frames stay flagged (src/pipeline/operator-calibration.ts; the same rule as the model card's real-data
calibration). Thresholds are only raised, never lowered below the model's. Use the result with
\`score --settings\`, \`eval --settings\`, or load it in the app's settings panel.
  --labels     frames labelled inappropriate are left out (a take need not be perfectly polite)
  --settings   the settings to start from (default: the defaults); everything else in them is kept
  --rate       the most of the take's frames that may stay flagged (default ${DEFAULT_CALIBRATION_RATE})
  --models     folder with model-card.json and the model files (default: the committed models/)
  --lookahead  frames the scores look ahead (default: the model's); calibrate with the one you run
  -o           write the settings here instead of stdout (not replaced unless --force)
A summary (frames used, share flagged before and after, joints raised) goes to stderr.
Exit 0 on success, 2 with a one-line error on stderr for a bad file, a take under 5 s or bad usage.`,
  async run(argv) {
    const args = parseArgs(argv, {
      values: ['labels', 'settings', 'rate', 'output', 'models', 'lookahead'],
      booleans: ['force'],
      aliases: { o: 'output' },
    });
    if (args.positional.length !== 1) throw new UsageError('calibrate takes exactly one recording (see --help)');
    const rate = flagNumber(args, 'rate', DEFAULT_CALIBRATION_RATE)!;
    if (!(rate >= 0 && rate < 1)) throw new UsageError(`--rate must be in [0, 1), got ${rate}`);
    const output = flagString(args, 'output');
    if (output && existsSync(output) && !args.flags.has('force'))
      throw new UsageError(`"${output}" exists (use --force to replace it)`);

    const settings = await settingsFromFlags(args, undefined);
    const recPath = args.positional[0]!;
    const rec = await readRecordingFile(recPath);
    const labelsPath = flagString(args, 'labels');
    let excluded: Uint8Array | null = null;
    if (labelsPath) {
      excluded = frameMask(readLabels(await readTextFile(labelsPath, 'labels'), labelsPath, rec).labels);
    }
    const models = await loadCliModels(flagString(args, 'models'), threadsFor(rec.frameCount));
    const lookahead = lookaheadFlag(args);
    const scores: Float32Array[] = [];
    await scoreRecording(
      rec,
      models,
      settings,
      (f) => {
        if (f.present && !excluded?.[f.i]) scores.push(f.scores.slice());
      },
      lookahead !== undefined ? { lookahead } : {},
    );
    const base = effectiveThresholds(settings, models.thresholds.joint);
    if (scores.length < MIN_CALIBRATION_FRAMES) {
      throw new DecorumError(
        `calibration needs at least ${MIN_CALIBRATION_FRAMES} tracked appropriate frames (5 s), got ${scores.length}`,
        {
          file: recPath,
        },
      );
    }
    const result = calibrateThresholds(scores, base, { targetRate: rate });
    // The settings keep their thresholdScale on top, so the thresholds in effect are the lifted ones.
    const thresholds = result.thresholds.map((t) => t / settings.thresholdScale);
    const text = serializeSettings({ ...settings, thresholds }) + '\n';
    if (output) await writeTextFile(output, text, 'settings');
    else process.stdout.write(text);
    const pct = (v: number): string => `${(v * 100).toFixed(1)}%`;
    const raised = result.raised.map((j) => `${JOINT_NAMES[j]} x${(result.thresholds[j]! / base[j]!).toFixed(2)}`);
    process.stderr.write(
      `calibrated on ${result.frames} frames: ${pct(result.before)} flagged with the model's thresholds, ${pct(result.after)} after` +
        (raised.length ? `; raised ${raised.join(', ')}` : '; no threshold needed raising') +
        (output ? `; wrote ${output}` : '') +
        '\n',
    );
  },
};
