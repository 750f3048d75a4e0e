import type { OutputMeasure, OutputReport } from './judge.js';

/** One recording's output judged, named for the model card. */
export interface JudgedRecording {
  name: string;
  fps: number;
  report: OutputReport;
}

/** The output measures over a group of recordings (a scenario of the test split, or real recordings). */
export interface OutputQualityRow {
  group: string;
  recordings: number;
  frames: number;
  /** Frames where some part followed a segment while someone was tracked. */
  replacedFrames: number;
  flaggedFrames: number;
  /** flaggedFrames over frames. */
  flaggedShare: number;
  worstSeamStepRatio: number;
  addedGestures: number;
  interpenetrationFrames: number;
  footSlideMm: number;
  jointLimitFrames: number;
  worstHandRiseM: number;
  /** The largest seam step of the group: recording, second, joint, ratio. */
  worstSeam: { recording: string; time: number; joint: string; ratio: number } | null;
  /** The highest per-frame output score of the group and what it was. */
  worst: { recording: string; time: number; measure: OutputMeasure; score: number } | null;
}

/** Sums the counts and keeps the worst of each ratio, naming where it happened. */
export function outputQualityRow(group: string, judged: readonly JudgedRecording[]): OutputQualityRow {
  const row: OutputQualityRow = {
    group,
    recordings: judged.length,
    frames: 0,
    replacedFrames: 0,
    flaggedFrames: 0,
    flaggedShare: 0,
    worstSeamStepRatio: 0,
    addedGestures: 0,
    interpenetrationFrames: 0,
    footSlideMm: 0,
    jointLimitFrames: 0,
    worstHandRiseM: 0,
    worstSeam: null,
    worst: null,
  };
  for (const { name, fps, report: r } of judged) {
    const s = r.summary;
    row.frames += r.frameScore.length;
    row.replacedFrames += r.replacedFrames;
    row.flaggedFrames += s.flaggedFrames;
    row.addedGestures += s.addedGestures;
    row.interpenetrationFrames += s.interpenetrationFrames;
    row.jointLimitFrames += r.jointLimitFrames;
    row.footSlideMm = Math.max(row.footSlideMm, s.footSlideMm);
    row.worstHandRiseM = Math.max(row.worstHandRiseM, r.worstHandRiseM);
    if (r.worstSeam && s.worstSeamStepRatio > row.worstSeamStepRatio) {
      row.worstSeamStepRatio = s.worstSeamStepRatio;
      row.worstSeam = {
        recording: name,
        time: r.worstSeam.frame / fps,
        joint: r.worstSeam.joint,
        ratio: s.worstSeamStepRatio,
      };
    }
    if (r.worst && r.worst.score > (row.worst?.score ?? 0))
      row.worst = { recording: name, time: r.worst.frame / fps, measure: r.worst.measure, score: r.worst.score };
  }
  row.flaggedShare = row.frames ? row.flaggedFrames / row.frames : 0;
  return row;
}

/** The model card's section on the output, as markdown lines (rows as evaluate.ts stores them). */
export function outputQualityMarkdown(section: {
  scenarios: readonly OutputQualityRow[];
  real: readonly OutputQualityRow[];
}): string[] {
  const f = (v: number, d = 3): string => (Number.isFinite(v) ? v.toFixed(d) : 'n/a');
  const where = (w: OutputQualityRow['worst']): string =>
    w ? `${w.measure} ${f(w.score, 2)}, ${w.recording} at ${f(w.time, 1)} s` : '-';
  const seam = (w: OutputQualityRow['worstSeam'], ratio: number): string =>
    w ? `${f(ratio, 2)} (${w.joint}, ${w.recording} at ${f(w.time, 1)} s)` : f(ratio, 2);
  const L: string[] = [
    'The corrected motion itself, judged as the customer sees it (src/eval/output-quality; `decorum score` prints the same',
    'measures per recording as `summary.output`). Goals: output flagged by our own detector 0 frames (every shown joint read',
    "as measured, the sensor's own guesses too, but for a joint the source never measures, such as a reader's placed hand tip,",
    'which is left out as the detector leaves it out on the input); the largest joint step at',
    "a seam (every replacement edge and blend, geodesic angle between consecutive local rotations) at most the same joint's own",
    "99th-percentile input step, or its source's own step that frame when larger (ratio <= 1); no replaced frame playing a",
    'wave, point, bow or guide the operator is not making;',
    "no frame where a replaced arm's forearm or hand reaches the torso's or head's core (capsules 4 cm around the skeleton's",
    "lines); a replaced leg's ankle not sliding while the operator's is planted (largest slide over one planted run, mm).",
    "Joint limits: frames where a replaced joint breaks the baseline's bend or hinge limits. Hand rise: how much higher a",
    "replaced hand went than the operator's own in the 3 s before. Worst: the highest per-frame output score (1 = at a goal's",
    'limit, 2 = a yes/no goal missed).',
    '',
  ];
  const table = (title: string, rows: readonly OutputQualityRow[]): void => {
    L.push(`${title}:`, '');
    L.push(
      '| group | recordings | frames | replaced | output flagged | worst seam step ratio | added gestures | interpenetration | foot slide mm | joint limits | hand rise m | worst moment |',
    );
    L.push('|---|---|---|---|---|---|---|---|---|---|---|---|');
    for (const r of rows) {
      L.push(
        `| ${r.group} | ${r.recordings} | ${r.frames} | ${r.replacedFrames} | ${r.flaggedFrames} (${f(r.flaggedShare)}) | ${seam(r.worstSeam, r.worstSeamStepRatio)} | ` +
          `${r.addedGestures} | ${r.interpenetrationFrames} | ${f(r.footSlideMm, 1)} | ${r.jointLimitFrames} | ${f(r.worstHandRiseM, 2)} | ${where(r.worst)} |`,
      );
    }
    L.push('');
  };
  table('Test split, per scenario (proposed method, default settings)', section.scenarios);
  table('Real Labanotation recordings', section.real);
  return L;
}
