import { stat } from 'node:fs/promises';
import { flagNumber, flagString, parseArgs, UsageError } from '../args.js';
import type { ParsedArgs } from '../args.js';
import { evaluateFolder } from '../eval-folder.js';
import { depthNoiseFlag } from './convert-command.js';
import type { Command } from './command.js';
import { DecorumError } from '../../core/index.js';
import {
  confusion,
  EVAL_METHODS,
  type EvalMethod,
  evaluateMethod,
  metrics,
  replacedMask,
  rocToCsv,
  scoreForEvaluation,
} from '../../eval/index.js';
import { frameMask, type LabelFile, readLabels } from '../../labels/index.js';
import { readRecordingFile } from '../../io/node/read-recording-file.js';
import type { PipelineSettings } from '../../pipeline/index.js';
import { loadCliModels, threadsFlag } from './score-command.js';
import { isSourceView, SOURCE_VIEWS, type SourceView } from '../../io/index.js';
import { lookaheadFlag, methodFlag, settingsFromFlags } from '../settings-flags.js';
import { readTextFile, writeTextFile } from '../text-file.js';

export const evalCommand: Command = {
  name: 'eval',
  summary: "measure a method against human labels (confusion matrix, AUC), or a folder's false alarms per source",
  help: `decorum eval <recording> --labels <labels.json> [--method proposed|baseline] [--roc roc.csv]
               [--threshold k] [--settings s.json] [--annotator name] [--models dir] [--lookahead n] [--threads n]
decorum eval <folder> [--as all|webcam|azure|kinect2|bvh|kinect1[,...]] [--depth-noise m]
               [--method proposed|baseline|both] [--settings s.json] [--models dir] [--lookahead n] [--threads n]

Runs the pipeline over the recording and compares each frame with the labels (the label file format is
in README.md, "Label files"; CSV and ELAN .eaf label files are read too). A frame is inappropriate when
any body part is; its score is max over joints of score / threshold (src/eval/frame-score.ts), flagged
when >= the operating threshold. Frames with nobody tracked are left out ("skipped"). Prints one JSON
object:
  {"tp","fp","tn","fn","recall","precision","accuracy","auc","threshold","frames","skipped",
   "method","replaced":{tp,fp,tn,fn,recall,precision,accuracy}}
Ratios are null where undefined (no positives, nothing flagged). "replaced" counts the frames where the
pipeline actually replaced a part (after hysteresis and dwell) with this method.
  --method      proposed (the LSTM autoencoder, default) or baseline (the skeleton rules)
  --roc         also write the ROC curve as CSV: threshold,fpr,tpr,precision,tp,fp,tn,fn
  --threshold   operating threshold on the frame score (default: from the settings,
                hysteresisEnter x thresholdScale, or x baselineThreshold for the baseline; 1 by default)
  --settings    pipeline settings JSON, e.g. exported from the app's evaluation view
  --annotator   count only this annotator's segments (default: every segment in the file)
  --models      folder with model-card.json and the model files (default: the committed models/)
  --lookahead   frames the scores look ahead (default: the model's calibrated lookahead; 0 = causal)
  --threads     worker threads the autoencoder runs on (default: one per core for a folder or 5 minutes
                or more; same results with any)

A folder instead of a recording: every recording in it (recursively; label files *.labels.json, .eaf
and label CSV/JSON are left out, "skipped"; a file that is not a recording is listed in "errors" with
why, the run goes on) is taken as ordinary polite motion and run through the pipeline (default
settings, or --settings / --method), as read ("as-is") and, with --as, as each source would have
produced it (see \`decorum convert --help\`; all = every source). Every replaced frame (any part
flagged) is a false alarm. Prints one JSON object:
  {"folder","method","views":["as-is",...],
   "recordings":[{"file","format","views":{"as-is":{"frames","present","flagged","share","parts",
                  "topJoints":[{"joint","frames"}]}|{"error"}, ...}}],
   "errors":[{"file","error"}],"skipped":[files],
   "summary":{"as-is":{"recordings","meanShare","frames","present","flagged","pooledShare","topJoints"}}}
"share" is flagged / present frames; "meanShare" the mean over recordings, "pooledShare" over frames;
"topJoints" the joints most often over their threshold (frames).
Exit 0 on success, 2 with a one-line error on stderr for a bad file or bad usage.`,
  async run(argv) {
    const args = parseArgs(argv, {
      values: [
        'labels',
        'method',
        'roc',
        'threshold',
        'settings',
        'annotator',
        'models',
        'lookahead',
        'as',
        'depth-noise',
        'threads',
      ],
    });
    if (args.positional.length !== 1) throw new UsageError('eval takes exactly one recording or folder (see --help)');
    if (await isFolder(args.positional[0]!)) return evalFolder(args);
    for (const f of ['as', 'depth-noise'])
      if (args.flags.has(f)) throw new UsageError(`--${f} is for a folder (eval <folder> --${f} ...)`);
    const labelsPath = flagString(args, 'labels');
    if (!labelsPath) throw new UsageError('--labels <labels.json> is required');
    const method = (flagString(args, 'method') ?? 'proposed') as EvalMethod;
    if (!EVAL_METHODS.includes(method))
      throw new UsageError(`--method must be one of ${EVAL_METHODS.join(', ')}, got "${method}"`);
    const threshold = flagNumber(args, 'threshold');
    if (threshold !== undefined && !(threshold > 0)) throw new UsageError('--threshold must be > 0');

    const base = await settingsFromFlags(args, undefined);
    // The method flags the parts for "replaced"; the scores of both methods do not depend on it.
    const settings: PipelineSettings = { ...base, method };
    const recPath = args.positional[0]!;
    const rec = await readRecordingFile(recPath);
    let labels: LabelFile = readLabels(await readTextFile(labelsPath, 'labels'), labelsPath, rec).labels;
    const annotator = flagString(args, 'annotator');
    if (annotator !== undefined) {
      const segments = labels.segments.filter((s) => (s.annotator ?? '') === annotator);
      if (!segments.length && !labels.segments.every((s) => !s.annotator)) {
        throw new DecorumError(`no segments by annotator "${annotator}"`, { file: labelsPath, field: 'annotator' });
      }
      labels = { ...labels, segments };
    }

    const models = await loadCliModels(flagString(args, 'models'), threadsFlag(args, rec.frameCount));
    const lookahead = lookaheadFlag(args);
    const scores = await scoreForEvaluation(rec, models, settings, lookahead !== undefined ? { lookahead } : {});
    // An undefined threshold takes the settings' operating threshold.
    const r = evaluateMethod(scores, labels, method, settings, threshold, labelsPath);
    const m = metrics(confusion(replacedMask(scores), frameMask(labels), scores.present));
    const replaced = {
      tp: m.tp,
      fp: m.fp,
      tn: m.tn,
      fn: m.fn,
      recall: m.recall,
      precision: m.precision,
      accuracy: m.accuracy,
    };

    const rocPath = flagString(args, 'roc');
    if (rocPath) await writeTextFile(rocPath, rocToCsv(r.roc), 'ROC');
    process.stdout.write(JSON.stringify({ ...r.summary, method, replaced }) + '\n');
  },
};

