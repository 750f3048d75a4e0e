import { type Method, METHODS, parseSettings, type PipelineSettings, validateSettings } from '../pipeline/index.js';
import { flagString, type ParsedArgs, UsageError } from './args.js';
import { readTextFile } from './text-file.js';

/**
 * The pipeline-settings flags the commands share: `--method` (checked against METHODS) and
 * `--settings s.json` (any subset of the settings, validated; --method overrides its method).
 */

/**
 * --lookahead N: frames the scores look ahead (0 = the causal detector); absent = the model card's. More
 * than the model's calibrated lookahead is refused by the pipeline, which names the limit.
 */
export function lookaheadFlag(args: ParsedArgs): number | undefined {
  const v = flagString(args, 'lookahead');
  if (v === undefined) return undefined;
  if (!/^\d{1,3}$/.test(v)) throw new UsageError(`--lookahead must be a whole number of frames, got "${v}"`);
  return Number(v);
}

/** `--method`, checked; undefined when not given. A bad value is a UsageError (exit 2). */
export function methodFlag(args: ParsedArgs): Method | undefined {
  const method = flagString(args, 'method');
  if (method !== undefined && !METHODS.includes(method as Method)) {
    throw new UsageError(`--method must be one of ${METHODS.join(', ')}, got "${method}"`);
  }
  return method as Method | undefined;
}

/** The settings from `--settings` (the defaults without it), with `method` (from methodFlag) over them. */
export async function settingsFromFlags(args: ParsedArgs, method: Method | undefined): Promise<PipelineSettings> {
  const file = flagString(args, 'settings');
  let s: PipelineSettings = validateSettings({});
  if (file) s = parseSettings(await readTextFile(file, 'settings'), file);
  return method ? { ...s, method } : s;
}
