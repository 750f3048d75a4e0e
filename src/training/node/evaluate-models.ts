/*
 * The model card's evaluation (table 1 and fig. 3 of the paper, on our held-out synthetic test split, plus
 * false positives on the real Labanotation gestures). Test recordings are regenerated from the dataset
 * plan (the same code the export used; their features are checked against the exported hashes) and run
 * through the runtime pipeline (src/eval/recording-eval.ts -> src/pipeline) with the trained ONNX files in
 * onnxruntime-web, exactly as the app and the `eval` CLI run them, for both methods on the same frames.
 *
 *   npx tsx src/training/node/evaluate-models.ts --models models --data models/build/data [--quick]
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { FEATURE_SIZE, JOINT_COUNT, JOINT_NAMES, PART_COUNT } from '../../core/index.js';
import {
  baseThresholds,
  confusion,
  type Confusion,
  type EvalMethod,
  type EvalSummary,
  evaluateScores,
  flaggedShare,
  frameScores,
  inputTrack,
  type JudgedRecording,
  judgeOutput,
  metrics,
  operatingThreshold,
  outputQualityRow,
  type OutputQualityRow,
  OutputRecorder,
  partScores,
  type RecordingScores,
  replacedMask,
  type Roc,
  scoreForEvaluation,
} from '../../eval/index.js';
import { frameMask } from '../../labels/index.js';
import { loadModels, type Models } from '../../models/index.js';
import { fsModelSource } from '../../models/node/fs-source.js';
import {
  calibrateThresholds,
  DEFAULT_SETTINGS,
  type PipelineSettings,
  scoreRecording,
  validateSettings,
} from '../../pipeline/index.js';
import type { DatasetItem, LoadedItem } from '../dataset-plan.js';
import { loadItem, planDataset } from '../dataset-plan.js';
import { asSource, SOURCE_VIEWS } from '../../io/index.js';
import type { DatasetManifest } from './export-dataset.js';
import { float32LE, sha256 } from './flat-file.js';
import { renderModelCard } from '../model-card-md.js';
import { readLabanotation } from './labanotation-files.js';

/** The paper's row (table 1, fig. 3): the floor for nose scratching. */
export const PAPER_FLOOR = { recall: 0.83, precision: 0.96, accuracy: 0.89, auc: 0.92, realFlaggedBelow: 0.02 };

export interface EvalRow {
  method: EvalMethod;
  group: string;
  scenarios: string[];
  recordings: number;
  /** Raw per-frame decision: frame score (max_j score_j / threshold_j) >= the operating threshold. */
  summary: EvalSummary;
  /** Frames where the pipeline actually replaced a part (after hysteresis and dwell); the pipeline runs once,
   * with the default method (proposed), so the baseline has no such row. */
  replaced: (Confusion & { recall: number | null; precision: number | null; accuracy: number | null }) | null;
  /** Labelled (frame, part) pairs whose part was over threshold / all labelled pairs: the right limb? */
  partRecall: number | null;
}

export interface RealRow {
  group: string;
  method: EvalMethod;
  recordings: string[];
  frames: number;
  /** Frames whose raw frame score reaches the operating threshold. */
  flagged: number;
  fraction: number;
  /** Frames where the pipeline replaced some part (proposed only, see EvalRow.replaced). */
  replaced: number | null;
  replacedFraction: number | null;
  seenInTraining: boolean;
}

