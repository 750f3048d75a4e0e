/**
 * The model card's evaluation (table 1 and fig. 3 of the paper, on our held-out synthetic test split, plus
 * false positives on the real Labanotation gestures). Test recordings are regenerated from the dataset
 * plan (the same code the export used; their features are checked against the exported hashes) and scored
 * with the trained ONNX files in onnxruntime-web, exactly as the app runs them.
 *
 *   npx tsx src/training/evaluate.ts --models models --data models/build/data [--quick]
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PART_COUNT } from '../core/skeleton/joints.js';
import { frameScores, partScores } from '../eval/frame-score.js';
import { evaluateScores, type EvalSummary } from '../eval/evaluate.js';
import type { Roc } from '../eval/roc.js';
import { loadModels } from '../models/load.js';
import { fsModelSource } from '../models/node/fs-source.js';
import type { Models } from '../models/types.js';
import type { DatasetItem, LoadedItem } from './dataset-plan.js';
import { loadItem, planDataset } from './dataset-plan.js';
import type { DatasetManifest } from './export-dataset.js';
import { float32LE, sha256 } from './flat-file.js';
import { renderModelCard } from './model-card-md.js';
import { scoreRows } from './score-recording.js';

/** The paper's row (table 1, fig. 3): the floor for nose scratching. */
export const PAPER_FLOOR = { recall: 0.83, precision: 0.96, accuracy: 0.89, auc: 0.92, realFlaggedBelow: 0.02 };

export interface EvalRow {
  method: 'proposed' | 'baseline';
  group: string;
  scenarios: string[];
  recordings: number;
  summary: EvalSummary | null;
  /** Why a row has no numbers. */
  missing?: string;
  /** Labelled (frame, part) pairs whose part was flagged / all labelled pairs: is the right limb caught? */
  partRecall?: number | null;
}

export interface RealRow {
  group: string;
  recordings: string[];
  frames: number;
  flagged: number;
  fraction: number;
  seenInTraining: boolean;
}

export interface Evaluation {
  split: 'test';
  flagging: string;
  threshold: number;
  rows: EvalRow[];
  real: RealRow[];
  roc: { group: string; auc: number | null; points: [number, number, number][] } | null;
  floor: typeof PAPER_FLOOR;
  meetsFloor: Record<string, boolean | null>;
}

interface Scored {
  item: DatasetItem;
  loaded: LoadedItem;
  joint: Float32Array;
}

/** Groups of the table: nose scratching alone (as the paper), then each other inappropriate scenario. */
export function groupOf(item: DatasetItem): string {
  if (/nose/.test(item.scenario)) return 'nose scratching';
  return item.scenario;
}

