import { h } from '../dom.js';
import { fmtTime, t } from '../i18n/i18n.js';
import type { LiveMode } from './live-mode.js';
import type { LiveStringKey } from './live-strings.js';
import { isPoseModelName, POSE_MODEL_NAMES, type PoseModelName } from '../../live/index.js';
import type { Delegate } from './live-protocol.js';

/**
 * The live view's settings and actions, in the explanation column while the camera is on: which camera,
 * which pose model (only "full" ships, and the panel says so), GPU or CPU, recording a take of the
 * skeleton, calibrating the thresholds to the operator, and stopping. Choices are remembered in localStorage.
 */
export interface LivePanelActions {
  stop(): void;
  saveTake(): void;
  openTake(): void;
}

export interface LivePrefs {
  deviceId: string | null;
  delegate: Delegate;
  poseModel: PoseModelName;
}

const PREFS_KEY = 'decorum.live';

export function loadPrefs(): LivePrefs {
  try {
    const v = JSON.parse(localStorage.getItem(PREFS_KEY) ?? '{}') as Partial<LivePrefs>;
    return {
      deviceId: typeof v.deviceId === 'string' ? v.deviceId : null,
      delegate: v.delegate === 'CPU' ? 'CPU' : 'GPU',
      poseModel: isPoseModelName(v.poseModel) ? v.poseModel : 'full',
    };
  } catch {
    return { deviceId: null, delegate: 'GPU', poseModel: 'full' };
  }
}

export function savePrefs(p: LivePrefs): void {
  try {
    localStorage.setItem(PREFS_KEY, JSON.stringify(p));
  } catch {
    // Private mode: the choice lasts for this page.
  }
}

export class LivePanel {
  readonly element: HTMLElement;
  private readonly phase: HTMLElement;
  private readonly cameraSelect: HTMLSelectElement;
  private readonly modelSelect: HTMLSelectElement;
  private readonly delegateSelect: HTMLSelectElement;
  private readonly recordBtn: HTMLButtonElement;
  private readonly recordStatus: HTMLElement;
  private readonly openTakeBtn: HTMLButtonElement;
  private readonly stopBtn: HTMLButtonElement;
  private readonly calibrateBtn: HTMLButtonElement;
  private readonly calibrateStatus: HTMLElement;
  private readonly labels: { el: HTMLElement; key: LiveStringKey }[] = [];
  private lastDevices = '';
  savedText = '';