export interface Evaluation {
  split: 'test';
  flagging: string;
  settings: PipelineSettings;
  rows: EvalRow[];
  real: RealRow[];
  roc: { group: string; method: EvalMethod; auc: number | null; points: [number, number, number][] }[];
  floor: typeof PAPER_FLOOR;
  meetsFloor: Record<string, boolean | null>;
  /**
   * The trade-off an operator makes with the pipeline's thresholdScale setting: raw nose-scratching figures
   * and the held-out real frames flagged, at multiples of the calibrated thresholds. Reported, not used to
   * pick the defaults (that would be tuning on the test set).
   */
  thresholdScaleSweep: {
    scale: number;
    noseRecall: number | null;
    nosePrecision: number | null;
    realHeldOutFlagged: number;
  }[];
  /**
   * The trade-off of the lookahead (the display delay; the live view's ?lookahead=): raw nose-scratching
   * figures and the held-out real frames flagged with the scores looking that many frames ahead, the
   * calibrated thresholds unchanged. Reported, not used to pick the default.
   */
  lookaheadSweep: { lookahead: number; delaySeconds: number; nose: EvalSummary; realHeldOutFlagged: number }[];
  /**
   * Calibration to one operator (decorum calibrate, the eval view's Calibrate) on each real recording
   * (every split: the mechanism, not a held-out figure): the thresholds lifted on its first half, its
   * second half's frames flagged before and after,
   * and nose-scratching recall on the synthetic test split with that person's thresholds (what the lift
   * costs in detection). The halves are 2.5-3 s, under the CLI's 5 s minimum, which is waived here.
   */
  /**
   * Every real recording as each source we read would have produced it (src/io/source-views), the
   * pipeline's replaced share (every frame is polite, so every replaced frame is a false alarm) and
   * the joints behind it; the recordings of the training and validation splits (and their views) were
   * used in training or calibration, the test split's were not.
   */
  realViews: {
    recording: string;
    split: string;
    view: string;
    frames: number;
    present: number;
    flagged: number;
    share: number | null;
    topJoints: { joint: string; frames: number }[];
  }[];
  /**
   * The corrected motion judged (src/eval/output-quality): per scenario of the test split and per real
   * recording (every split), the output measures of `decorum score`'s summary.output, worst case named.
   */
  outputQuality?: { scenarios: OutputQualityRow[]; real: OutputQualityRow[] };
  operatorCalibration: {
    recording: string;
    split: string;
    calibrationFrames: number;
    raised: string[];
    secondHalf: { frames: number; flaggedBefore: number; flaggedAfter: number };
    noseRecall: number | null;
    nosePrecision: number | null;
  }[];
}

interface Scored {
  item: DatasetItem;
  loaded: LoadedItem;
  /** Pipeline output (both methods' joint scores; part flags of the proposed method). */
  scores: RecordingScores;
}

const METHODS: readonly EvalMethod[] = ['proposed', 'baseline'];

/** Groups of the table: nose scratching alone (as the paper), then each other inappropriate scenario. */
export function groupOf(item: DatasetItem): string {
  return item.scenario === 'nose-scratch' ? 'nose scratching' : item.scenario;
}