async function isFolder(path: string): Promise<boolean> {
  try {
    return (await stat(path)).isDirectory();
  } catch {
    return false; // readRecordingFile names the problem
  }
}

/** `--as all|view[,view...]` -> the views (none without the flag). */
function viewsFlag(args: ParsedArgs): SourceView[] {
  const v = flagString(args, 'as');
  if (v === undefined) return [];
  if (v === 'all') return [...SOURCE_VIEWS];
  const views = v.split(',').map((s) => s.trim());
  for (const s of views)
    if (!isSourceView(s))
      throw new UsageError(`--as must be all or one or more of ${SOURCE_VIEWS.join(', ')}, got "${s}"`);
  return [...new Set(views)] as SourceView[];
}

async function evalFolder(args: ParsedArgs): Promise<void> {
  for (const f of ['labels', 'roc', 'threshold', 'annotator']) {
    if (args.flags.has(f))
      throw new UsageError(
        `--${f} is for one recording; a folder is evaluated without labels (all its motion counts as polite)`,
      );
  }
  const views = viewsFlag(args);
  const depthNoise = depthNoiseFlag(args, views);
  const settings = await settingsFromFlags(args, methodFlag(args));
  const models = await loadCliModels(flagString(args, 'models'), threadsFlag(args));
  const lookahead = lookaheadFlag(args);
  const r = await evaluateFolder(args.positional[0]!, models, settings, views, {
    score: lookahead !== undefined ? { lookahead } : {},
    view: { depthNoise },
  });
  process.stdout.write(JSON.stringify(r) + '\n');
}