export async function evaluate(modelsDir: string, dataDir: string, quick: boolean, log = (_: string) => {}): Promise<Evaluation> {
  const models = await loadModels(fsModelSource(modelsDir));
  const manifest = JSON.parse(readFileSync(join(dataDir, 'manifest.json'), 'utf8')) as DatasetManifest;
  const plan = planDataset(quick);
  const thresholds = models.thresholds.joint;

  const scoreItems = async (items: DatasetItem[]): Promise<Scored[]> => {
    const out: Scored[] = [];
    for (const item of items) {
      const loaded = loadItem(item);
      out.push({ item, loaded, joint: await scoreRows(models.reliability, loaded.rows) });
    }
    return out;
  };
  const test = await scoreItems(plan.filter((i) => i.split === 'test'));
  checkAgainstManifest(test, manifest);
  log(`scored ${test.length} test recordings`);

  const synthBad = test.filter((s) => s.item.source === 'synth' && !s.item.appropriate);
  const groups = [...new Set(synthBad.map((s) => groupOf(s.item)))].sort((a, b) =>
    a === 'nose scratching' ? -1 : b === 'nose scratching' ? 1 : a.localeCompare(b));
  const rows: EvalRow[] = [];
  let noseRoc: Roc | null = null;
  const addRows = (group: string, members: Scored[]): void => {
    const { summary, roc, partRecall } = summarise(members, thresholds);
    if (group === 'nose scratching') noseRoc = roc;
    const common = { group, scenarios: [...new Set(members.map((m) => m.item.scenario))], recordings: members.length };
    rows.push({ method: 'proposed', ...common, summary, partRecall });
    rows.push({ method: 'baseline', ...common, summary: null, missing: BASELINE_MISSING });
  };
  for (const g of groups) addRows(g, synthBad.filter((s) => groupOf(s.item) === g));
  if (synthBad.length) addRows('all inappropriate behaviours', synthBad);
  const synthGood = test.filter((s) => s.item.source === 'synth' && s.item.appropriate);
  if (synthGood.length) addRows('appropriate scenarios only', synthGood);

  // real recordings: held-out ones (test split) and, for reference, all of them (some trained on)
  const realAll = await scoreItems(plan.filter((i) => i.source === 'labanotation'));
  const real: RealRow[] = [];
  const realRow = (group: string, members: Scored[], seen: boolean): void => {
    let frames = 0;
    let flagged = 0;
    for (const m of members) {
      const fs = frameScores(m.joint, thresholds);
      for (const v of fs) {
        if (Number.isNaN(v)) continue;
        frames++;
        if (v >= 1) flagged++;
      }
    }
    real.push({ group, recordings: members.map((m) => m.item.name), frames, flagged, fraction: frames ? flagged / frames : 0, seenInTraining: seen });
  };
  realRow('labanotation held out (test split)', realAll.filter((s) => s.item.split === 'test'), false);
  realRow('labanotation, all 7 (train/validation ones included)', realAll, true);

  const nose = rows.find((r) => r.method === 'proposed' && r.group === 'nose scratching')?.summary ?? null;
  const heldOut = real[0]!;
  const meets = (v: number | null | undefined, floor: number): boolean | null => (v === null || v === undefined ? null : v >= floor);
  const roc = noseRoc as Roc | null;
  return {
    split: 'test',
    flagging: FLAGGING,
    threshold: 1,
    rows,
    real,
    roc: roc ? { group: 'nose scratching', auc: roc.auc, points: thinRoc(roc) } : null,
    floor: PAPER_FLOOR,
    meetsFloor: {
      recall: meets(nose?.recall, PAPER_FLOOR.recall),
      precision: meets(nose?.precision, PAPER_FLOOR.precision),
      accuracy: meets(nose?.accuracy, PAPER_FLOOR.accuracy),
      auc: meets(nose?.auc, PAPER_FLOOR.auc),
      realFlagged: heldOut.frames ? heldOut.fraction < PAPER_FLOOR.realFlaggedBelow : null,
    },
  };
}

const FLAGGING =
  'raw per-frame scores vs the calibrated thresholds: frame score = max_j score_j / threshold_j (src/eval/frame-score.ts), ' +
  'flagged when >= 1; no hysteresis or dwell (the src/pipeline flagging did not exist when this was written)';
const BASELINE_MISSING = 'the structure/physics baseline (src/pipeline) did not exist when these models were trained';

function summarise(members: Scored[], thresholds: Float32Array): { summary: EvalSummary; roc: Roc; partRecall: number | null } {
  const scores: number[] = [];
  const truth: number[] = [];
  let partHit = 0;
  let partAll = 0;
  for (const m of members) {
    const fs = frameScores(m.joint, thresholds);
    const ps = partScores(m.joint, thresholds);
    const parts = m.loaded.parts;
    for (let f = 0; f < fs.length; f++) {
      let bad = 0;
      for (let p = 0; p < PART_COUNT; p++) {
        if (!parts[f * PART_COUNT + p]) continue;
        bad = 1;
        if (Number.isNaN(ps[f * PART_COUNT + p]!)) continue;
        partAll++;
        if (ps[f * PART_COUNT + p]! >= 1) partHit++;
      }
      scores.push(fs[f]!);
      truth.push(bad);
    }
  }
  const { summary, roc } = evaluateScores(scores, truth, 1);
  return { summary, roc, partRecall: partAll ? partHit / partAll : null };
}

