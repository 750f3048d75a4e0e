import { dragEdge, type Edge, type LabelSegment } from '../../labels/index.js';
import type { AppStore } from '../app-state.js';
import { h } from '../dom.js';
import { fmtRange, t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import type { TimelineView } from '../playback/timeline-zoom.js';
import { layoutLane, type Lane, type LanePaint } from './lane-layout.js';

const ROW_PX = 18;

/**
 * The label lanes under the timeline (label mode): one lane per annotator, named in the gutter, each
 * range a box whose title (and visible text, where there is room) gives the annotator, range, parts and
 * note. The current annotator's lane is editable: drag a box's edge to move it (one undo step per drag),
 * click a box to go to that frame. The lanes follow the timeline's zoom (TimelineView).
 */
export class LabelLanes {
  readonly element: HTMLElement;
  private lanes: Lane[] = [];
  private paint: LanePaint | null = null;
  /** A drag in progress: which edge, where it started (frames) and where the range is now. */
  private drag: {
    index: number;
    edge: Edge;
    from: number;
    grab: number;
    start: number;
    end: number;
    box: HTMLElement;
    pointer: number;
  } | null = null;

  constructor(
    private readonly store: AppStore,
    private readonly view: TimelineView,
    private readonly onResize: (index: number, start: number, end: number) => void,
  ) {
    this.element = h('div', {
      class: 'label-lanes',
      attrs: { role: 'group', 'data-testid': 'label-lanes', hidden: true },
      aria: 'lane.label',
    });
    view.onChange(() => this.render());
    this.element.addEventListener('pointerdown', (e) => this.onPointerDown(e));
    this.element.addEventListener('pointermove', (e) => this.onPointerMove(e));
    this.element.addEventListener('pointerup', (e) => this.onPointerUp(e, true));
    this.element.addEventListener('pointercancel', (e) => this.onPointerUp(e, false));
    this.element.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.drag) {
        this.drag = null;
        this.render();
      }
    });
  }

  set(lanes: Lane[], paint: LanePaint | null, visible: boolean): void {
    this.lanes = lanes;
    this.paint = paint;
    this.element.hidden = !visible;
    if (!this.drag) this.render();
  }

  get dragging(): boolean {
    return this.drag !== null;
  }

  private laneName(l: Lane): string {
    const name = l.name || t('label.unnamed');
    if (l.kind === 'mine' && !l.name) return t('lane.me');
    return l.kind === 'mine' ? t('lane.you', { name }) : l.kind === 'sample' ? t('lane.sample', { name }) : name;
  }

  /** "kim · 0:12.0–0:16.0 · Right arm · scratches nose" */
  rangeText(l: Lane, s: Readonly<LabelSegment>, full = true): string {
    const fps = this.store.fps;
    const parts = s.parts?.length
      ? s.parts.map((p) => t(`part.${p}` as StringKey)).join(t('list.sep'))
      : t('label.wholeBody');
    return [
      ...(full ? [this.laneName(l), fmtRange(s.start, s.end, fps)] : []),
      parts,
      ...(s.note ? [s.note] : []),
    ].join(' · ');
  }

  render(): void {
    if (this.element.hidden) return;
    const v = this.view;
    this.element.style.setProperty('--lane-x0', `${v.x0}px`);
    this.element.style.setProperty('--lane-w', `${v.x1 - v.x0}px`);
    const rows: HTMLElement[] = [];
    for (const lane of this.lanes) {
      const { boxes, rows: rowCount } = layoutLane(lane.segments, v.window, v.x0, v.x1);
      const name = this.laneName(lane);
      const head = h('span', { class: 'lane-name', text: name, attrs: { title: name } });
      head.style.width = `${Math.max(0, v.x0 - 8)}px`;
      const items = boxes.map((b) => {
        const s = lane.segments[b.index]!;
        const text = this.rangeText(lane, s);
        const box = h(
          'div',
          {
            class: 'lane-range',
            attrs: { title: text, 'data-index': b.index, 'data-start': s.start, 'data-end': s.end, 'aria-label': text },
          },
          h('span', { class: 'lane-range-text', text: this.rangeText(lane, s, false) }),
        );
        box.style.left = `${b.x}px`;
        box.style.width = `${b.width}px`;
        box.style.top = `${b.row * ROW_PX + 1}px`;
        if (lane.kind === 'mine') {
          if (b.startVisible) box.append(edge('start'));
          if (b.endVisible) box.append(edge('end'));
        }
        return box;
      });
      const p = this.paint;
      if (lane.kind === 'mine' && p) {
        const a = Math.max(v.x0, v.x(p.lo));
        const z = Math.min(v.x1, Math.max(a + 2, v.x(p.hi + 1)));
        if (z > a) {
          const box = h('div', { class: 'lane-paint', attrs: { 'data-erase': String(p.erase) } });
          box.style.left = `${a}px`;
          box.style.width = `${z - a}px`;
          items.push(box);
        }
      }
      const row = h(
        'div',
        { class: 'lane', attrs: { 'data-kind': lane.kind, 'data-annotator': lane.name } },
        head,
        ...items,
      );
      row.style.height = `${rowCount * ROW_PX + 2}px`;
      rows.push(row);
    }
    this.element.replaceChildren(...rows);
  }

  private laneX(e: PointerEvent): number {
    return e.clientX - this.element.getBoundingClientRect().left;
  }

  private onPointerDown(e: PointerEvent): void {
    if (e.button !== 0) return;
    const target = e.target as HTMLElement;
    const box = target.closest<HTMLElement>('.lane-range');
    const lane = target.closest<HTMLElement>('.lane');
    if (!box || !lane) return;
    const index = Number(box.dataset.index);
    const handle = target.closest<HTMLElement>('.lane-edge');
    if (handle && lane.dataset.kind === 'mine') {
      e.preventDefault();
      const s = this.mine()?.segments[index];
      if (!s) return;
      this.element.setPointerCapture(e.pointerId);
      const which = handle.dataset.edge as Edge;
      // The edge moves by as much as the pointer does, wherever on the handle it was grabbed.
      this.drag = {
        index,
        edge: which,
        from: which === 'start' ? s.start : s.end,
        grab: this.view.position(this.laneX(e)),
        start: s.start,
        end: s.end,
        box,
        pointer: e.pointerId,
      };
      box.classList.add('is-dragging');
      this.store.pause();
      return;
    }
    // A click on a range goes to the frame under the pointer.
    this.store.pause();
    this.store.seek(this.view.frameAt(this.laneX(e)));
  }

  private onPointerMove(e: PointerEvent): void {
    const d = this.drag;
    if (!d || e.pointerId !== d.pointer) return;
    const segs = this.mine()?.segments ?? [];
    if (!segs[d.index]) return;
    const r = dragEdge(
      segs,
      d.index,
      d.edge,
      d.from + this.view.position(this.laneX(e)) - d.grab,
      this.store.frameCount,
    );
    d.start = r.start;
    d.end = r.end;
    const a = Math.max(this.view.x0, this.view.x(r.start));
    const b = Math.min(this.view.x1, this.view.x(r.end));
    d.box.style.left = `${a}px`;
    d.box.style.width = `${Math.max(3, b - a)}px`;
    d.box.dataset.start = String(r.start);
    d.box.dataset.end = String(r.end);
    // The edge being moved is shown on the stage: the playhead follows it.
    this.store.seek(d.edge === 'start' ? r.start : Math.max(r.start, r.end - 1));
  }

  private onPointerUp(e: PointerEvent, commit: boolean): void {
    const d = this.drag;
    if (!d || e.pointerId !== d.pointer) return;
    this.drag = null;
    const s = this.mine()?.segments[d.index];
    if (commit && s && (s.start !== d.start || s.end !== d.end)) this.onResize(d.index, d.start, d.end);
    else this.render();
  }

  private mine(): Lane | undefined {
    return this.lanes.find((l) => l.kind === 'mine');
  }
}

function edge(which: Edge): HTMLElement {
  return h('span', {
    class: 'lane-edge',
    attrs: { 'data-edge': which, title: t(which === 'start' ? 'lane.dragStart' : 'lane.dragEnd') },
  });
}
