import {
  encodePose,
  FEATURE_SIZE,
  JOINT_COUNT,
  medianBoneLengths,
  PART_COUNT,
  PART_NAMES,
  type PartName,
} from '../../core/index.js';
import type { AppStore } from '../app-state.js';
import { h } from '../dom.js';
import { t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import type { AvatarPose, GhostMode, Stage } from '../stage/stage.js';
import { createStage, interpolatePose } from '../stage/stage.js';
import { idlePose } from '../stage/poses.js';

/**
 * The avatar on the stage, driven at the display's rate: the pipeline's output pose interpolated between
 * the two 30 fps frames around the playhead, the raw input as a ghost, the replaced parts highlighted.
 * Above it, a status chip (live / replacing ... / idle) and the ghost, outline and avatar controls.
 *
 * The outline and tint of the replaced parts are for staff: a setting here, on by default and remembered
 * in localStorage; a store's screen (kiosk mode) turns them off for good with lockOutlines(), since the
 * customer must never see where the avatar was patched.
 */
const OUTLINE_KEY = 'decorum.stage.outlines';
const GHOST_MODES: GhostMode[] = ['off', 'overlay', 'side'];
/** A frame after drawing the stage this slow (under 12 fps) means the renderer is the bottleneck. */
const SLOW_FRAME_MS = 80;
/**
 * The first draws compile the shaders (seconds on a software renderer, longer while the workers load
 * their WASM beside it): they say nothing about the renderer's pace and are not counted, nor is any
 * one interval beyond MAX_GAP_SAMPLE_MS (a compile for a new material, a page coming back). Counted,
 * such a draw held the stage still for twice its length: a frozen first start.
 */
const WARM_DRAWS = 2;
const MAX_GAP_SAMPLE_MS = 2000;
/** From the stand-in idle motion to the first scored pose, s. */
const HANDOVER_S = 0.5;

export class StageView {
  readonly canvas: HTMLCanvasElement;
  readonly stage: Stage | null;
  private readonly status: HTMLElement;
  private readonly ghostInputs = new Map<GhostMode, HTMLInputElement>();
  private boneLengths: Float64Array | null = null;
  private readonly a: AvatarPose = blankPose();
  private readonly b: AvatarPose = blankPose();
  private readonly out: AvatarPose = blankPose();
  private readonly ga: AvatarPose = blankPose();
  private readonly gb: AvatarPose = blankPose();
  private readonly gout: AvatarPose = blankPose();
  private readonly scratch = new Float64Array(FEATURE_SIZE);
  private readonly standIn: AvatarPose = blankPose();
  private readonly handover: AvatarPose = blankPose();
  /** Key of the recording a scored pose was last drawn for; until then the stand-in idle plays. */
  private scoredKey: string | null = null;
  /** When the first scored pose of this recording was drawn (performance.now), for the handover. */
  private handoverFrom = Number.NEGATIVE_INFINITY;
  private lastHighlight = '';
  private outlineInput: HTMLInputElement | null = null;
  private outlinesLocked = false;
  private statusKey = '';

  constructor(
    private readonly store: AppStore,
    host: HTMLElement,
    onVrmFile: (f: File) => void,
  ) {
    this.canvas = h('canvas', {
      class: 'stage-canvas',
      attrs: { 'aria-hidden': 'true', 'data-testid': 'stage-canvas' },
    });
    this.status = h('div', { class: 'stage-status', attrs: { role: 'status', 'data-testid': 'stage-status' } });
    let stage: Stage | null = null;
    try {
      stage = createStage(this.canvas);
    } catch (e) {
      console.error('stage', e);
    }
    this.stage = stage;
    host.append(this.canvas, this.status);
    if (!stage) {
      host.append(h('div', { class: 'stage-fallback' }, h('p', { i18n: 'stage.noWebgl' })));
      return;
    }

    const ghostLabel = h('span', { id: 'ghost-label', class: 'tools-label', i18n: 'stage.ghost' });
    const ghost = h(
      'div',
      { class: 'segmented ghost-group', attrs: { role: 'radiogroup', 'aria-labelledby': 'ghost-label' } },
      ...GHOST_MODES.map((m) => {
        const input = h('input', { attrs: { type: 'radio', name: 'ghost', value: m, id: `ghost-${m}` } });
        input.addEventListener('change', () => {
          if (input.checked) this.setGhostMode(m);
        });
        this.ghostInputs.set(m, input);
        return h(
          'label',
          { class: 'seg-option', attrs: { for: `ghost-${m}` } },
          input,
          h('span', { i18n: `stage.ghost.${m}` as StringKey }),
        );
      }),
    );
    const vrmInput = h('input', {
      class: 'visually-hidden',
      attrs: { type: 'file', accept: '.vrm', id: 'vrm-input', 'data-testid': 'vrm-input', tabindex: -1 },
    });
    vrmInput.addEventListener('change', () => {
      const f = vrmInput.files?.[0];
      if (f) onVrmFile(f);
      vrmInput.value = '';
    });
    const vrmBtn = h('button', {
      class: 'btn btn-quiet',
      i18n: 'stage.avatar.load',
      aria: 'stage.avatar.loadLabel',
      attrs: { type: 'button' },
    });
    vrmBtn.addEventListener('click', () => vrmInput.click());
    const defaultBtn = h('button', {
      class: 'btn btn-quiet',
      i18n: 'stage.avatar.default',
      attrs: { type: 'button', hidden: true },
    });
    defaultBtn.addEventListener('click', () => {
      stage.useDefaultAvatar();
      defaultBtn.hidden = true;
    });
    this.onAvatarChanged = () => {
      defaultBtn.hidden = stage.inspect().avatar.kind === 'default';
    };
    const outlineInput = h('input', {
      attrs: { type: 'checkbox', id: 'outline-toggle', 'data-testid': 'outline-toggle' },
    });
    outlineInput.checked = readOutlines();
    outlineInput.addEventListener('change', () => this.setOutlines(outlineInput.checked));
    this.outlineInput = outlineInput;
    const outline = h(
      'label',
      { class: 'tools-check', title: 'stage.outlineLabel', attrs: { for: 'outline-toggle' } },
      outlineInput,
      h('span', { i18n: 'stage.outline' }),
    );
    const tools = h(
      'div',
      { class: 'stage-tools', attrs: { id: 'stage-tools' } },
      ghostLabel,
      ghost,
      h('span', { class: 'tools-sep' }),
      outline,
      h('span', { class: 'tools-sep' }),
      vrmBtn,
      defaultBtn,
      vrmInput,
    );
    // On a phone the tools would cover the stage and its status: a menu button shows them (CSS hides the
    // button wherever the tools fit).
    const more = h('button', {
      class: 'btn btn-small stage-tools-toggle',
      i18n: 'menu.open',
      aria: 'menu.label',
      attrs: {
        type: 'button',
        'aria-expanded': 'false',
        'aria-controls': 'stage-tools',
        'data-testid': 'stage-tools-toggle',
      },
    });
    more.addEventListener('click', () => {
      const open = !tools.classList.contains('is-open');
      tools.classList.toggle('is-open', open);
      more.setAttribute('aria-expanded', String(open));
    });
    host.append(more, tools);
    this.setGhostMode('overlay');
    stage.setOutlines(outlineInput.checked);

    new ResizeObserver(() => {
      const r = host.getBoundingClientRect();
      stage.resize(Math.max(1, Math.floor(r.width)), Math.max(1, Math.floor(r.height)));
      // Resizing clears the canvas: draw again at the next frame, however slow drawing is.
      this.forceDraw = true;
    }).observe(host);
    store.on('recording', (o) => {
      const rec = o.recording;
      this.boneLengths = medianBoneLengths(rec.positions, rec.present, rec.frameCount);
    });
    store.on('locale', () => {
      this.statusKey = '';
    });
  }

  onAvatarChanged: () => void = () => {};

  /** Outline and tint the replaced parts (the staff's setting; remembered). Ignored once locked. */
  setOutlines(on: boolean): void {
    if (this.outlinesLocked) on = false;
    else writeOutlines(on);
    if (this.outlineInput) this.outlineInput.checked = on;
    this.stage?.setOutlines(on);
  }

  /** Never outline or tint on this page (kiosk mode); the staff's remembered setting is left alone. */
  lockOutlines(): void {
    this.outlinesLocked = true;
    if (this.outlineInput) {
      this.outlineInput.checked = false;
      this.outlineInput.disabled = true;
    }
    this.stage?.setOutlines(false);
  }

  private ghostMode: GhostMode = 'overlay';

  /** The raw-input view (off / overlay / side by side); a replay link carries it. */
  get ghost(): GhostMode {
    return this.ghostMode;
  }

  /** Called when the user picks another raw-input view. */
  onGhostChange: (m: GhostMode) => void = () => {};

  setGhostMode(m: GhostMode): void {
    if (!GHOST_MODES.includes(m)) return;
    const changed = m !== this.ghostMode;
    this.ghostMode = m;
    if (changed) this.onGhostChange(m);
    this.stage?.setGhostMode(m);
    const input = this.ghostInputs.get(m);
    if (input) input.checked = true;
  }

  /**
   * One display frame. The 3D stage is drawn every frame unless drawing it is what holds frames up (a
   * software renderer can take most of a second per frame): then it is drawn at most every other such
   * interval, so the panel, the timeline and the controls stay responsive.
   */
  render(now = performance.now()): void {
    if (this.gapPending) {
      const sample = Math.min(MAX_GAP_SAMPLE_MS, now - this.lastDrawAt);
      if (this.warmDraws > 0) this.warmDraws--;
      else this.drawGapMs = this.drawGapMs ? this.drawGapMs * 0.7 + sample * 0.3 : sample;
      this.gapPending = false;
    }
    const track = this.store.track;
    const rec = this.store.recording?.recording;
    const n = this.store.frameCount;
    const ph = Math.min(Math.max(0, this.store.playhead), Math.max(0, n - 1));
    const f0 = Math.floor(ph);
    const f1 = Math.min(f0 + 1, n - 1);
    const u = ph - f0;
    const scored = !!track && track.has(f0);
    // What is on screen while paused; a change (a seek, the first scores, another recording) is drawn
    // within one slow interval, and at once when the stage shows no scored pose yet.
    const shown = `${this.store.recording?.key ?? ''}|${ph}|${scored}|${this.ghostMode}`;
    const stale = shown !== this.drawnState;
    const gap = this.drawGapMs;
    const draw =
      this.forceDraw ||
      gap < SLOW_FRAME_MS ||
      now - this.lastDrawAt >= 2 * gap ||
      (stale && !this.store.playing && (now - this.lastDrawAt >= gap || (scored && !this.drawnScored)));
    this.forceDraw = false;
    if (draw) {
      this.drawnState = shown;
      this.drawnScored = scored;
    }
    const stage = draw ? this.stage : null;
    const recKey = this.store.recording?.key ?? null;
    if (track && rec && scored) {
      if (stage) {
        this.outputPose(f0, this.a);
        let shownPose = this.a;
        if (track.has(f1)) {
          this.outputPose(f1, this.b);
          shownPose = interpolatePose(this.a, this.b, u, this.out);
        }
        if (this.scoredKey !== recKey) {
          // The first scored pose: ease over from the stand-in idle motion rather than jump.
          this.scoredKey = recKey;
          this.handoverFrom = now;
        }
        const k = (now - this.handoverFrom) / 1000 / HANDOVER_S;
        if (k < 1) shownPose = interpolatePose(this.standIn, shownPose, k * k * (3 - 2 * k), this.handover);
        stage.setPose(shownPose);
        if (this.ghostMode === 'off') stage.setGhost(null);
        else if (rec.present[f0]) {
          this.inputPose(f0, this.ga);
          if (rec.present[f1]) {
            this.inputPose(f1, this.gb);
            stage.setGhost(interpolatePose(this.ga, this.gb, u, this.gout));
          } else stage.setGhost(this.ga);
        } else stage.setGhost(null);
        const parts: PartName[] = [];
        const pf = track.partFlagsAt(f0);
        for (let p = 0; p < PART_COUNT; p++) if (pf[p]) parts.push(PART_NAMES[p]!);
        const key = parts.join(',');
        if (key !== this.lastHighlight) {
          this.lastHighlight = key;
          stage.highlightParts(parts);
        }
      }
      const pf = track.partFlagsAt(f0);
      const names: string[] = [];
      for (let p = 0; p < PART_COUNT; p++) if (pf[p]) names.push(t(`part.${PART_NAMES[p]!}`));
      if (track.idle[f0])
        this.setStatus('idle', t(track.present[f0] ? 'stage.status.allFlagged' : 'stage.status.idle'));
      else if (names.length)
        this.setStatus('flagged', t('stage.status.replacing', { parts: names.join(t('list.sep')) }));
      else this.setStatus('live', t('stage.status.live'));
    } else {
      this.setStatus('pending', rec ? t('stage.status.scoring') : t('app.loading'));
      // Nothing of this recording scored yet (models, pose estimation or scores still loading): the
      // avatar plays a stand-in idle motion from the first frame instead of standing frozen.
      if (stage && this.scoredKey !== recKey) stage.setPose(idlePose(now / 1000, this.standIn));
    }
    if (stage) {
      stage.render();
      this.draws++;
      this.lastDrawAt = now;
      this.gapPending = true;
    }
  }

  /** Smoothed interval from drawing the stage to the next display frame, ms (16.7 at 60 Hz). */
  drawGapMs = 0;
  /** Stage frames drawn so far. */
  draws = 0;
  private lastDrawAt = 0;
  private gapPending = false;
  private warmDraws = WARM_DRAWS;
  private forceDraw = true;
  private drawnState = '';
  private drawnScored = false;

  private setStatus(state: string, text: string): void {
    const key = `${state}|${text}`;
    if (key === this.statusKey) return;
    this.statusKey = key;
    this.status.dataset.state = state;
    this.status.textContent = text;
  }

  private outputPose(f: number, into: AvatarPose): void {
    const track = this.store.track!;
    into.features.set(track.featuresAt(f));
    const r = into.root;
    r.position = [track.rootPos[f * 3]!, track.rootPos[f * 3 + 1]!, track.rootPos[f * 3 + 2]!];
    r.heading = track.heading[f]!;
    if (this.boneLengths) into.boneLengths = this.boneLengths;
  }

  private inputPose(f: number, into: AvatarPose): void {
    const rec = this.store.recording!.recording;
    const pos = rec.positions.subarray(f * JOINT_COUNT * 3, (f + 1) * JOINT_COUNT * 3);
    const root = encodePose(pos, this.scratch);
    into.features.set(this.scratch);
    into.root = root;
    if (this.boneLengths) into.boneLengths = this.boneLengths;
  }
}

function readOutlines(): boolean {
  try {
    return globalThis.localStorage?.getItem(OUTLINE_KEY) !== 'off';
  } catch {
    return true;
  }
}

function writeOutlines(on: boolean): void {
  try {
    globalThis.localStorage?.setItem(OUTLINE_KEY, on ? 'on' : 'off');
  } catch {
    // Private mode: the choice lasts for this page only.
  }
}

function blankPose(): AvatarPose {
  return { features: new Float32Array(FEATURE_SIZE), root: { position: [0, 0, 0], heading: 0 } };
}