/** ROC thinned to at most ~100 points for the card: [fpr, tpr, threshold]. */
function thinRoc(roc: Roc): [number, number, number][] {
  const out: [number, number, number][] = [];
  let lastF = -1;
  let lastT = -1;
  roc.points.forEach((p, i) => {
    const end = i === roc.points.length - 1;
    if (i === 0 || end || p.fpr - lastF >= 0.01 || p.tpr - lastT >= 0.01) {
      out.push([round(p.fpr), round(p.tpr), p.threshold === Infinity ? 1e9 : round(p.threshold)]);
      lastF = p.fpr;
      lastT = p.tpr;
    }
  });
  return out;
}

const round = (v: number): number => Math.round(v * 1e5) / 1e5;

/** The regenerated test data must be the data the manifest describes (same code, same seeds). */
function checkAgainstManifest(test: Scored[], manifest: DatasetManifest): void {
  const rows = manifest.splits.test.recordings;
  if (rows.length !== test.length) throw new Error(`evaluate: ${test.length} test recordings, manifest lists ${rows.length}`);
  const all = new Float32Array(manifest.splits.test.features.shape[0]! * 75);
  test.forEach((s, i) => {
    const r = rows[i]!;
    if (r.name !== s.item.name || r.frames !== s.loaded.rows.frames) throw new Error(`evaluate: test recording ${i} is ${s.item.name}, manifest says ${r.name}`);
    all.set(s.loaded.rows.features, r.start * 75);
  });
  if (sha256(float32LE(all)) !== manifest.splits.test.features.sha256) {
    throw new Error('evaluate: regenerated test features differ from the exported ones (generator or encoder changed?)');
  }
}

export async function writeEvaluation(modelsDir: string, evaluation: Evaluation): Promise<void> {
  const path = join(modelsDir, 'model-card.json');
  const card = JSON.parse(readFileSync(path, 'utf8')) as Record<string, unknown>;
  card.evaluation = evaluation;
  writeFileSync(path, JSON.stringify(card, null, 1) + '\n');
  writeFileSync(join(modelsDir, 'MODEL_CARD.md'), renderModelCard(card));
}

export type { Models };

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const args = process.argv.slice(2);
  const opt = (n: string): string | undefined => {
    const i = args.indexOf(n);
    return i >= 0 ? args[i + 1] : undefined;
  };
  const modelsDir = opt('--models');
  const dataDir = opt('--data');
  if (!modelsDir || !dataDir) {
    console.error('usage: tsx src/training/evaluate.ts --models <dir> --data <dir> [--quick]');
    process.exit(2);
  }
  const ev = await evaluate(modelsDir, dataDir, args.includes('--quick'), (s) => console.log(s));
  for (const r of ev.rows) {
    const s = r.summary;
    console.log(`${r.method.padEnd(8)} ${r.group.padEnd(30)} ` + (s
      ? `tp ${s.tp} fp ${s.fp} tn ${s.tn} fn ${s.fn} recall ${fmt(s.recall)} precision ${fmt(s.precision)} accuracy ${fmt(s.accuracy)} auc ${fmt(s.auc)}`
      : `missing: ${r.missing}`));
  }
  for (const r of ev.real) console.log(`real     ${r.group}: ${r.flagged}/${r.frames} frames flagged (${fmt(r.fraction)})`);
  await writeEvaluation(modelsDir, ev);
  console.log(`evaluation written to ${join(modelsDir, 'model-card.json')} and MODEL_CARD.md`);
}

function fmt(v: number | null): string {
  return v === null ? 'n/a' : v.toFixed(3);
}
