import { Chart, Legend, LineElement, LinearScale, PointElement, ScatterController, Tooltip, type ChartDataset } from 'chart.js';
import { JOINT_COUNT, PART_NAMES, type PartName } from '../../core/skeleton/joints.js';
import { cohensKappa, disagreements, partKappas, type Kappa } from '../../eval/agreement.js';
import type { EvalSummary } from '../../eval/evaluate.js';
import { EVAL_METHODS, operatingThreshold, withOperatingThreshold, type EvalMethod } from '../../eval/operating-point.js';
import { evaluateMethod, type MethodEvaluation, type RecordingScores } from '../../eval/recording-eval.js';
import { pickThreshold, type RocPoint } from '../../eval/roc.js';
import { frameMask, partMask, type LabelFile } from '../../labels/label-file.js';
import { MODEL_CARD_FILE, parseModelCard } from '../../models/card.js';
import { serializeSettings } from '../../pipeline/settings.js';
import type { AppStore } from '../app-state.js';
import { h } from '../dom.js';
import { fmt, fmtRange, onLocale, t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import { outputTable, worstMomentText } from '../panel/output-measures.js';
import { calibrateOperator } from '../scoring/calibrate-operator.js';
import { downloadText } from './download.js';
import type { LabelMode } from './label-mode.js';

Chart.register(ScatterController, LineElement, PointElement, LinearScale, Tooltip, Legend);

/**
 * The evaluation view: the current annotator's labels against both methods' frame scores, as `eval`
 * computes them (src/eval/recording-eval.ts, the same code): confusion matrices, recall, precision,
 * accuracy, ROC curves with AUC side by side; an operating threshold picked on the curve or by a target,
 * which becomes the pipeline's setting; calibration of the thresholds to the operator of this take
 * (src/pipeline/operator-calibration.ts, the same code as `decorum calibrate`); and agreement with
 * another annotator (Cohen's kappa, where they disagree).
 */
type PickMode = 'recall' | 'precision' | 'youden';
/**
 * The chart draws in the app's own type (Inter and Noto Sans JP, served by the app; app.css --font), never
 * Chart.js's default Helvetica/Arial: where no Japanese system font exists those draw Japanese as boxes.
 */
const APP_FONT = '"Inter Variable", "Noto Sans JP Variable", system-ui, sans-serif';
const MAX_CHART_POINTS = 600;

export class EvalView {
  private readonly body: HTMLElement;
  private readonly status: HTMLElement;
  private readonly chartBox: HTMLElement;
  private readonly blocks = new Map<EvalMethod, HTMLElement>();
  private readonly pickMethod: HTMLSelectElement;
  private readonly pickMode: HTMLSelectElement;
  private readonly pickValue: HTMLInputElement;
  private readonly pickResult: HTMLElement;
  private readonly applyButton: HTMLButtonElement;
  private readonly compareSelect: HTMLSelectElement;
  private readonly agreeOut: HTMLElement;
  private readonly calibrateOut: HTMLElement;
  private readonly calibrateButton: HTMLButtonElement;
  /** The output measures of the labelled recording, beside the detector's confusion matrices. */
  private readonly outputBox: HTMLElement;
  readonly element: HTMLDialogElement;
  private chart: Chart<'scatter'> | null = null;
  private chartPoints: RocPoint[][] = [];
  private modelThresholds: Float32Array | null = null;
  private modelError: string | null = null;
  private results: Partial<Record<EvalMethod, MethodEvaluation>> = {};
  private picked: Record<EvalMethod, number | null> = { proposed: null, baseline: null };
  private scoringDone = false;
  private compareName = '';
  private compareLabels: LabelFile | null = null;
  private pending = 0;
  /** The chart's text whose glyphs were asked for (see loadChartGlyphs). */
  private glyphsAsked = '';

  constructor(private readonly store: AppStore, private readonly labels: LabelMode, private readonly modelsUrl: string) {
    this.status = h('p', { class: 'eval-note eval-status', attrs: { role: 'status' } });
    this.chartBox = h('div', { class: 'eval-chart' });
    const canvas = h('canvas', { attrs: { role: 'img' }, aria: 'eval.rocLabel' });
    this.chartBox.append(canvas);
    for (const m of EVAL_METHODS) this.blocks.set(m, h('section', { class: 'eval-method', attrs: { 'data-method': m } }));
    this.outputBox = h('section', { class: 'eval-method eval-output', attrs: { 'data-testid': 'eval-output' } });

    this.pickMethod = h('select', { class: 'select', aria: 'eval.pickMethod' },
      ...EVAL_METHODS.map((m) => h('option', { attrs: { value: m }, i18n: `eval.${m}` as StringKey })));
    this.pickMode = h('select', { class: 'select', aria: 'eval.pickBy' },
      h('option', { attrs: { value: 'recall' }, i18n: 'eval.byRecall' }),
      h('option', { attrs: { value: 'precision' }, i18n: 'eval.byPrecision' }),
      h('option', { attrs: { value: 'youden' }, i18n: 'eval.byYouden' }));
    this.pickValue = h('input', { class: 'text-input', aria: 'eval.target', attrs: { type: 'number', min: 0, max: 1, step: 0.01, value: '0.9' } });
    this.pickMode.addEventListener('change', () => (this.pickValue.disabled = this.pickMode.value === 'youden'));
    const pickButton = smallButton('eval.pick', () => this.pickByTarget());
    this.applyButton = smallButton('eval.apply', () => this.applyPick());
    const exportButton = smallButton('eval.exportSettings', () =>
      downloadText('decorum-settings.json', serializeSettings(this.store.settings) + '\n', 'application/json'));
    this.pickResult = h('span', { class: 'eval-pick-result' });

    this.calibrateButton = smallButton('eval.calibrate', () => this.calibrate());
    this.calibrateButton.dataset.testid = 'eval-calibrate';
    this.calibrateOut = h('p', { class: 'eval-note', attrs: { role: 'status', 'data-testid': 'eval-calibrated' } });

    this.compareSelect = h('select', { class: 'select', aria: 'eval.compareWith' });
    this.compareSelect.addEventListener('change', () => void this.setCompare(this.compareSelect.value));
    this.agreeOut = h('div', { class: 'eval-agree-out' });

    this.body = h('div', { class: 'eval-body' },
      this.status,
      h('div', { class: 'eval-grid' },
        h('div', {}, this.chartBox, h('p', { class: 'eval-note', i18n: 'eval.rocHint' })),
        h('div', { class: 'eval-methods' }, ...this.blocks.values(), this.outputBox)),
      h('div', { class: 'eval-pick' },
        h('span', { i18n: 'eval.pickTitle' }), this.pickMethod, this.pickMode, this.pickValue, pickButton,
        this.pickResult, this.applyButton, exportButton),
      h('p', { class: 'eval-note', i18n: 'eval.definition' }),
      h('section', { class: 'eval-calibrate' },
        h('h3', { i18n: 'eval.calibrateTitle' }),
        h('p', { class: 'eval-note', i18n: 'eval.calibrateHint' }),
        this.calibrateButton, this.calibrateOut),
      h('section', { class: 'eval-agree' },
        h('h3', { i18n: 'eval.agreement' }),
        h('label', { class: 'label-field' }, h('span', { i18n: 'eval.compareWith' }), this.compareSelect),
        this.agreeOut));
    // A dialog over the app rather than another bottom panel: the stage keeps its room while labelling.
    const close = h('button', { class: 'btn btn-small', i18n: 'eval.close', attrs: { type: 'button', 'data-testid': 'eval-close' } });
    close.addEventListener('click', () => this.close());
    this.element = h('dialog', { class: 'card card-eval eval-dialog', attrs: { 'aria-labelledby': 'ev-h', 'data-testid': 'eval-dialog' } },
      h('header', { class: 'card-head' }, h('h2', { id: 'ev-h', i18n: 'eval.title' }), close), this.body);
    document.body.append(this.element);
    labels.addHeaderButton(smallButton('eval.open', () => this.open()), 'eval-open');

    canvas.addEventListener('click', (e) => this.pickOnChart(e));
    labels.onLabels(() => {
      void this.refreshAnnotators();
      this.schedule();
    });
    store.on('progress', (p) => {
      this.scoringDone = p.done;
      this.schedule();
    });
    store.on('recording', () => {
      this.scoringDone = false;
      this.picked = { proposed: null, baseline: null };
      this.compareName = '';
      this.compareLabels = null;
      this.labels.setCompare(null);
      this.schedule();
    });
    store.on('settings', () => this.schedule());
    store.on('output', () => this.renderOutput());
    onLocale(() => this.render());
    this.render();
  }

  get isOpen(): boolean {
    return this.element.open;
  }

  open(): void {
    const d = this.element as HTMLDialogElement;
    if (!d.open) d.showModal();
    void this.ensureThresholds().then(() => this.render());
    void this.refreshAnnotators();
    this.schedule();
  }

  close(): void {
    this.element.close();
  }

  /** Recomputes on the next frame (several events often arrive together). */
  private schedule(): void {
    if (this.pending) return;
    this.pending = requestAnimationFrame(() => {
      this.pending = 0;
      void this.compute();
    });
  }

  private async ensureThresholds(): Promise<Float32Array | null> {
    if (this.modelThresholds || this.modelError) return this.modelThresholds;
    try {
      const url = new URL(MODEL_CARD_FILE, this.modelsUrl).href;
      const res = await fetch(url);
      if (!res.ok) throw new Error(`${url}: HTTP ${res.status}`);
      this.modelThresholds = Float32Array.from(parseModelCard(await res.text(), url).thresholds.joint);
    } catch (e) {
      this.modelError = (e as Error).message;
    }
    return this.modelThresholds;
  }

  private async compute(): Promise<void> {
    this.results = {};
    const labels = this.labels.evalLabels()?.labels ?? null;
    const track = this.store.track;
    if (!labels || !track || !this.scoringDone || !this.isOpen) {
      this.render();
      return;
    }
    const thresholds = await this.ensureThresholds();
    if (!thresholds) {
      this.render();
      return;
    }
    // The track holds exactly the pipeline's outputs (scoreRecording); unscored frames are NaN, as in `eval`.
    const n = track.frameCount;
    const scores: RecordingScores = {
      frameCount: n,
      present: track.present.slice(),
      proposed: track.scores.slice(),
      baseline: track.baselineScores.slice(),
      partFlags: track.partFlags.slice(),
      modelThresholds: thresholds,
    };
    for (let f = 0; f < n; f++) {
      if (scores.present[f]) continue;
      scores.proposed.fill(NaN, f * JOINT_COUNT, (f + 1) * JOINT_COUNT);
      scores.baseline.fill(NaN, f * JOINT_COUNT, (f + 1) * JOINT_COUNT);
    }
    for (const m of EVAL_METHODS) {
      const at = this.picked[m] ?? operatingThreshold(m, this.store.settings);
      this.results[m] = evaluateMethod(scores, labels, m, this.store.settings, at);
    }
    this.render();
  }

  private render(): void {
    const against = this.labels.evalLabels();
    const labels = against?.labels ?? null;
    const positives = labels ? frameMask(labels).reduce((a, b) => a + b, 0) : 0;
    const name = (against ? against.name : this.labels.annotator) || t('label.unnamed');
    if (this.modelError) this.status.textContent = t('eval.noModels', { message: this.modelError });
    else if (!this.store.track || !labels) this.status.textContent = t('eval.noRecording');
    else if (!this.scoringDone) this.status.textContent = t('eval.waiting');
    else if (!positives) this.status.textContent = t('eval.needLabels', { name });
    else this.status.textContent = t(against?.shipped ? 'eval.againstShipped' : 'eval.against', { name, count: positives, total: labels.frameCount });
    this.element.dataset.against = against?.shipped ? 'sample' : 'mine';
    const data: Record<string, EvalSummary> = {};
    for (const m of EVAL_METHODS) {
      const r = this.results[m];
      if (r) data[m] = r.summary;
      this.renderBlock(m, r ?? null);
    }
    this.element.dataset.eval = JSON.stringify(data);
    this.element.dataset.ready = String(Object.keys(data).length === EVAL_METHODS.length);
    this.applyButton.disabled = this.picked[this.pickMethod.value as EvalMethod] === null;
    this.renderChart();
    this.renderOutput();
  }

  private renderOutput(): void {
    const v = this.store.track?.output ?? null;
    this.outputBox.dataset.ready = String(v !== null);
    const worst = v ? worstMomentText(v, this.store.fps) : null;
    this.outputBox.replaceChildren(h('h3', { i18n: 'eval.output' }), h('p', { class: 'eval-note', i18n: 'eval.outputNote' }),
      ...(v ? [outputTable(v), h('p', { class: 'eval-note', text: worst ?? t('panel.output.clean') })]
        : [h('p', { class: 'eval-note', text: this.store.track ? t('panel.output.pending') : '—' })]));
  }

  private renderBlock(m: EvalMethod, r: MethodEvaluation | null): void {
    const block = this.blocks.get(m)!;
    const title = h('h3', { i18n: `eval.${m}` as StringKey });
    if (!r) {
      block.replaceChildren(title, h('p', { class: 'eval-note', text: '—' }));
      return;
    }
    const s = r.summary;
    const picked = this.picked[m] !== null;
    const row = (key: StringKey, v: string) => h('tr', {}, h('td', { i18n: key }), h('td', { text: v }));
    const metrics = h('table', { class: 'eval-table' },
      h('tbody', {},
        row('eval.recall', num(s.recall)),
        row('eval.precision', num(s.precision)),
        row('eval.accuracy', num(s.accuracy)),
        row('eval.auc', num(s.auc)),
        row(picked ? 'eval.thresholdPicked' : 'eval.threshold', fmt(s.threshold, 3)),
        row('eval.frames', String(s.frames))));
    const cell = (cls: string, v: number) => h('td', { class: cls, text: String(v) });
    const confusion = h('table', { class: 'eval-table confusion', attrs: { 'aria-label': t('eval.confusion') } },
      h('thead', {}, h('tr', {}, h('th', { i18n: 'eval.labelled' }), h('th', { i18n: 'eval.flagged' }), h('th', { i18n: 'eval.notFlagged' }))),
      h('tbody', {},
        h('tr', {}, h('td', { i18n: 'eval.inappropriate' }), cell('tp', s.tp), cell('fn', s.fn)),
        h('tr', {}, h('td', { i18n: 'eval.appropriate' }), cell('fp', s.fp), cell('tn', s.tn))));
    block.replaceChildren(title, metrics, h('p', { class: 'eval-note', i18n: 'eval.confusion' }), confusion,
      ...(s.skipped ? [h('p', { class: 'eval-note', text: t('eval.skipped', { count: s.skipped }) })] : []));
  }

  private renderChart(): void {
    const cs = getComputedStyle(document.documentElement);
    const family = cs.getPropertyValue('--font').trim() || APP_FONT;
    Chart.defaults.font.family = family;
    const colour = (m: EvalMethod) => cs.getPropertyValue(m === 'proposed' ? '--proposed' : '--baseline').trim() || (m === 'proposed' ? '#6a4fb3' : '#2b7bb9');
    this.chartPoints = [];
    const datasets: ChartDataset<'scatter'>[] = [];
    for (const m of EVAL_METHODS) {
      const r = this.results[m];
      const pts = r ? thin(r.roc.points) : [];
      this.chartPoints.push(pts);
      datasets.push({
        label: `${t(`eval.${m}` as StringKey)} (AUC ${num(r?.summary.auc ?? null)})`,
        data: pts.map((p) => ({ x: p.fpr, y: p.tpr })),
        showLine: true, borderColor: colour(m), backgroundColor: colour(m), borderWidth: 2, pointRadius: 0, pointHitRadius: 6,
      });
    }
    for (const m of EVAL_METHODS) {
      const r = this.results[m];
      const s = r?.summary;
      const n = s ? { x: ratio(s.fp, s.fp + s.tn), y: ratio(s.tp, s.tp + s.fn) } : null;
      datasets.push({
        label: t('eval.operating', { method: t(`eval.${m}` as StringKey) }),
        data: n ? [n] : [],
        borderColor: colour(m), backgroundColor: '#ffffff', borderWidth: 2.5, pointRadius: 6, pointHoverRadius: 7,
      });
    }
    datasets.push({ label: t('eval.chance'), data: [{ x: 0, y: 0 }, { x: 1, y: 1 }], showLine: true, borderColor: '#b9b3a8', borderDash: [4, 4], borderWidth: 1, pointRadius: 0 });
    if (!this.chart) {
      this.chart = new Chart<'scatter'>(this.chartBox.querySelector('canvas')!, {
        type: 'scatter',
        data: { datasets },
        options: {
          animation: false, responsive: true, maintainAspectRatio: false,
          scales: {
            x: { min: 0, max: 1, title: { display: true, text: t('eval.fpr') } },
            y: { min: 0, max: 1, title: { display: true, text: t('eval.tpr') } },
          },
          plugins: {
            legend: { position: 'bottom', labels: { boxWidth: 12, filter: (item) => item.datasetIndex! < EVAL_METHODS.length } },
            tooltip: {
              callbacks: {
                label: (ctx) => {
                  const p = this.chartPoints[ctx.datasetIndex]?.[ctx.dataIndex];
                  return p ? t('eval.tooltip', { threshold: fmt(p.threshold, 3), tpr: fmt(p.tpr, 3), fpr: fmt(p.fpr, 3) }) : '';
                },
              },
            },
          },
        },
      });
    } else {
      this.chart.data.datasets = datasets;
      const sc = this.chart.options.scales as { x: { title: { text: string } }; y: { title: { text: string } } };
      sc.x.title.text = t('eval.fpr');
      sc.y.title.text = t('eval.tpr');
      this.chart.update('none');
    }
    this.loadChartGlyphs(family, [t('eval.fpr'), t('eval.tpr'), ...datasets.map((d) => String(d.label ?? ''))].join(''));
  }

  /**
   * Web fonts load by unicode range when the page first uses a glyph; canvas text does not trigger that, so
   * ask for the chart's glyphs and redraw once they are there (else Japanese titles stay boxes until
   * something else on the page happens to use the same characters).
   */
  private loadChartGlyphs(family: string, text: string): void {
    const canvas = this.chartBox.querySelector('canvas')!;
    canvas.dataset.font = family;
    if (text === this.glyphsAsked || typeof document.fonts?.load !== 'function') return;
    this.glyphsAsked = text;
    canvas.dataset.glyphs = 'loading';
    document.fonts.load(`12px ${family}`, text).then(() => {
      if (text !== this.glyphsAsked) return;
      this.chart?.update('none');
      canvas.dataset.glyphs = 'loaded';
    }, () => {
      canvas.dataset.glyphs = 'failed';
    });
  }

  private pickOnChart(e: MouseEvent): void {
    if (!this.chart) return;
    const hits = this.chart.getElementsAtEventForMode(e, 'nearest', { intersect: false }, true)
      .filter((hit) => hit.datasetIndex < EVAL_METHODS.length);
    const hit = hits[0];
    if (!hit) return;
    const p = this.chartPoints[hit.datasetIndex]?.[hit.index];
    if (!p || !Number.isFinite(p.threshold)) return;
    const m = EVAL_METHODS[hit.datasetIndex]!;
    this.pickMethod.value = m;
    this.setPick(m, p.threshold);
  }

  private pickByTarget(): void {
    const m = this.pickMethod.value as EvalMethod;
    const r = this.results[m];
    if (!r) return;
    const mode = this.pickMode.value as PickMode;
    const v = Number(this.pickValue.value);
    if (mode !== 'youden' && !(v >= 0 && v <= 1)) {
      this.pickResult.textContent = t('eval.targetRange');
      return;
    }
    const p = pickThreshold(r.roc, mode === 'recall' ? { recall: v } : mode === 'precision' ? { precision: v } : { youden: true });
    if (!p) {
      this.pickResult.textContent = t('eval.noPoint');
      return;
    }
    this.setPick(m, p.threshold);
  }

  private setPick(m: EvalMethod, threshold: number): void {
    this.picked[m] = threshold;
    this.pickResult.textContent = t('eval.picked', { method: t(`eval.${m}` as StringKey), threshold: fmt(threshold, 3) });
    this.pickResult.dataset.threshold = String(threshold);
    void this.compute();
  }

  private applyPick(): void {
    const m = this.pickMethod.value as EvalMethod;
    const th = this.picked[m];
    if (th === null) return;
    try {
      const next = withOperatingThreshold(m, this.store.settings, th);
      this.picked[m] = null;
      this.store.setSettings(next);
      this.pickResult.textContent = t('eval.applied', { method: t(`eval.${m}` as StringKey), threshold: fmt(th, 3) });
    } catch (e) {
      this.pickResult.textContent = (e as Error).message;
    }
  }

  // ---- calibration to this operator ----

  /** Lifts the thresholds so this take's appropriate frames (everything not labelled) pass; as `calibrate`. */
  private calibrate(): void {
    const track = this.store.track;
    const labels = this.labels.evalLabels()?.labels ?? null;
    if (!track || !this.scoringDone || !this.modelThresholds) {
      this.calibrateOut.textContent = t('eval.calibrateWait');
      return;
    }
    const excluded = labels ? frameMask(labels) : null;
    this.calibrateOut.textContent = calibrateOperator(this.store, track, this.modelThresholds, { from: 0, to: track.frameCount }, excluded).text;
  }

  // ---- two annotators ----

  private async refreshAnnotators(): Promise<void> {
    const key = this.labels.key;
    const names = key ? (await this.labels.labelStore.annotators(key)).filter((n) => n !== this.labels.annotator) : [];
    const keep = names.includes(this.compareName) ? this.compareName : '';
    this.compareSelect.replaceChildren(
      h('option', { attrs: { value: '' }, text: names.length ? t('eval.compareNone') : t('eval.noOthers') }),
      ...names.map((n) => h('option', { attrs: { value: n }, text: n || t('label.unnamed') })));
    this.compareSelect.value = keep;
    if (keep !== this.compareName) await this.setCompare(keep);
    else await this.setCompare(keep, true);
  }

  private async setCompare(name: string, reload = false): Promise<void> {
    const key = this.labels.key;
    if (!reload && name === this.compareName && this.compareLabels) return;
    this.compareName = name;
    this.compareLabels = null;
    if (key && name) {
      try {
        this.compareLabels = await this.labels.labelStore.load(key, name);
      } catch (e) {
        this.agreeOut.replaceChildren(h('p', { class: 'eval-note', text: (e as Error).message }));
      }
    }
    this.labels.setCompare(this.compareLabels);
    this.renderAgreement();
  }

  private renderAgreement(): void {
    const mine = this.labels.labels();
    const other = this.compareLabels;
    if (!mine || !other || other.frameCount !== mine.frameCount) {
      this.agreeOut.replaceChildren();
      delete this.element.dataset.kappa;
      return;
    }
    const a = frameMask(mine);
    const b = frameMask(other);
    const k = cohensKappa(a, b);
    const parts = partKappas(partMask(mine), partMask(other));
    const ranges = disagreements(a, b);
    this.element.dataset.kappa = k.kappa === null ? 'null' : String(k.kappa);
    const me = this.labels.annotator || t('label.unnamed');
    const them = this.compareName || t('label.unnamed');
    const kRow = (label: string, x: Kappa) => h('tr', {}, h('td', { text: label }), h('td', { text: num(x.kappa) }), h('td', { text: num(x.po) }));
    const table = h('table', { class: 'eval-table' },
      h('thead', {}, h('tr', {}, h('th', {}), h('th', { i18n: 'eval.kappa' }), h('th', { i18n: 'eval.observed' }))),
      h('tbody', {}, kRow(t('eval.allFrames'), k), ...PART_NAMES.map((p: PartName) => kRow(t(`part.${p}` as StringKey), parts[p]))));
    const fps = mine.fps;
    const list = h('ul', { class: 'eval-disagree' }, ...ranges.slice(0, 300).map((r) => {
      const b2 = h('button', {
        text: `${fmtRange(r.start, r.end, fps)} · ${t('eval.onlyBy', { name: r.marked === 'a' ? me : them })}`,
        attrs: { type: 'button', 'data-marked': r.marked, 'data-start': r.start, 'data-end': r.end },
      });
      b2.addEventListener('click', () => {
        this.store.pause();
        this.store.seek(r.start);
      });
      return h('li', {}, b2);
    }));
    this.agreeOut.replaceChildren(table,
      h('p', { class: 'eval-note', text: ranges.length ? t('eval.disagreeCount', { count: ranges.length, frames: ranges.reduce((s, r) => s + r.end - r.start, 0) }) : t('eval.agreeAll') }),
      list);
  }
}

function smallButton(key: StringKey, onClick: () => void): HTMLButtonElement {
  const b = h('button', { class: 'btn btn-small', i18n: key, attrs: { type: 'button' } });
  b.addEventListener('click', onClick);
  return b;
}

function num(v: number | null): string {
  return v === null ? t('eval.na') : fmt(v, 3);
}

function ratio(a: number, b: number): number {
  return b > 0 ? a / b : 0;
}

/** At most MAX_CHART_POINTS points for drawing; the picked thresholds still come from real points. */
function thin(points: RocPoint[]): RocPoint[] {
  if (points.length <= MAX_CHART_POINTS) return points;
  const out: RocPoint[] = [points[0]!];
  const step = 1 / MAX_CHART_POINTS;
  for (let i = 1; i < points.length - 1; i++) {
    const last = out[out.length - 1]!;
    const p = points[i]!;
    if (Math.abs(p.fpr - last.fpr) + Math.abs(p.tpr - last.tpr) >= step) out.push(p);
  }
  out.push(points[points.length - 1]!);
  return out;
}