  constructor(
    private readonly live: LiveMode,
    private readonly prefs: LivePrefs,
    actions: LivePanelActions,
  ) {
    const label = (key: LiveStringKey, tag: 'span' | 'p' | 'h2' | 'label' = 'span', cls = ''): HTMLElement => {
      const el = h(tag, { class: cls, text: t(key) });
      this.labels.push({ el, key });
      return el;
    };
    this.phase = h('span', { class: 'live-phase', attrs: { 'data-testid': 'live-phase' } });
    this.cameraSelect = h('select', { class: 'select', attrs: { id: 'live-camera', 'data-testid': 'live-camera' } });
    this.cameraSelect.addEventListener('change', () => {
      const id = this.cameraSelect.value || null;
      prefs.deviceId = id;
      savePrefs(prefs);
      live.setDevice(id);
    });
    this.modelSelect = h(
      'select',
      { class: 'select', attrs: { id: 'live-model', 'data-testid': 'live-model' } },
      ...POSE_MODEL_NAMES.map((v) => h('option', { attrs: { value: v } })),
    );
    this.modelSelect.value = live.poseModel;
    this.modelSelect.addEventListener('change', () => {
      const m = isPoseModelName(this.modelSelect.value) ? this.modelSelect.value : 'full';
      prefs.poseModel = m;
      savePrefs(prefs);
      live.setPoseModel(m);
    });
    this.delegateSelect = h(
      'select',
      { class: 'select', attrs: { id: 'live-delegate', 'data-testid': 'live-delegate' } },
      ...(['GPU', 'CPU'] as const).map((d) => h('option', { attrs: { value: d } })),
    );
    this.delegateSelect.value = prefs.delegate;
    this.delegateSelect.addEventListener('change', () => {
      const d = this.delegateSelect.value === 'CPU' ? 'CPU' : 'GPU';
      prefs.delegate = d;
      savePrefs(prefs);
      live.setDelegate(d);
    });
    this.recordBtn = h('button', { class: 'btn btn-primary', attrs: { type: 'button', 'data-testid': 'live-record' } });
    this.recordBtn.addEventListener('click', () => {
      if (live.take) actions.saveTake();
      else {
        this.savedText = '';
        live.startTake();
      }
    });
    this.recordStatus = h('p', {
      class: 'live-record-status num',
      attrs: { 'aria-live': 'polite', 'data-testid': 'live-record-status' },
    });
    this.openTakeBtn = h('button', {
      class: 'btn',
      attrs: { type: 'button', hidden: true, 'data-testid': 'live-open-take' },
    });
    this.openTakeBtn.addEventListener('click', () => actions.openTake());
    this.calibrateBtn = h('button', { class: 'btn', attrs: { type: 'button', 'data-testid': 'live-calibrate' } });
    this.calibrateStatus = h('p', {
      class: 'live-record-status',
      attrs: { 'aria-live': 'polite', 'data-testid': 'live-calibrated' },
    });
    this.calibrateBtn.addEventListener('click', () => {
      this.calibrateStatus.textContent = live.calibrate();
    });
    this.stopBtn = h('button', { class: 'btn btn-quiet', attrs: { type: 'button', 'data-testid': 'live-stop' } });
    this.stopBtn.addEventListener('click', () => actions.stop());

    const row = (key: LiveStringKey, id: string, control: HTMLElement): HTMLElement => {
      const l = label(key, 'label');
      l.setAttribute('for', id);
      return h('div', { class: 'live-row' }, l, control);
    };
    this.element = h(
      'section',
      { class: 'card card-live', attrs: { 'aria-labelledby': 'live-h', hidden: true, 'data-testid': 'live-panel' } },
      h('header', { class: 'card-head' }, h('h2', { id: 'live-h', i18n: 'live.title' }), this.phase),
      row('live.camera', 'live-camera', this.cameraSelect),
      row('live.model', 'live-model', this.modelSelect),
      label('live.model.note', 'p', 'live-note'),
      row('live.delegate', 'live-delegate', this.delegateSelect),
      h('div', { class: 'live-actions' }, this.recordBtn, this.openTakeBtn, this.stopBtn),
      this.recordStatus,
      h('div', { class: 'live-actions' }, this.calibrateBtn),
      label('live.calibrateNote', 'p', 'live-note'),
      this.calibrateStatus,
      label('live.privacy', 'p', 'live-note'),
    );
    this.translate();
  }

  translate(): void {
    for (const { el, key } of this.labels) el.textContent = t(key);
    for (const o of Array.from(this.delegateSelect.options)) o.textContent = t(`live.delegate.${o.value as Delegate}`);
    for (const o of Array.from(this.modelSelect.options)) o.textContent = t(`live.model.${o.value as PoseModelName}`);
    this.stopBtn.textContent = t('live.stop');
    this.calibrateBtn.textContent = t('live.calibrate');
    this.lastDevices = '';
    void this.refreshDevices();
    this.render();
  }

  render(): void {
    const live = this.live;
    this.element.hidden = !live.active;
    this.phase.textContent =
      live.phase === 'running' ? t('live.state.running') : live.phase === 'off' ? t('live.state.off') : '';
    this.phase.dataset.phase = live.phase;
    this.recordBtn.textContent = live.take ? t('live.recordStop') : t('live.record');
    this.recordBtn.classList.toggle('recording', live.take !== null);
    this.recordBtn.disabled = !live.active;
    this.calibrateBtn.disabled = !live.active;
    if (live.take) this.recordStatus.textContent = t('live.recording', { time: fmtTime(live.take.frames / 30) });
    else this.recordStatus.textContent = this.savedText;
    this.openTakeBtn.textContent = t('live.openTake');
  }

  showSaved(text: string, canOpen: boolean): void {
    this.savedText = text;
    this.openTakeBtn.hidden = !canOpen;
    this.render();
  }

  /** Lists the cameras (their names appear once the camera is allowed). */
  async refreshDevices(): Promise<void> {
    const devices = await this.live.camera.devices();
    const sig = devices.map((d) => `${d.deviceId}:${d.label}`).join('|');
    if (sig === this.lastDevices) return;
    this.lastDevices = sig;
    const current = this.prefs.deviceId ?? '';
    this.cameraSelect.replaceChildren(
      h('option', { attrs: { value: '' }, text: t('live.cameraDefault') }),
      ...devices
        .filter((d) => d.deviceId)
        .map((d, i) =>
          h('option', { attrs: { value: d.deviceId }, text: d.label || t('live.cameraUnnamed', { n: i + 1 }) }),
        ),
    );
    this.cameraSelect.value = devices.some((d) => d.deviceId === current) ? current : '';
  }
}
