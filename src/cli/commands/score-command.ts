import { createWriteStream, existsSync, realpathSync } from 'node:fs';
import { rename, rm } from 'node:fs/promises';
import type { Writable } from 'node:stream';
import { flagNumber, flagString, type ParsedArgs, parseArgs, UsageError } from '../args.js';
import { lookaheadFlag, methodFlag, settingsFromFlags } from '../settings-flags.js';
import { ioReason } from '../text-file.js';
import type { Command } from './command.js';
import { DecorumError, JOINT_NAMES } from '../../core/index.js';
import { readRecordingFile } from '../../io/node/read-recording-file.js';
import { loadModels, type Models } from '../../models/index.js';
import { REPO_MODELS_DIR, fsModelSource } from '../../models/node/fs-source.js';
import { defaultScoreThreads, threadScorers } from '../../models/node/thread-scorers.js';
import { inputTrack, judgeOutput, OutputRecorder } from '../../eval/index.js';
import { effectiveThresholds, scoreRecording, serializeSettings } from '../../pipeline/index.js';
import { frameToJson } from '../frame-json.js';
import { looksLikeLink } from '../../share/index.js';
import { recordingFromLink } from '../../share/node/open-link.js';

export const score: Command = {
  name: 'score',
  summary: 'run the pipeline over a recording: per-frame scores, flags, segment and output pose as JSON',
  help: `decorum score <file|link> [--method proposed|baseline|both] [-o out.json] [--settings s.json]
                [--models dir] [--lookahead n] [--threads n] [--no-pose] [--force]

Runs the runtime pipeline (reliability -> part flags -> segment selection -> connection -> composition)
over any recording \`decorum inspect\` reads and writes one JSON object, streamed frame by frame:
  {"fps":30,"file":...,"method":...,"settings":{...},"thresholds":{...},"lookahead":10,
   "frames":[{"i":0,"present":true,"idle":false,"scores":[25],"baselineScores":[25],
              "flaggedJoints":[names],"flaggedParts":[names],"flaggedBy":["proposed"|"baseline"|"both"|"guess"],
              "segment":{"index":3,"name":"...","tau":12}|null,
              "root":{"position":[x,y,z],"heading":h},"features":[75]}, ...],
   "summary":{frames, present, idle, flagged, parts, byMethod, replacements, segments, method,
              "output":{flaggedFrames, worstSeamStepRatio, addedGestures, interpenetrationFrames, footSlideMm}}}
"scores" are the autoencoder's (proposed), "baselineScores" the rules'; both are null without a body.
"flaggedBy" says, per flagged part, which method holds it ("guess": both legs, held for the sensor's guess
alone, which would bring them together while the avatar's are nearly crossed). "features" + "root" are the
output pose.
"output" judges the corrected motion (src/eval/output-quality): frames our own detector flags in it, the
largest joint step at a seam over that joint's own 99th-percentile input step, replaced frames playing a
wave/point/bow/guide the operator is not making, frames where a replaced arm goes into the torso or head,
and the largest slide (mm) of a replaced leg's ankle while the operator's foot was planted.
"lookahead" is how many frames the scores looked ahead (the model's calibrated lookahead, or --lookahead).
  --method      which reliability flags parts (default proposed; both = either flags)
  --settings    a JSON file of pipeline settings (any subset; --method overrides its method)
  --models      folder with model-card.json and the model files (default: the committed models/)
  --lookahead   frames the scores look ahead (default: the model's calibrated lookahead; 0 = causal,
                what a live display with no added delay shows)
  --threads     worker threads the autoencoder runs on (default: one per core for 5 minutes or more,
                else 1 = none: starting them costs about a second). The output is the same, byte for
                byte, with any number
  --no-pose     leave out "features" and "root" (a much smaller file)
  -o            write to this file instead of stdout (not replaced unless --force)
In place of a file, a replay link ('#v=1&d=...' or a URL with it, from \`decorum link\` or the app) scores
exactly the clip its receiver sees, with the link's settings (--settings / --method override them).
Exit 0 on success, 2 with a one-line error on stderr for a bad file, bad settings or bad usage.`,
  async run(argv) {
    const args = parseArgs(argv, {
      values: ['method', 'output', 'settings', 'models', 'lookahead', 'threads'],
      booleans: ['no-pose', 'force'],
      aliases: { o: 'output' },
    });
    if (args.positional.length !== 1) throw new UsageError('score takes exactly one input file (see --help)');
    const input = args.positional[0]!;
    const output = flagString(args, 'output');
    const method = methodFlag(args);
    if (output && existsSync(output)) {
      if (existsSync(input) && realpathSync(output) === realpathSync(input))
        throw new UsageError('the output is the input file');
      if (!args.flags.has('force')) throw new UsageError(`"${output}" exists (use --force to replace it)`);
    }
    const linked = looksLikeLink(input) && !existsSync(input) ? await recordingFromLink(input) : null;
    const settings =
      linked && !args.flags.has('settings')
        ? { ...linked.link.view.settings, ...(method ? { method } : {}) }
        : await settingsFromFlags(args, method);
    const rec = linked ? linked.recording : await readRecordingFile(input);
    const models = await loadCliModels(flagString(args, 'models'), threadsFlag(args, rec.frameCount));
    const withPose = !args.flags.has('no-pose');
    const lookahead = lookaheadFlag(args);

    const sink = output ? await fileSink(output) : stdoutSink();
    try {
      const thr = effectiveThresholds(settings, models.thresholds.joint);
      await sink.write(
        `{"fps":${rec.fps},"file":${JSON.stringify(input)},"method":${JSON.stringify(settings.method)},` +
          `"settings":${serializeSettings(settings)},"thresholds":{"proposed":${JSON.stringify(
            Object.fromEntries(JOINT_NAMES.map((n, j) => [n, thr[j]])),
          )},"baseline":${settings.baselineThreshold}},"lookahead":${lookahead ?? models.thresholds.lookaheadFrames ?? 0},\n"frames":[\n`,
      );
      let first = true;
      const shown = new OutputRecorder(rec);
      const { summary } = await scoreRecording(
        rec,
        models,
        settings,
        async (f) => {
          shown.add(f);
          const o = frameToJson(f);
          if (!withPose) {
            delete o.features;
            delete o.root;
          }
          await sink.write((first ? '' : ',\n') + JSON.stringify(o));
          first = false;
        },
        lookahead !== undefined ? { lookahead } : {},
      );
      const judged = await judgeOutput(
        inputTrack(rec),
        shown.finish(),
        models,
        settings,
        lookahead !== undefined ? { lookahead } : {},
      );
      // The pipeline's summary, then the corrected motion judged (src/eval/output-quality) as "output".
      const withOutput = { ...summary, output: judged.summary };
      await sink.write(`\n],\n"summary":${JSON.stringify(withOutput)}}\n`);
      await sink.close();
    } catch (e) {
      await sink.abort();
      throw e;
    }
    if (output) process.stderr.write(`wrote ${output} (${rec.frameCount} frames)\n`);
  },
};