export async function evaluate(
  modelsDir: string,
  dataDir: string,
  quick: boolean,
  log = (_: string) => {},
): Promise<Evaluation> {
  const models = await loadModels(fsModelSource(modelsDir));
  const manifest = JSON.parse(readFileSync(join(dataDir, 'manifest.json'), 'utf8')) as DatasetManifest;
  const plan = planDataset(quick);
  const settings = validateSettings({ ...DEFAULT_SETTINGS });

  const scoreItems = async (items: DatasetItem[]): Promise<Scored[]> => {
    const out: Scored[] = [];
    for (const item of items) {
      const loaded = await loadItem(item, readLabanotation);
      const scores = await scoreForEvaluation(loaded.recording, models, { ...settings, method: 'proposed' });
      out.push({ item, loaded, scores });
      log(`  scored ${item.name} (${loaded.rows.frames} frames)`);
    }
    return out;
  };
  const test = await scoreItems(plan.filter((i) => i.split === 'test' && i.source === 'synth'));
  const realAll = await scoreItems(plan.filter((i) => i.source === 'labanotation' && !i.mirror && !i.as));
  checkAgainstManifest([...test, ...realAll.filter((s) => s.item.split === 'test')], plan, manifest);

  const rows: EvalRow[] = [];
  const rocs: Evaluation['roc'] = [];
  const addRows = (group: string, members: Scored[]): void => {
    for (const method of METHODS) {
      const r = summarise(members, method, settings);
      rows.push({
        method,
        group,
        scenarios: [...new Set(members.map((m) => m.item.scenario))],
        recordings: members.length,
        ...r.row,
      });
      if (group === 'nose scratching' || group === 'all inappropriate behaviours')
        rocs.push({ group, method, auc: r.roc.auc, points: thinRoc(r.roc) });
    }
  };
  const bad = test.filter((s) => !s.item.appropriate);
  const groups = [...new Set(bad.map((s) => groupOf(s.item)))].sort((a, b) =>
    a === 'nose scratching' ? -1 : b === 'nose scratching' ? 1 : a.localeCompare(b),
  );
  for (const g of groups)
    addRows(
      g,
      bad.filter((s) => groupOf(s.item) === g),
    );
  if (bad.length)
    addRows(
      'all inappropriate behaviours',
      bad.filter((s) => s.item.scenario !== 'day'),
    );
  const good = test.filter((s) => s.item.appropriate);
  if (good.length) addRows('appropriate scenarios only', good);

  const real: RealRow[] = [];
  for (const method of METHODS) {
    real.push(
      realRow(
        'labanotation held out (test split)',
        method,
        realAll.filter((s) => s.item.split === 'test'),
        false,
        settings,
      ),
    );
    real.push(realRow('labanotation, all 7 (train and validation ones included)', method, realAll, true, settings));
  }

  const nose = rows.find((r) => r.method === 'proposed' && r.group === 'nose scratching')?.summary ?? null;
  const heldOut = real.find((r) => r.method === 'proposed' && !r.seenInTraining)!;
  const meets = (v: number | null | undefined, floor: number): boolean | null =>
    v === null || v === undefined ? null : v >= floor;
  const noseMembers = bad.filter((s) => groupOf(s.item) === 'nose scratching');
  const heldOutReal = realAll.filter((s) => s.item.split === 'test');
  const thresholdScaleSweep = [0.25, 0.5, 0.75, 1, 1.5, 2, 3].map((scale) => {
    const scaled = { ...settings, thresholdScale: scale };
    const nose = summarise(noseMembers, 'proposed', scaled).row.summary;
    return {
      scale,
      noseRecall: nose.recall,
      nosePrecision: nose.precision,
      realHeldOutFlagged: realRow('', 'proposed', heldOutReal, false, scaled).fraction,
    };
  });
  const calibrated = models.thresholds.lookaheadFrames ?? 0;
  const lookaheadSweep: Evaluation['lookaheadSweep'] = [];
  for (const lookahead of new Set([0, Math.round(calibrated / 2), calibrated])) {
    const rescore = async (members: Scored[]): Promise<Scored[]> => {
      const out: Scored[] = [];
      for (const m of members) {
        const scores =
          lookahead === calibrated
            ? m.scores
            : await scoreForEvaluation(m.loaded.recording, models, { ...settings, method: 'proposed' }, { lookahead });
        out.push({ ...m, scores });
      }
      return out;
    };
    lookaheadSweep.push({
      lookahead,
      delaySeconds: lookahead / 30,
      nose: summarise(await rescore(noseMembers), 'proposed', settings).row.summary,
      realHeldOutFlagged: realRow('', 'proposed', await rescore(heldOutReal), false, settings).fraction,
    });
    log(
      `  lookahead ${lookahead}: nose recall ${lookaheadSweep.at(-1)!.nose.recall}, real held out ${lookaheadSweep.at(-1)!.realHeldOutFlagged}`,
    );
  }
  const operatorCalibration: Evaluation['operatorCalibration'] = realAll.map((m) => {
    const rs = m.scores;
    const half = Math.floor(rs.frameCount / 2);
    const rows: Float32Array[] = [];
    for (let f = 0; f < half; f++)
      if (rs.present[f]) rows.push(rs.proposed.subarray(f * JOINT_COUNT, (f + 1) * JOINT_COUNT));
    const base = Float64Array.from(rs.modelThresholds, (v) => v * settings.thresholdScale);
    const cal = calibrateThresholds(rows, base, { minFrames: 1 });
    const own = { ...settings, thresholds: cal.thresholds.map((v) => v / settings.thresholdScale) };
    const share = (s: PipelineSettings): { frames: number; flagged: number } => {
      const fs = frameScores(rs.proposed, baseThresholds('proposed', s, rs.modelThresholds));
      let frames = 0;
      let flagged = 0;
      for (let f = half; f < rs.frameCount; f++) {
        if (Number.isNaN(fs[f]!)) continue;
        frames++;
        if (fs[f]! >= operatingThreshold('proposed', s)) flagged++;
      }
      return { frames, flagged };
    };
    const before = share(settings);
    const after = share(own);
    const nose = summarise(noseMembers, 'proposed', own).row.summary;
    log(
      `  operator calibration on ${m.item.name}: second half ${before.flagged} -> ${after.flagged} of ${before.frames} flagged, nose recall ${nose.recall}`,
    );
    return {
      recording: m.item.name,
      split: m.item.split,
      calibrationFrames: cal.frames,
      raised: cal.raised.map((j) => JOINT_NAMES[j]!),
      secondHalf: { frames: before.frames, flaggedBefore: before.flagged, flaggedAfter: after.flagged },
      noseRecall: nose.recall,
      nosePrecision: nose.precision,
    };
  });
  const realViews: Evaluation['realViews'] = [];
  for (const m of realAll) {
    for (const view of ['as recorded', ...SOURCE_VIEWS] as const) {
      const rec =
        view === 'as recorded'
          ? m.loaded.recording
          : await asSource(m.loaded.recording, view, { depthNoise: true, seed: 1 });
      const r = await flaggedShare(rec, models, settings);
      realViews.push({
        recording: m.item.name,
        split: m.item.split,
        view,
        frames: r.frames,
        present: r.present,
        flagged: r.flagged,
        share: r.share,
        topJoints: r.joints.slice(0, 3),
      });
    }
    log(
      `  real views of ${m.item.name}: ${realViews
        .slice(-1 - SOURCE_VIEWS.length)
        .map((v) => `${v.view} ${v.flagged}/${v.present}`)
        .join(', ')}`,
    );
  }
  log('  judging the corrected motion');
  const judged = async (members: Scored[]): Promise<JudgedRecording[]> => {
    const out: JudgedRecording[] = [];
    for (const m of members)
      out.push({
        name: m.item.name,
        fps: m.loaded.recording.fps,
        report: await judgeRecording(m.loaded.recording, models, settings),
      });
    return out;
  };
  const testJudged = await judged(test);
  const realJudged = await judged(realAll);
  const byName = (names: Scored[]): JudgedRecording[] =>
    testJudged.filter((j) => names.some((m) => m.item.name === j.name));
  const outputQuality: Evaluation['outputQuality'] = {
    scenarios: [
      ...[...groups, ...new Set(good.map((m) => groupOf(m.item)))].map((g) =>
        outputQualityRow(g, byName(test.filter((m) => groupOf(m.item) === g))),
      ),
      outputQualityRow('all test recordings', testJudged),
    ],
    real: [
      ...realJudged.map((j) => outputQualityRow(j.name, [j])),
      outputQualityRow('all real recordings', realJudged),
    ],
  };

  return {
    split: 'test',
    flagging: FLAGGING,
    outputQuality,
    realViews,
    thresholdScaleSweep,
    lookaheadSweep,
    operatorCalibration,
    settings,
    rows,
    real,
    roc: rocs,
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
  'each test recording runs through the runtime pipeline (src/pipeline via src/eval/recording-eval.ts, default settings). ' +
  'Raw figures: frame score = max_j score_j / threshold_j (src/eval/frame-score.ts), flagged when >= the operating ' +
  'threshold (1 = as calibrated); AUC over that score. "Replaced": the frames in which the pipeline actually replaced a ' +
  'part after hysteresis and minimum dwell, with the default method (proposed); the pipeline runs once per ' +
  'recording, so the baseline row has raw figures only. Frames with nobody tracked are left out';

function summarise(
  members: Scored[],
  method: EvalMethod,
  settings: PipelineSettings,
): { row: Omit<EvalRow, 'method' | 'group' | 'scenarios' | 'recordings'>; roc: Roc } {
  const scores: number[] = [];
  const truth: number[] = [];
  const repl: number[] = [];
  const incl: number[] = [];
  let partHit = 0;
  let partAll = 0;
  const threshold = operatingThreshold(method, settings);
  for (const m of members) {
    const rs = m.scores;
    const joint = method === 'proposed' ? rs.proposed : rs.baseline;
    const base = baseThresholds(method, settings, rs.modelThresholds);
    const fs = frameScores(joint, base);
    const ps = partScores(joint, base);
    const mask = frameMask(m.loaded.labels);
    const parts = m.loaded.parts;
    const replaced = replacedMask(rs);
    for (let f = 0; f < fs.length; f++) {
      for (let p = 0; p < PART_COUNT; p++) {
        if (!parts[f * PART_COUNT + p] || Number.isNaN(ps[f * PART_COUNT + p]!)) continue;
        partAll++;
        if (ps[f * PART_COUNT + p]! >= threshold) partHit++;
      }
      scores.push(fs[f]!);
      truth.push(mask[f]!);
      repl.push(replaced[f]!);
      incl.push(rs.present[f]!);
    }
  }
  const { summary, roc } = evaluateScores(scores, truth, threshold);
  const rm = metrics(confusion(repl, truth, incl));
  return {
    row: {
      summary,
      replaced:
        method === 'proposed'
          ? {
              tp: rm.tp,
              fp: rm.fp,
              tn: rm.tn,
              fn: rm.fn,
              recall: rm.recall,
              precision: rm.precision,
              accuracy: rm.accuracy,
            }
          : null,
      partRecall: partAll ? partHit / partAll : null,
    },
    roc,
  };
}

function realRow(
  group: string,
  method: EvalMethod,
  members: Scored[],
  seen: boolean,
  settings: PipelineSettings,
): RealRow {
  let frames = 0;
  let flagged = 0;
  let replaced = 0;
  const threshold = operatingThreshold(method, settings);
  for (const m of members) {
    const rs = m.scores;
    const fs = frameScores(
      method === 'proposed' ? rs.proposed : rs.baseline,
      baseThresholds(method, settings, rs.modelThresholds),
    );
    const rm = replacedMask(rs);
    for (let f = 0; f < fs.length; f++) {
      if (Number.isNaN(fs[f]!)) continue;
      frames++;
      if (fs[f]! >= threshold) flagged++;
      if (rm[f]) replaced++;
    }
  }
  return {
    group,
    method,
    recordings: members.map((m) => m.item.name),
    frames,
    flagged,
    fraction: frames ? flagged / frames : 0,
    replaced: method === 'proposed' ? replaced : null,
    replacedFraction: method === 'proposed' ? (frames ? replaced / frames : 0) : null,
    seenInTraining: seen,
  };
}

/** ROC thinned for the card: [fpr, tpr, threshold], a point at least every 0.01 of either axis. */
function thinRoc(roc: Roc): [number, number, number][] {
  const out: [number, number, number][] = [];
  let lastF = -1;
  let lastT = -1;
  roc.points.forEach((p, i) => {
    if (i === 0 || i === roc.points.length - 1 || p.fpr - lastF >= 0.01 || p.tpr - lastT >= 0.01) {
      out.push([round(p.fpr), round(p.tpr), p.threshold === Infinity ? 1e9 : round(p.threshold)]);
      lastF = p.fpr;
      lastT = p.tpr;
    }
  });
  return out;
}

const round = (v: number): number => Math.round(v * 1e5) / 1e5;

/** One recording through the pipeline (proposed, default settings) with its output judged. */
async function judgeRecording(rec: LoadedItem['recording'], models: Models, settings: PipelineSettings) {
  const s = { ...settings, method: 'proposed' as const };
  const shown = new OutputRecorder(rec);
  await scoreRecording(rec, models, s, (f) => shown.add(f));
  return judgeOutput(inputTrack(rec), shown.finish(), models, s);
}

/** The regenerated test data must be the data the manifest describes (same code, same seeds). */
function checkAgainstManifest(test: Scored[], plan: DatasetItem[], manifest: DatasetManifest): void {
  const rows = manifest.splits.test.recordings;
  const planned = plan.filter((i) => i.split === 'test').map((i) => i.name);
  if (rows.map((r) => r.name).join('\n') !== planned.join('\n'))
    throw new Error('evaluate: the test plan differs from the exported manifest');
  const all = new Float32Array(manifest.splits.test.features.shape[0]! * FEATURE_SIZE);
  for (const s of test) {
    const r = rows.find((x) => x.name === s.item.name)!;
    if (r.frames !== s.loaded.rows.frames)
      throw new Error(`evaluate: ${s.item.name} has ${s.loaded.rows.frames} frames, the manifest ${r.frames}`);
    all.set(s.loaded.rows.features, r.start * FEATURE_SIZE);
  }
  if (sha256(float32LE(all)) !== manifest.splits.test.features.sha256) {
    throw new Error(
      'evaluate: regenerated test features differ from the exported ones (generator or encoder changed since the export?)',
    );
  }
}

export async function writeEvaluation(modelsDir: string, evaluation: Evaluation): Promise<void> {
  const path = join(modelsDir, 'model-card.json');
  const card = JSON.parse(readFileSync(path, 'utf8')) as Record<string, unknown>;
  card.evaluation = evaluation;
  writeFileSync(path, JSON.stringify(card, null, 1) + '\n');
  writeFileSync(join(modelsDir, 'MODEL_CARD.md'), renderModelCard(card));
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const args = process.argv.slice(2);
  const opt = (n: string): string | undefined => {
    const i = args.indexOf(n);
    return i >= 0 ? args[i + 1] : undefined;
  };
  const modelsDir = opt('--models');
  const dataDir = opt('--data');
  if (!modelsDir || !dataDir) {
    console.error('usage: tsx src/training/node/evaluate-models.ts --models <dir> --data <dir> [--quick]');
    process.exit(2);
  }
  const ev = await evaluate(modelsDir, dataDir, args.includes('--quick'), (s) => console.log(s));
  const fmt = (v: number | null): string => (v === null ? 'n/a' : v.toFixed(3));
  for (const r of ev.rows) {
    const s = r.summary;
    console.log(
      `${r.method.padEnd(8)} ${r.group.padEnd(28)} tp ${s.tp} fp ${s.fp} tn ${s.tn} fn ${s.fn} recall ${fmt(s.recall)} ` +
        `precision ${fmt(s.precision)} accuracy ${fmt(s.accuracy)} auc ${fmt(s.auc)} | replaced recall ${fmt(r.replaced?.recall ?? null)} precision ${fmt(r.replaced?.precision ?? null)}`,
    );
  }
  for (const r of ev.operatorCalibration) {
    console.log(
      `operator calibration, ${r.recording}: second half ${r.secondHalf.flaggedBefore} -> ${r.secondHalf.flaggedAfter} of ${r.secondHalf.frames} frames flagged, nose recall ${fmt(r.noseRecall)}`,
    );
  }
  for (const r of ev.thresholdScaleSweep)
    console.log(
      `thresholdScale ${r.scale}: nose recall ${fmt(r.noseRecall)} precision ${fmt(r.nosePrecision)}, held-out real flagged ${fmt(r.realHeldOutFlagged)}`,
    );
  for (const r of ev.real)
    console.log(
      `real ${r.method.padEnd(8)} ${r.group}: ${r.flagged}/${r.frames} flagged (${fmt(r.fraction)}), replaced ${fmt(r.replacedFraction)}`,
    );
  await writeEvaluation(modelsDir, ev);
  console.log(`evaluation written to ${join(modelsDir, 'model-card.json')} and MODEL_CARD.md`);
}
