import { type Method, METHODS } from '../../pipeline/index.js';
import type { AppStore } from '../app-state.js';
import { h } from '../dom.js';
import { fmt, t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import { writeOperatorProfile } from '../scoring/operator-profile.js';
import { changeSettings, type Settings } from '../scoring/app-settings.js';

/**
 * Method and threshold controls. A change goes to the store at once (sliders after a short pause while
 * dragging), the worker re-scores from the current frame, and the panel follows.
 */
interface SliderSpec {
  key: 'thresholdScale' | 'baselineThreshold' | 'minDwellFrames' | 'hysteresisExit' | 'blendHalfLife';
  label: StringKey;
  min: number;
  max: number;
  step: number;
  format: (v: number) => string;
}

const MAIN: SliderSpec[] = [
  {
    key: 'thresholdScale',
    label: 'settings.threshold',
    min: 0.5,
    max: 2,
    step: 0.05,
    format: (v) => t('settings.thresholdValue', { value: fmt(v, 2) }),
  },
];
const ADVANCED: SliderSpec[] = [
  {
    key: 'baselineThreshold',
    label: 'settings.baselineThreshold',
    min: 0.5,
    max: 2,
    step: 0.05,
    format: (v) => fmt(v, 2),
  },
  { key: 'hysteresisExit', label: 'settings.hysteresis', min: 0.5, max: 1, step: 0.05, format: (v) => fmt(v, 2) },
  {
    key: 'minDwellFrames',
    label: 'settings.dwell',
    min: 0,
    max: 30,
    step: 1,
    format: (v) => t('settings.seconds', { value: fmt(v / 30, 2) }),
  },
  {
    key: 'blendHalfLife',
    label: 'settings.halfLife',
    min: 0.02,
    max: 0.5,
    step: 0.01,
    format: (v) => t('settings.seconds', { value: fmt(v, 2) }),
  },
];

export class SettingsPanel {
  readonly element: HTMLElement;
  private readonly methodInputs = new Map<Method, HTMLInputElement>();
  private readonly sliders = new Map<
    SliderSpec['key'],
    { input: HTMLInputElement; out: HTMLOutputElement; spec: SliderSpec }
  >();
  private pending: ReturnType<typeof setTimeout> | null = null;
  private readonly methodNote: HTMLElement;
  /** Shown while per-joint thresholds (an operator calibration) replace the model's. */
  private readonly ownThresholds: HTMLElement;

  constructor(private readonly store: AppStore) {
    this.methodNote = h('p', { class: 'method-note' });
    const options = h(
      'div',
      { class: 'segmented method-options' },
      ...METHODS.map((m) => {
        const input = h('input', { attrs: { type: 'radio', name: 'method', value: m, id: `method-${m}` } });
        input.addEventListener('change', () => {
          if (input.checked) this.apply({ method: m });
        });
        this.methodInputs.set(m, input);
        return h(
          'label',
          { class: 'seg-option', attrs: { for: `method-${m}` } },
          input,
          h('span', { i18n: `method.${m}` as StringKey }),
        );
      }),
    );
    const methods = h(
      'fieldset',
      { class: 'method-group' },
      h('legend', { i18n: 'settings.method' }),
      options,
      this.methodNote,
    );
    const main = MAIN.map((s) => this.slider(s));
    const useModel = h('button', {
      class: 'btn btn-quiet btn-small',
      i18n: 'settings.useModelThresholds',
      attrs: { type: 'button', 'data-testid': 'use-model-thresholds' },
    });
    useModel.addEventListener('click', () => {
      writeOperatorProfile(null);
      this.apply({ thresholds: null });
    });
    this.ownThresholds = h(
      'p',
      { class: 'method-note', attrs: { 'data-testid': 'own-thresholds', hidden: '' } },
      h('span', { i18n: 'settings.ownThresholds' }),
      ' ',
      useModel,
    );
    const adv = h(
      'details',
      { class: 'advanced' },
      h('summary', { i18n: 'settings.advanced' }),
      ...ADVANCED.map((s) => this.slider(s)),
    );
    const reset = h('button', {
      class: 'btn btn-quiet',
      i18n: 'settings.reset',
      aria: 'settings.resetLabel',
      attrs: { type: 'button' },
    });
    reset.addEventListener('click', () => {
      writeOperatorProfile(null);
      this.store.setSettings(this.store.defaults);
    });
    this.element = h(
      'section',
      { class: 'card card-settings', attrs: { 'aria-labelledby': 'st-h' } },
      h('header', { class: 'card-head' }, h('h2', { id: 'st-h', i18n: 'settings.label' }), reset),
      methods,
      ...main,
      this.ownThresholds,
      adv,
    );
    store.on('settings', (s) => this.show(s));
    store.on('locale', () => this.show(store.settings));
    this.show(store.settings);
  }

  private slider(spec: SliderSpec): HTMLElement {
    const id = `set-${spec.key}`;
    const input = h('input', {
      id,
      attrs: { type: 'range', min: spec.min, max: spec.max, step: spec.step },
    });
    const out = h('output', { class: 'num', attrs: { for: id } });
    input.addEventListener('input', () => {
      out.textContent = spec.format(Number(input.value));
      this.schedule({ [spec.key]: Number(input.value) } as Partial<Settings>, 250);
    });
    input.addEventListener('change', () => this.schedule({ [spec.key]: Number(input.value) } as Partial<Settings>, 0));
    this.sliders.set(spec.key, { input, out, spec });
    return h(
      'div',
      { class: 'field' },
      h('label', { attrs: { for: id } }, h('span', { i18n: spec.label }), out),
      input,
    );
  }

  private schedule(change: Partial<Settings>, ms: number): void {
    if (this.pending) clearTimeout(this.pending);
    this.pending = setTimeout(() => {
      this.pending = null;
      this.apply(change);
    }, ms);
  }

  private apply(change: Partial<Settings>): void {
    const s = this.store.settings;
    let next: Settings = { ...s, ...change };
    // Keep hysteresis valid while the enter level stays as it is.
    if (next.hysteresisExit > next.hysteresisEnter) next.hysteresisExit = next.hysteresisEnter;
    next = changeSettings(s, next);
    if (JSON.stringify(next) === JSON.stringify(s)) return;
    this.store.setSettings(next);
  }

  private show(s: Settings): void {
    for (const [m, input] of this.methodInputs) input.checked = s.method === m;
    this.methodNote.textContent = t(`settings.method.${s.method}Note` as StringKey);
    for (const { input, out, spec } of this.sliders.values()) {
      const v = s[spec.key];
      if (document.activeElement !== input) input.value = String(v);
      out.textContent = spec.format(v);
    }
    this.ownThresholds.hidden = s.thresholds === null;
    const thr = this.sliders.get('thresholdScale');
    if (thr) thr.input.disabled = s.method === 'baseline';
  }
}