/**
 * The models for the CLI: those of `dir` (default: the committed models/), the autoencoder on `threads` worker threads
 * (default 1 = this thread only; threadsFor picks by length). The scores are the same bits however many.
 */
export async function loadCliModels(dir: string | undefined, threads = 1): Promise<Models> {
  const folder = dir ?? REPO_MODELS_DIR;
  if (!existsSync(`${folder.replace(/\/?$/, '/')}model-card.json`)) {
    throw new DecorumError(dir ? 'no model-card.json in this folder' : 'no trained models yet (run `npm run train`)', {
      file: folder,
    });
  }
  return loadModels(fsModelSource(folder), {
    ...(threads > 1 ? { scorers: () => threadScorers(threads) } : {}),
    // Scoring goes on in this thread, only slower: say so, as the run is still right.
    onPoolFailed: (reason) =>
      process.stderr.write(`decorum: scoring in one thread (worker threads failed: ${reason})\n`),
  });
}

/**
 * Frames from which worker threads pay by default: starting them costs 0.5-1.5 s on the 2-core build
 * machine, what they save on about 5 minutes of recording (bench/pipeline.bench.ts).
 */
const THREADS_FROM_FRAMES = 9000;

/** The default worker threads for scoring `frames` frames (see THREADS_FROM_FRAMES). */
export function threadsFor(frames: number): number {
  return frames >= THREADS_FROM_FRAMES ? defaultScoreThreads() : 1;
}

/**
 * --threads: worker threads for the autoencoder, a whole number from 1 to 64. Default: one per core for
 * `frames` of THREADS_FROM_FRAMES or more (a folder: always), else this thread alone.
 */
export function threadsFlag(args: ParsedArgs, frames = Number.POSITIVE_INFINITY): number {
  const n = flagNumber(args, 'threads', threadsFor(frames))!;
  if (!Number.isInteger(n) || n < 1 || n > 64) throw new UsageError(`--threads must be a whole number from 1 to 64`);
  return n;
}

interface Sink {
  write(s: string): Promise<void>;
  close(): Promise<void>;
  abort(): Promise<void>;
}

/** Writes with back-pressure, so a long recording streams instead of piling up in memory. */
function writeTo(stream: Writable, s: string): Promise<void> {
  return new Promise((resolve, reject) => {
    const onError = (e: Error): void => reject(e);
    stream.once('error', onError);
    if (stream.write(s)) {
      stream.off('error', onError);
      resolve();
    } else {
      stream.once('drain', () => {
        stream.off('error', onError);
        resolve();
      });
    }
  });
}

/** Buffers small writes into ~64 KB chunks. */
function buffered(stream: Writable, fail: (e: unknown) => never): Sink & { flush(): Promise<void> } {
  let pending = '';
  const flush = async (): Promise<void> => {
    if (!pending) return;
    const chunk = pending;
    pending = '';
    await writeTo(stream, chunk).catch(fail);
  };
  return {
    async write(s) {
      pending += s;
      if (pending.length >= 1 << 16) await flush();
    },
    flush,
    close: flush,
    abort: async () => undefined,
  };
}

function stdoutSink(): Sink {
  return buffered(process.stdout, (e) => {
    throw e;
  });
}

/** A temporary file renamed into place at the end: a failed run never leaves half a file behind. */
async function fileSink(path: string): Promise<Sink> {
  const tmp = `${path}.${process.pid}.tmp`;
  const stream = createWriteStream(tmp);
  const fail = (e: unknown): never => {
    throw new DecorumError(`cannot write the file (${ioReason(e)})`, { file: path });
  };
  const b = buffered(stream, fail);
  return {
    write: b.write,
    async close() {
      await b.flush();
      await new Promise<void>((resolve, reject) => stream.end((e?: Error | null) => (e ? reject(e) : resolve()))).catch(
        fail,
      );
      await rename(tmp, path).catch(fail);
    },
    async abort() {
      stream.destroy();
      await rm(tmp, { force: true });
    },
  };
}
