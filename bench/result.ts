/*
 * The one place a benchmark's figures are written: `recordResult(name, figures)` writes
 * bench/results/<name>.json, a machine-readable copy of what the bench printed, with the machine it ran
 * on, the date and the git commit, so the README can quote a committed file a reader can check.
 *
 *   {"bench":"live-camera","date":"2026-...Z","commit":"282aee9...","dirty":true,
 *    "machine":{"cpu":"...","cores":2,"os":"Linux 6.1 x64","node":"v20.20.2","chromium":"156.0.8078.149"},
 *    "settings":{...},"figures":{...}}
 *
 * `figures` is the bench's own plain JSON (numbers in the units its keys name: `Ms`, `Mb`, `Fps`...);
 * `settings` what it was run with (durations, environment switches). Reading git is all it does with
 * git. DECORUM_BENCH_RESULTS=<folder> writes elsewhere; DECORUM_BENCH_RESULTS=off writes nothing.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { cpus, release, type as osType, arch } from 'node:os';
import { join } from 'node:path';

export type Json = number | string | boolean | null | Json[] | { [k: string]: Json };

export interface BenchMachine {
  cpu: string;
  cores: number;
  os: string;
  node: string;
  /** Debian's /usr/bin/chromium version, null where it is not installed. */
  chromium: string | null;
}

export interface BenchResult {
  bench: string;
  date: string;
  commit: string | null;
  /** Uncommitted changes in the working tree when it ran. */
  dirty: boolean | null;
  machine: BenchMachine;
  settings: { [k: string]: Json };
  figures: { [k: string]: Json };
}

const ROOT = new URL('..', import.meta.url).pathname;
export const RESULTS_DIR = new URL('./results/', import.meta.url).pathname;

function run(cmd: string, args: string[]): string | null {
  try {
    return execFileSync(cmd, args, {
      cwd: ROOT,
      encoding: 'utf8',
      stdio: ['ignore', 'pipe', 'ignore'],
      timeout: 20_000,
    }).trim();
  } catch {
    return null;
  }
}

export function machine(): BenchMachine {
  const c = cpus();
  const chromium = existsSync('/usr/bin/chromium') ? run('/usr/bin/chromium', ['--version']) : null;
  return {
    cpu: c[0]?.model.trim() ?? 'unknown',
    cores: c.length,
    os: `${osType()} ${release()} ${arch()}`,
    node: process.version,
    chromium: chromium?.match(/\d+(\.\d+)+/)?.[0] ?? null,
  };
}

/** Rounds every fraction to `digits` significant digits (bench noise is far above that); integers stay. */
function tidy(v: Json, digits = 4): Json {
  if (typeof v === 'number')
    return !Number.isFinite(v) ? null : Number.isInteger(v) ? v : Number(v.toPrecision(digits));
  if (Array.isArray(v)) return v.map((x) => tidy(x, digits));
  if (v && typeof v === 'object') return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, tidy(x, digits)]));
  return v;
}

/** The result object, without writing it (tests, and benches that print it). */
export function benchResult(
  bench: string,
  figures: { [k: string]: Json },
  settings: { [k: string]: Json } = {},
): BenchResult {
  const status = run('git', ['status', '--porcelain', '--untracked-files=no']);
  return {
    bench,
    date: new Date().toISOString(),
    commit: run('git', ['rev-parse', 'HEAD']),
    dirty: status === null ? null : status.length > 0,
    machine: machine(),
    settings: tidy(settings) as { [k: string]: Json },
    figures: tidy(figures) as { [k: string]: Json },
  };
}

/** Writes bench/results/<bench>.json (replacing the last run's) and says where. */
export function recordResult(
  bench: string,
  figures: { [k: string]: Json },
  settings: { [k: string]: Json } = {},
): BenchResult {
  const r = benchResult(bench, figures, settings);
  const dir = process.env.DECORUM_BENCH_RESULTS ?? RESULTS_DIR;
  if (dir === 'off') return r;
  mkdirSync(dir, { recursive: true });
  const file = join(dir, `${bench}.json`);
  writeFileSync(file, `${JSON.stringify(r, null, 2)}\n`);
  console.log(`result: ${file.startsWith(ROOT) ? file.slice(ROOT.length) : file}`);
  return r;
}
