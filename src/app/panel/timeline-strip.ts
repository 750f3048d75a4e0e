import { JOINT_COUNT, JOINT_NAMES, PART_COUNT, PART_JOINTS, PART_NAMES } from '../../core/index.js';
import type { AppStore } from '../app-state.js';
import { h } from '../dom.js';
import { fmtRatio, fmtTime, t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import { methodsOf } from '../../pipeline/index.js';
import { OUTPUT_MEASURES } from '../../eval/index.js';
import { METHOD_COLOURS, ratioIndex, ratioLut, segmentColour } from './colour.js';
import { ratioLabel } from './ratio-label.js';
import { columnFrames, outputLaneColumns, outputLaneRatio } from './output-lane.js';
import { installTimelineZoom } from '../playback/timeline-input.js';
import { tickStepFrames, timelineView, visibleFrames, type TimelineView } from '../playback/timeline-zoom.js';

export { segmentColour };

/**
 * The timeline: a time ruler with the playhead, a lane of replacement segments, a lane per body part
 * where it was replaced, and a joints x time heat map of scores against threshold. It is also the
 * scrubber: click or drag to seek, and as a focusable slider it takes arrows (Shift: 10 frames),
 * PageUp/PageDown (one second), Home and End.
 */
const ROW_ORDER: number[] = PART_NAMES.flatMap((p) => [...PART_JOINTS[p]]);
const GUTTER = 92;
const PAD_R = 10;
const RULER = 18;
const SEG_LANE = 15;
/**
 * A part's lane: its name in the gutter is drawn in LANE_FONT_PX type, and lanes are far enough apart that
 * names in Japanese (full-height glyphs) keep a visible gap between them.
 */
export const FLAG_LANE = 13;
export const LANE_FONT_PX = 10;
const GAP = 6;
const HEAT_ROW = 4;

const Y_SEG = RULER + 2;
const Y_FLAGS = Y_SEG + SEG_LANE + GAP;
const Y_HEAT = Y_FLAGS + PART_COUNT * FLAG_LANE + GAP;
const FAMILY = '"Inter Variable", "Noto Sans JP Variable", system-ui, sans-serif';
const FONT = `10.5px ${FAMILY}`;
export const LANE_FONT = `${LANE_FONT_PX}px ${FAMILY}`;
/** The output lane: what the customer sees, judged per frame (src/eval/output-quality). */
const OUT_LANE = 10;
const Y_OUT = Y_HEAT + JOINT_COUNT * HEAT_ROW + GAP;
export const STRIP_HEIGHT = Y_OUT + OUT_LANE + 4;

export class TimelineStrip {
  readonly element: HTMLElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly readout: HTMLElement;
  private base: HTMLCanvasElement = document.createElement('canvas');
  private dirty = true;
  private width = 0;
  private dpr = 1;
  private dragging = false;
  private glyphsAsked = '';
  /** Which frames are in view (zoom, src/app/playback/timeline-zoom.ts); shared with the lanes under the strip. */
  readonly view: TimelineView;
  private colours = {
    ink: '#1d2327',
    ink2: '#5b6670',
    line: '#e3e0da',
    accent: '#1f6f78',
    proposed: METHOD_COLOURS.proposed as string,
    baseline: METHOD_COLOURS.baseline as string,
    both: METHOD_COLOURS.both as string,
    guess: METHOD_COLOURS.guess as string,
    surface: '#fff',
    unscored: '#efede8',
  };

  constructor(private readonly store: AppStore) {
    this.canvas = h('canvas', {
      class: 'strip-canvas',
      attrs: {
        role: 'slider',
        tabindex: 0,
        'aria-valuemin': 0,
        'aria-valuemax': 0,
        'aria-valuenow': 0,
        'aria-describedby': 'strip-desc',
      },
      aria: 'transport.timeline',
    });
    this.readout = h('div', { class: 'strip-readout', attrs: { 'aria-hidden': 'true' } });
    const desc = h('p', { id: 'strip-desc', class: 'visually-hidden', i18n: 'strip.desc' });
    this.element = h('div', { class: 'strip' }, this.canvas, this.readout, desc);
    this.canvas.style.height = `${STRIP_HEIGHT}px`;
    this.canvas.dataset.laneFont = LANE_FONT;
    this.canvas.dataset.lanePitch = String(FLAG_LANE);
    // Where the output lane runs (CSS px from the top) and where frames start, for the browser tests.
    this.canvas.dataset.outputLaneY = String(Y_OUT + OUT_LANE / 2);
    this.canvas.dataset.gutter = String(GUTTER);
    this.canvas.dataset.padRight = String(PAD_R);

    this.canvas.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      this.dragging = true;
      this.canvas.setPointerCapture(e.pointerId);
      this.canvas.focus();
      this.store.pause();
      this.seekToX(e.offsetX);
    });
    this.canvas.addEventListener('pointermove', (e) => {
      if (this.dragging) this.seekToX(e.offsetX);
      this.hover(e.offsetX, e.offsetY);
    });
    const stop = (): void => {
      this.dragging = false;
    };
    this.canvas.addEventListener('pointerup', stop);
    this.canvas.addEventListener('pointercancel', stop);
    this.canvas.addEventListener('pointerleave', () => {
      this.readout.textContent = '';
    });
    this.canvas.addEventListener('keydown', (e) => this.onKey(e));
    this.view = timelineView(store);
    this.view.onChange(() => {
      this.dirty = true;
      const w = this.view.window;
      this.canvas.dataset.window = `${+w.start.toFixed(2)}:${+w.span.toFixed(2)}`;
    });
    installTimelineZoom(store, this.canvas, this.view);
    this.view.attachLanes(this.element);

    new ResizeObserver(() => this.resize()).observe(this.element);
    store.on('scores', () => {
      this.dirty = true;
    });
    store.on('output', () => {
      this.dirty = true;
    });
    // The hover readout describes the recording and language it was made for: a new one clears it.
    store.on('recording', () => {
      this.view.setFrameCount(this.frameCount);
      this.dirty = true;
      this.readout.textContent = '';
      this.updateAria();
    });
    store.on('frame', (f) => {
      // Zoomed in, the playhead never leaves the view (playing turns the page, a seek goes to it).
      if (this.view.zoomed) this.view.follow(f);
      this.updateAria();
    });
    store.on('locale', () => {
      this.dirty = true;
      this.readout.textContent = '';
      this.updateAria();
    });
  }

  /** Called from the render loop: redraws the base when scores changed, then the playhead. */
  draw(): void {
    if (!this.width) return;
    if (this.dirty) {
      this.readColours();
      this.drawBase();
      this.dirty = false;
    }
    const ctx = this.canvas.getContext('2d');
    if (!ctx) return;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.drawImage(this.base, 0, 0);
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    const view = { x: (f: number) => this.x(f), width: this.width, height: STRIP_HEIGHT, track: this.store.track };
    for (const layer of this.store.timelineLayers) {
      ctx.save();
      this.clipToFrames(ctx);
      layer.draw(ctx, view);
      ctx.restore();
    }
    this.drawPlayhead(ctx);
  }

  private resize(): void {
    this.dpr = Math.max(1, Math.min(3, window.devicePixelRatio || 1));
    this.width = Math.floor(this.element.clientWidth);
    this.canvas.width = Math.floor(this.width * this.dpr);
    this.canvas.height = Math.floor(STRIP_HEIGHT * this.dpr);
    this.canvas.style.width = `${this.width}px`;
    this.base.width = this.canvas.width;
    this.base.height = this.canvas.height;
    this.view.setGeometry(GUTTER, this.width - PAD_R);
    this.dirty = true;
  }

  private readColours(): void {
    const cs = getComputedStyle(this.element);
    const v = (name: string, fallback: string): string => cs.getPropertyValue(name).trim() || fallback;
    this.colours = {
      ink: v('--ink', this.colours.ink),
      ink2: v('--ink-2', this.colours.ink2),
      line: v('--line', this.colours.line),
      accent: v('--accent', this.colours.accent),
      proposed: v('--proposed', this.colours.proposed),
      baseline: v('--baseline', this.colours.baseline),
      both: v('--both', this.colours.both),
      guess: v('--guess', this.colours.guess),
      surface: v('--surface', this.colours.surface),
      unscored: v('--unscored', this.colours.unscored),
    };
  }

  private get frameCount(): number {
    return this.store.frameCount;
  }

  private x(frame: number): number {
    return this.view.x(frame);
  }

  private frameAtX(x: number): number {
    return this.view.frameAt(x);
  }

  /** Zoomed in, what lies outside the frames' area (under the gutter's names) is not drawn. */
  private clipToFrames(ctx: CanvasRenderingContext2D): void {
    ctx.beginPath();
    ctx.rect(GUTTER, 0, this.width - GUTTER - PAD_R, STRIP_HEIGHT);
    ctx.clip();
  }

  private seekToX(x: number): void {
    if (!this.frameCount) return;
    this.store.seek(this.frameAtX(x));
  }

  private onKey(e: KeyboardEvent): void {
    const fps = this.store.fps;
    let d = 0;
    if (e.key === 'ArrowLeft' || e.key === 'ArrowDown') d = e.shiftKey ? -10 : -1;
    else if (e.key === 'ArrowRight' || e.key === 'ArrowUp') d = e.shiftKey ? 10 : 1;
    else if (e.key === 'PageUp') d = fps;
    else if (e.key === 'PageDown') d = -fps;
    else if (e.key === 'Home') d = -Infinity;
    else if (e.key === 'End') d = Infinity;
    else return;
    e.preventDefault();
    e.stopPropagation();
    this.store.pause();
    const target = d === -Infinity ? 0 : d === Infinity ? this.frameCount - 1 : this.store.frame + d;
    this.store.seek(target);
  }

  private updateAria(): void {
    const n = this.frameCount;
    const f = this.store.frame;
    this.canvas.setAttribute('aria-valuemax', String(Math.max(0, n - 1)));
    this.canvas.setAttribute('aria-valuenow', String(f));
    this.canvas.setAttribute(
      'aria-valuetext',
      t('transport.time', {
        time: fmtTime(f / this.store.fps),
        total: fmtTime(Math.max(0, n - 1) / this.store.fps),
        frame: f,
      }),
    );
  }

  private hover(x: number, y: number): void {
    const track = this.store.track;
    if (!track || x < GUTTER) {
      this.readout.textContent = '';
      return;
    }
    const f = this.frameAtX(x);
    let text = fmtTime(f / this.store.fps);
    const row = Math.floor((y - Y_HEAT) / HEAT_ROW);
    if (row >= 0 && row < JOINT_COUNT && track.has(f)) {
      const j = ROW_ORDER[row]!;
      const r = track.explain(f, j);
      text += ` · ${t(`joint.${JOINT_NAMES[j]!}`)} ${ratioLabel(r.ratio)} (${t('panel.flags.score', { score: r.score.toFixed(2), threshold: r.threshold.toFixed(2) })})`;
    } else if (y >= Y_OUT && y < Y_OUT + OUT_LANE) {
      const o = track.output;
      const m = o ? o.frameMeasure[f] : undefined;
      if (!o) text += ` · ${t('strip.output')}: ${t('strip.outputWaiting')}`;
      else if (m === undefined || m < 0) text += ` · ${t('strip.output')}: ${t('strip.outputClean')}`;
      else {
        const measure = OUTPUT_MEASURES[m]!;
        text += ` · ${t('strip.output')} ${o.frameScore[f]!.toFixed(2)}: ${t(`output.measure.${measure}` as StringKey, { ratio: fmtRatio(o.frameScore[f]!) })}`;
      }
    } else if (y >= Y_SEG && y < Y_SEG + SEG_LANE && track.has(f)) {
      const seg = track.segment[f]!;
      if (seg >= 0) text += ` · ${this.store.segmentNames[seg] ?? `#${seg}`} (τ ${track.tau[f]})`;
    }
    this.readout.textContent = text;
    this.readout.style.left = `${Math.max(0, Math.min(Math.max(GUTTER, x), this.width - 340))}px`;
  }

  private drawBase(): void {
    const ctx = this.base.getContext('2d');
    if (!ctx) return;
    const c = this.colours;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.base.width, this.base.height);
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    ctx.font = FONT;
    ctx.textBaseline = 'middle';
    this.loadGlyphs([
      t('strip.segments'),
      t('strip.joints'),
      t('strip.output'),
      ...PART_NAMES.map((p) => t(`part.${p}`)),
      ...this.store.segmentNames,
    ]);

    // Gutter labels.
    ctx.fillStyle = c.ink2;
    ctx.textAlign = 'right';
    ctx.fillText(t('strip.segments'), GUTTER - 8, Y_SEG + SEG_LANE / 2);
    ctx.font = LANE_FONT;
    PART_NAMES.forEach((p, i) => {
      ctx.fillText(t(`part.${p}`), GUTTER - 8, Y_FLAGS + i * FLAG_LANE + FLAG_LANE / 2);
    });
    ctx.font = FONT;
    ctx.fillStyle = c.ink2;
    ctx.fillText(t('strip.joints'), GUTTER - 8, Y_HEAT + (JOINT_COUNT * HEAT_ROW) / 2);
    ctx.fillText(t('strip.output'), GUTTER - 8, Y_OUT + OUT_LANE / 2);

    const n = this.frameCount;
    const x0 = GUTTER;
    const x1 = this.width - PAD_R;
    // Lane backgrounds.
    ctx.fillStyle = c.unscored;
    ctx.fillRect(x0, Y_SEG, x1 - x0, SEG_LANE);
    for (let p = 0; p < PART_COUNT; p++) ctx.fillRect(x0, Y_FLAGS + p * FLAG_LANE + 1.5, x1 - x0, FLAG_LANE - 3);
    ctx.fillRect(x0, Y_OUT, x1 - x0, OUT_LANE);
    if (!n) return;
    ctx.save();
    this.clipToFrames(ctx);
    this.drawBaseFrames(ctx, x0, x1);
    ctx.restore();
  }

  private drawBaseFrames(ctx: CanvasRenderingContext2D, x0: number, x1: number): void {
    const c = this.colours;
    const n = this.frameCount;
    this.drawRuler(ctx, x1);
    const track = this.store.track;
    if (!track) return;

    this.drawHeat(ctx, x0, x1);
    this.drawOutput(ctx, x0, x1);
    // Thin white rules between the body parts' rows.
    let row = 0;
    ctx.fillStyle = 'rgba(255,255,255,0.9)';
    for (const p of PART_NAMES) {
      if (row > 0) ctx.fillRect(x0, Y_HEAT + row * HEAT_ROW - 0.5, x1 - x0, 1);
      row += PART_JOINTS[p].length;
    }

    // Replaced parts, coloured by which method flagged them (the sensor's guess only where none did).
    for (let p = 0; p < PART_COUNT; p++) {
      for (const run of track.flaggedRuns(p)) {
        ctx.fillStyle = c[methodsOf(run.flags)];
        const a = this.x(run.start);
        const b = Math.max(a + 1.5, this.x(run.end));
        ctx.fillRect(a, Y_FLAGS + p * FLAG_LANE + 1.5, b - a, FLAG_LANE - 3);
      }
    }
    // Segments: a block per playing segment, named when there is room; a tick where it changes.
    const changes = track.segmentChanges();
    ctx.textAlign = 'left';
    for (let i = 0; i < changes.length; i++) {
      const ch = changes[i]!;
      const end = changes[i + 1]?.frame ?? n;
      const a = this.x(ch.frame);
      const b = this.x(end);
      if (ch.segment >= 0) {
        ctx.fillStyle = segmentColour(ch.segment);
        ctx.fillRect(a, Y_SEG, Math.max(1.5, b - a), SEG_LANE);
        const name = this.store.segmentNames[ch.segment] ?? `#${ch.segment}`;
        if (b - a > ctx.measureText(name).width + 8) {
          ctx.fillStyle = '#fff';
          ctx.fillText(name, a + 4, Y_SEG + SEG_LANE / 2 + 0.5);
        }
      }
      ctx.fillStyle = c.ink;
      ctx.fillRect(Math.round(a), Y_SEG - 2, 1, SEG_LANE + 4);
    }
    // Frames from an earlier scoring job (settings just changed) are veiled until re-scored.
    ctx.fillStyle = 'rgba(255,255,255,0.55)';
    let start = -1;
    for (let f = 0; f <= n; f++) {
      const stale = f < n && track.has(f) && !track.isFresh(f);
      if (stale && start < 0) start = f;
      if (!stale && start >= 0) {
        ctx.fillRect(this.x(start), Y_SEG, this.x(f) - this.x(start), STRIP_HEIGHT - Y_SEG);
        start = -1;
      }
    }
  }

  /**
   * Web fonts load by unicode range when the DOM first uses a glyph; canvas text does not trigger that,
   * so ask for the glyphs the strip draws and redraw once they are there (Japanese labels otherwise show
   * as boxes until something else loads them).
   */
  private loadGlyphs(texts: string[]): void {
    const text = texts.join('');
    if (text === this.glyphsAsked || typeof document.fonts?.load !== 'function') return;
    this.glyphsAsked = text;
    document.fonts.load(FONT, text).then(
      () => {
        this.dirty = true;
      },
      () => {},
    );
  }

  private drawRuler(ctx: CanvasRenderingContext2D, x1: number): void {
    const c = this.colours;
    const fps = this.store.fps;
    // Seconds when the ticks are a second or more apart; zoomed in further, tenths, then frame numbers.
    const step = tickStepFrames(this.view.pxPerFrame, fps);
    const { first, last } = visibleFrames(this.view.window, this.frameCount);
    ctx.fillStyle = c.ink2;
    ctx.strokeStyle = c.line;
    ctx.textAlign = 'left';
    for (let f = Math.floor(first / step) * step; f <= last; f += step) {
      const x = Math.round(this.x(f)) + 0.5;
      ctx.beginPath();
      ctx.moveTo(x, RULER - 6);
      ctx.lineTo(x, RULER);
      ctx.stroke();
      const label = step < 3 ? `#${f}` : fmtTime(f / fps).replace(/\.0$/, step % fps === 0 ? '' : '.0');
      if (x + ctx.measureText(label).width < x1 + PAD_R) ctx.fillText(label, x + 3, RULER / 2 - 1);
    }
  }

  private drawHeat(ctx: CanvasRenderingContext2D, x0: number, x1: number): void {
    const track = this.store.track!;
    const n = this.frameCount;
    const cols = Math.max(1, Math.floor((x1 - x0) * this.dpr));
    const rows = JOINT_COUNT;
    const img = new ImageData(cols, rows);
    const lut = ratioLut();
    const un = hexRgb(this.colours.unscored);
    // Each column takes the frames under it (zoomed in, one frame spans many columns).
    const w = this.view.window;
    for (let col = 0; col < cols; col++) {
      const [f0, f1] = columnFrames(col, cols, w.start, w.span, n);
      for (let r = 0; r < rows; r++) {
        const j = ROW_ORDER[r]!;
        let best = -1;
        for (let f = f0; f < f1; f++) {
          if (!track.has(f)) continue;
          const v = track.ratio(f, j);
          if (v > best) best = v;
        }
        const o = (r * cols + col) * 4;
        if (best < 0) {
          img.data[o] = un[0];
          img.data[o + 1] = un[1];
          img.data[o + 2] = un[2];
        } else {
          const li = ratioIndex(best) * 3;
          img.data[o] = lut[li]!;
          img.data[o + 1] = lut[li + 1]!;
          img.data[o + 2] = lut[li + 2]!;
        }
        img.data[o + 3] = 255;
      }
    }
    blitPixels(ctx, img, x0, Y_HEAT, x1 - x0, rows * HEAT_ROW);
  }

  /** The output lane, once the worker has judged the output (until then it stays the unscored grey). */
  private drawOutput(ctx: CanvasRenderingContext2D, x0: number, x1: number): void {
    const o = this.store.track?.output;
    if (!o) return;
    const cols = Math.max(1, Math.floor((x1 - x0) * this.dpr));
    const w = this.view.window;
    const best = outputLaneColumns(o.frameScore, w.start, w.span, cols, this.frameCount);
    const img = new ImageData(cols, 1);
    const lut = ratioLut();
    const un = hexRgb(this.colours.unscored);
    for (let col = 0; col < cols; col++) {
      const v = best[col]!;
      const k = col * 4;
      const li = v < 0 ? -1 : ratioIndex(outputLaneRatio(v)) * 3;
      img.data[k] = li < 0 ? un[0] : lut[li]!;
      img.data[k + 1] = li < 0 ? un[1] : lut[li + 1]!;
      img.data[k + 2] = li < 0 ? un[2] : lut[li + 2]!;
      img.data[k + 3] = 255;
    }
    blitPixels(ctx, img, x0, Y_OUT, x1 - x0, OUT_LANE);
    this.canvas.dataset.outputLane = o.worst ? String(o.worst.frame) : 'clean';
    this.canvas.dataset.frames = String(this.frameCount);
  }

  private drawPlayhead(ctx: CanvasRenderingContext2D): void {
    if (!this.frameCount) return;
    const x = Math.round(this.x(Math.min(this.store.playhead, this.frameCount - 1))) + 0.5;
    if (x < GUTTER - 1 || x > this.width - PAD_R + 1) return;
    const focused = document.activeElement === this.canvas;
    ctx.strokeStyle = this.colours.ink;
    ctx.lineWidth = focused ? 2 : 1.5;
    ctx.beginPath();
    ctx.moveTo(x, RULER - 2);
    ctx.lineTo(x, STRIP_HEIGHT);
    ctx.stroke();
    ctx.fillStyle = focused ? this.colours.accent : this.colours.ink;
    ctx.beginPath();
    ctx.moveTo(x - 6, RULER - 9);
    ctx.lineTo(x + 6, RULER - 9);
    ctx.lineTo(x, RULER - 1);
    ctx.closePath();
    ctx.fill();
  }
}

/** Draws one pixel per cell of `img` stretched over the rectangle, unsmoothed (each cell a crisp block). */
function blitPixels(ctx: CanvasRenderingContext2D, img: ImageData, x: number, y: number, w: number, h: number): void {
  const tmp = document.createElement('canvas');
  tmp.width = img.width;
  tmp.height = img.height;
  tmp.getContext('2d')!.putImageData(img, 0, 0);
  ctx.imageSmoothingEnabled = false;
  ctx.drawImage(tmp, x, y, w, h);
  ctx.imageSmoothingEnabled = true;
}

function hexRgb(hex: string): [number, number, number] {
  const m = /^#?([0-9a-f]{6})$/i.exec(hex.trim());
  if (!m) return [239, 237, 232];
  const v = parseInt(m[1]!, 16);
  return [(v >> 16) & 255, (v >> 8) & 255, v & 255];
}
