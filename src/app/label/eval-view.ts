import {
  Chart,
  Legend,
  LineElement,
  LinearScale,
  PointElement,
  ScatterController,
  Tooltip,
  type ChartDataset,
} from 'chart.js';
import {
  EVAL_METHODS,
  type EvalMethod,
  type EvalSummary,
  type MethodEvaluation,
  type RocPoint,
  withOperatingThreshold,
} from '../../eval/index.js';
import { frameMask, type LabelFile } from '../../labels/index.js';
import { MODEL_CARD_FILE, parseModelCard } from '../../models/index.js';
import { serializeSettings } from '../../pipeline/index.js';
import type { AppStore } from '../app-state.js';
import { h } from '../dom.js';
import { fmt, onLocale, t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import { outputTable, worstMomentText } from '../panel/output-measures.js';
import { calibrateOperator } from '../scoring/calibrate-operator.js';
import { downloadText } from './download.js';
import {
  agreementOf,
  evaluateBoth,
  thresholdFor,
  trackScores,
  type EvalResults,
  type PickMode,
  type PickedThresholds,
} from './eval-measures.js';
import { agreementLine, confusionRows, disagreementText, kappaRows, metricRows, statusLine } from './eval-text.js';
import type { LabelMode } from './label-mode.js';
import { rocSeries } from './roc-series.js';

Chart.register(ScatterController, LineElement, PointElement, LinearScale, Tooltip, Legend);

/**
 * The evaluation view: the current annotator's labels against both methods' frame scores, as `eval`
 * computes them (src/eval/recording-eval.ts, the same code): confusion matrices, recall, precision,
 * accuracy, ROC curves with AUC side by side; an operating threshold picked on the curve or by a target,
 * which becomes the pipeline's setting; calibration of the thresholds to the operator of this take
 * (src/pipeline/operator-calibration.ts, the same code as `decorum calibrate`); and agreement with
 * another annotator (Cohen's kappa, where they disagree). This is its DOM and chart; what it measures is
 * eval-measures.ts, what it says eval-text.ts, the chart's series roc-series.ts.
 */
/**
 * The chart draws in the app's own type (Inter and Noto Sans JP, served by the app; app.css --font), never
 * Chart.js's default Helvetica/Arial: where no Japanese system font exists those draw Japanese as boxes.
 */
const APP_FONT = '"Inter Variable", "Noto Sans JP Variable", system-ui, sans-serif';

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
  private results: EvalResults = {};
  private picked: PickedThresholds = { proposed: null, baseline: null };
  private scoringDone = false;
  private compareName = '';
  private compareLabels: LabelFile | null = null;
  private pending = 0;
  /** The chart's text whose glyphs were asked for (see loadChartGlyphs). */
  private glyphsAsked = '';

  constructor(
    private readonly store: AppStore,
    private readonly labels: LabelMode,
    private readonly modelsUrl: string,
  ) {
    this.status = h('p', { class: 'eval-note eval-status', attrs: { role: 'status' } });
    this.chartBox = h('div', { class: 'eval-chart' });
    const canvas = h('canvas', { attrs: { role: 'img' }, aria: 'eval.rocLabel' });
    this.chartBox.append(canvas);
    for (const m of EVAL_METHODS)
      this.blocks.set(m, h('section', { class: 'eval-method', attrs: { 'data-method': m } }));
    this.outputBox = h('section', { class: 'eval-method eval-output', attrs: { 'data-testid': 'eval-output' } });

    this.pickMethod = h(
      'select',
      { class: 'select', aria: 'eval.pickMethod' },
      ...EVAL_METHODS.map((m) => h('option', { attrs: { value: m }, i18n: `eval.${m}` as StringKey })),
    );
    this.pickMode = h(
      'select',
      { class: 'select', aria: 'eval.pickBy' },
      h('option', { attrs: { value: 'recall' }, i18n: 'eval.byRecall' }),
      h('option', { attrs: { value: 'precision' }, i18n: 'eval.byPrecision' }),
      h('option', { attrs: { value: 'youden' }, i18n: 'eval.byYouden' }),
    );
    this.pickValue = h('input', {
      class: 'text-input',
      aria: 'eval.target',
      attrs: { type: 'number', min: 0, max: 1, step: 0.01, value: '0.9' },
    });
    this.pickMode.addEventListener('change', () => (this.pickValue.disabled = this.pickMode.value === 'youden'));
    const pickButton = smallButton('eval.pick', () => this.pickByTarget());
    this.applyButton = smallButton('eval.apply', () => this.applyPick());
    const exportButton = smallButton('eval.exportSettings', () =>
      downloadText('decorum-settings.json', serializeSettings(this.store.settings) + '\n', 'application/json'),
    );
    this.pickResult = h('span', { class: 'eval-pick-result' });

    this.calibrateButton = smallButton('eval.calibrate', () => this.calibrate());
    this.calibrateButton.dataset.testid = 'eval-calibrate';
    this.calibrateOut = h('p', { class: 'eval-note', attrs: { role: 'status', 'data-testid': 'eval-calibrated' } });

    this.compareSelect = h('select', { class: 'select', aria: 'eval.compareWith' });
    this.compareSelect.addEventListener('change', () => void this.setCompare(this.compareSelect.value));
    this.agreeOut = h('div', { class: 'eval-agree-out' });

    this.body = h(
      'div',
      { class: 'eval-body' },
      this.status,
      h(
        'div',
        { class: 'eval-grid' },
        h('div', {}, this.chartBox, h('p', { class: 'eval-note', i18n: 'eval.rocHint' })),
        h('div', { class: 'eval-methods' }, ...this.blocks.values(), this.outputBox),
      ),
      h(
        'div',
        { class: 'eval-pick' },
        h('span', { i18n: 'eval.pickTitle' }),
        this.pickMethod,
        this.pickMode,
        this.pickValue,
        pickButton,
        this.pickResult,
        this.applyButton,
        exportButton,
      ),
      h('p', { class: 'eval-note', i18n: 'eval.definition' }),
      h(
        'section',
        { class: 'eval-calibrate' },
        h('h3', { i18n: 'eval.calibrateTitle' }),
        h('p', { class: 'eval-note', i18n: 'eval.calibrateHint' }),
        this.calibrateButton,
        this.calibrateOut,
      ),
      h(
        'section',
        { class: 'eval-agree' },
        h('h3', { i18n: 'eval.agreement' }),
        h('label', { class: 'label-field' }, h('span', { i18n: 'eval.compareWith' }), this.compareSelect),
        this.agreeOut,
      ),
    );
    // A dialog over the app rather than another bottom panel: the stage keeps its room while labelling.
    const close = h('button', {
      class: 'btn btn-small',
      i18n: 'eval.close',
      attrs: { type: 'button', 'data-testid': 'eval-close' },
    });
    close.addEventListener('click', () => this.close());
    this.element = h(
      'dialog',
      { class: 'card card-eval eval-dialog', attrs: { 'aria-labelledby': 'ev-h', 'data-testid': 'eval-dialog' } },
      h('header', { class: 'card-head' }, h('h2', { id: 'ev-h', i18n: 'eval.title' }), close),
      this.body,
    );
    document.body.append(this.element);
    labels.addHeaderButton(
      smallButton('eval.open', () => this.open()),
      'eval-open',
    );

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
    // Closed, nothing shows it, and a live view reports progress four times a second: forget the old
    // results and compute nothing until open() schedules a fresh pass.
    if (!this.isOpen) {
      this.results = {};
      return;
    }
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
    this.results = evaluateBoth(trackScores(track, thresholds), labels, this.store.settings, this.picked);
    this.render();
  }

  private render(): void {
    const against = this.labels.evalLabels();
    this.status.textContent = statusLine({
      modelError: this.modelError,
      hasTrack: !!this.store.track,
      against,
      annotator: this.labels.annotator,
      scoringDone: this.scoringDone,
    });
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
    this.outputBox.replaceChildren(
      h('h3', { i18n: 'eval.output' }),
      h('p', { class: 'eval-note', i18n: 'eval.outputNote' }),
      ...(v
        ? [outputTable(v), h('p', { class: 'eval-note', text: worst ?? t('panel.output.clean') })]
        : [h('p', { class: 'eval-note', text: this.store.track ? t('panel.output.pending') : '—' })]),
    );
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
    const metrics = h(
      'table',
      { class: 'eval-table' },
      h(
        'tbody',
        {},
        ...metricRows(s, picked).map(([key, v]) => h('tr', {}, h('td', { i18n: key }), h('td', { text: v }))),
      ),
    );
    const confusion = h(
      'table',
      { class: 'eval-table confusion', attrs: { 'aria-label': t('eval.confusion') } },
      h(
        'thead',
        {},
        h(
          'tr',
          {},
          h('th', { i18n: 'eval.labelled' }),
          h('th', { i18n: 'eval.flagged' }),
          h('th', { i18n: 'eval.notFlagged' }),
        ),
      ),
      h(
        'tbody',
        {},
        ...confusionRows(s).map((r) =>
          h(
            'tr',
            {},
            h('td', { i18n: r.label }),
            ...r.cells.map(([cls, v]) => h('td', { class: cls, text: String(v) })),
          ),
        ),
      ),
    );
    block.replaceChildren(
      title,
      metrics,
      h('p', { class: 'eval-note', i18n: 'eval.confusion' }),
      confusion,
      ...(s.skipped ? [h('p', { class: 'eval-note', text: t('eval.skipped', { count: s.skipped }) })] : []),
    );
  }

  private renderChart(): void {
    const cs = getComputedStyle(document.documentElement);
    const family = cs.getPropertyValue('--font').trim() || APP_FONT;
    Chart.defaults.font.family = family;
    const colour = (m: EvalMethod) =>
      cs.getPropertyValue(m === 'proposed' ? '--proposed' : '--baseline').trim() ||
      (m === 'proposed' ? '#6a4fb3' : '#2b7bb9');
    const series = rocSeries(this.results);
    // The curves first, in EVAL_METHODS order (a hit's dataset index is its method), then the operating points.
    this.chartPoints = series.map((r) => r.curve);
    const datasets: ChartDataset<'scatter'>[] = series.map((r) => ({
      label: r.label,
      data: r.curve.map((p) => ({ x: p.fpr, y: p.tpr })),
      showLine: true,
      borderColor: colour(r.method),
      backgroundColor: colour(r.method),
      borderWidth: 2,
      pointRadius: 0,
      pointHitRadius: 6,
    }));
    for (const r of series) {
      datasets.push({
        label: r.operatingLabel,
        data: r.operating ? [r.operating] : [],
        borderColor: colour(r.method),
        backgroundColor: '#ffffff',
        borderWidth: 2.5,
        pointRadius: 6,
        pointHoverRadius: 7,
      });
    }
    datasets.push({
      label: t('eval.chance'),
      data: [
        { x: 0, y: 0 },
        { x: 1, y: 1 },
      ],
      showLine: true,
      borderColor: '#b9b3a8',
      borderDash: [4, 4],
      borderWidth: 1,
      pointRadius: 0,
    });
    if (!this.chart) {
      this.chart = new Chart<'scatter'>(this.chartBox.querySelector('canvas')!, {
        type: 'scatter',
        data: { datasets },
        options: {
          animation: false,
          responsive: true,
          maintainAspectRatio: false,
          scales: {
            x: { min: 0, max: 1, title: { display: true, text: t('eval.fpr') } },
            y: { min: 0, max: 1, title: { display: true, text: t('eval.tpr') } },
          },
          plugins: {
            legend: {
              position: 'bottom',
              labels: { boxWidth: 12, filter: (item) => item.datasetIndex! < EVAL_METHODS.length },
            },
            tooltip: {
              callbacks: {
                label: (ctx) => {
                  const p = this.chartPoints[ctx.datasetIndex]?.[ctx.dataIndex];
                  return p
                    ? t('eval.tooltip', { threshold: fmt(p.threshold, 3), tpr: fmt(p.tpr, 3), fpr: fmt(p.fpr, 3) })
                    : '';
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
    this.loadChartGlyphs(
      family,
      [t('eval.fpr'), t('eval.tpr'), ...datasets.map((d) => String(d.label ?? ''))].join(''),
    );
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
    document.fonts.load(`12px ${family}`, text).then(
      () => {
        if (text !== this.glyphsAsked) return;
        this.chart?.update('none');
        canvas.dataset.glyphs = 'loaded';
      },
      () => {
        canvas.dataset.glyphs = 'failed';
      },
    );
  }

  private pickOnChart(e: MouseEvent): void {
    if (!this.chart) return;
    const hits = this.chart
      .getElementsAtEventForMode(e, 'nearest', { intersect: false }, true)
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
    const p = thresholdFor(r.roc, this.pickMode.value as PickMode, Number(this.pickValue.value));
    if ('error' in p) {
      this.pickResult.textContent = t(p.error === 'range' ? 'eval.targetRange' : 'eval.noPoint');
      return;
    }
    this.setPick(m, p.threshold);
  }

  private setPick(m: EvalMethod, threshold: number): void {
    this.picked[m] = threshold;
    this.pickResult.textContent = t('eval.picked', {
      method: t(`eval.${m}` as StringKey),
      threshold: fmt(threshold, 3),
    });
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
    this.calibrateOut.textContent = calibrateOperator(
      this.store,
      track,
      this.modelThresholds,
      { from: 0, to: track.frameCount },
      excluded,
    ).text;
  }

  // ---- two annotators ----

  private async refreshAnnotators(): Promise<void> {
    const key = this.labels.key;
    const names = key ? (await this.labels.labelStore.annotators(key)).filter((n) => n !== this.labels.annotator) : [];
    const keep = names.includes(this.compareName) ? this.compareName : '';
    this.compareSelect.replaceChildren(
      h('option', { attrs: { value: '' }, text: names.length ? t('eval.compareNone') : t('eval.noOthers') }),
      ...names.map((n) => h('option', { attrs: { value: n }, text: n || t('label.unnamed') })),
    );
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
    const agreement = agreementOf(mine, this.compareLabels);
    if (!mine || !agreement) {
      this.agreeOut.replaceChildren();
      delete this.element.dataset.kappa;
      return;
    }
    const k = agreement.all;
    this.element.dataset.kappa = k.kappa === null ? 'null' : String(k.kappa);
    const me = this.labels.annotator || t('label.unnamed');
    const them = this.compareName || t('label.unnamed');
    const table = h(
      'table',
      { class: 'eval-table' },
      h('thead', {}, h('tr', {}, h('th', {}), h('th', { i18n: 'eval.kappa' }), h('th', { i18n: 'eval.observed' }))),
      h('tbody', {}, ...kappaRows(agreement).map((cells) => h('tr', {}, ...cells.map((text) => h('td', { text }))))),
    );
    const fps = mine.fps;
    const list = h(
      'ul',
      { class: 'eval-disagree' },
      ...agreement.ranges.slice(0, 300).map((r) => {
        const b2 = h('button', {
          text: disagreementText(r, fps, me, them),
          attrs: { type: 'button', 'data-marked': r.marked, 'data-start': r.start, 'data-end': r.end },
        });
        b2.addEventListener('click', () => {
          this.store.pause();
          this.store.seek(r.start);
        });
        return h('li', {}, b2);
      }),
    );
    this.agreeOut.replaceChildren(table, h('p', { class: 'eval-note', text: agreementLine(agreement) }), list);
  }
}

function smallButton(key: StringKey, onClick: () => void): HTMLButtonElement {
  const b = h('button', { class: 'btn btn-small', i18n: key, attrs: { type: 'button' } });
  b.addEventListener('click', onClick);
  return b;
}
