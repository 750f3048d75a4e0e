import {
  J,
  JOINT_COUNT,
  JOINT_NAMES,
  JOINT_PART,
  PARENT,
  PART_COUNT,
  PART_JOINTS,
  PART_NAMES,
} from '../../core/index.js';
import { svg } from '../dom.js';
import { t } from '../i18n/i18n.js';
import { flagsItsPart } from '../../pipeline/index.js';
import { ratioCss } from './colour.js';

/**
 * The body map: a front-view figure (the performer faces you, so their left is on your right) drawn as
 * soft limbs, with a dot per joint coloured by score against threshold. Replaced parts glow. The joints
 * of an untracked part (the sensor only inferred them) are hollow grey dashed dots on a faded limb: no
 * colour, since their scores are not evidence. A diagram, not the pose: it stays still so a glance finds
 * the same joint in the same place.
 */
const P: [number, number][] = new Array(JOINT_COUNT).fill(null).map(() => [100, 100] as [number, number]);
const put = (j: number, x: number, y: number): void => {
  P[j] = [x, y];
};
put(J.Head, 100, 30);
put(J.Neck, 100, 60);
put(J.SpineShoulder, 100, 76);
put(J.SpineMid, 100, 118);
put(J.SpineBase, 100, 156);
for (const [side, s] of [
  ['Left', 1],
  ['Right', -1],
] as const) {
  const x = (dx: number): number => 100 + s * dx;
  put(J[`Shoulder${side}`], x(30), 82);
  put(J[`Elbow${side}`], x(44), 124);
  put(J[`Wrist${side}`], x(52), 162);
  put(J[`Hand${side}`], x(55), 175);
  put(J[`HandTip${side}`], x(57), 190);
  put(J[`Thumb${side}`], x(47), 180);
  put(J[`Hip${side}`], x(15), 162);
  put(J[`Knee${side}`], x(19), 224);
  put(J[`Ankle${side}`], x(21), 282);
  put(J[`Foot${side}`], x(28), 294);
}

/** Limb width per part, in viewBox units. */
const LIMB: Record<(typeof PART_NAMES)[number], number> = {
  head: 14,
  torso: 30,
  left_arm: 13,
  right_arm: 13,
  left_leg: 17,
  right_leg: 17,
};

export interface JointReading {
  score: number;
  threshold: number;
  ratio: number;
}

export interface BodyMapState {
  /** 25 readings (score against the threshold of the method that matters), or null when not scored yet. */
  joints: readonly JointReading[] | null;
  /** 25 flags (0 = live). */
  jointFlags: ArrayLike<number> | null;
  /** 6 flags (0 = live). */
  partFlags: ArrayLike<number> | null;
  /** 6 bits, 1 where the part is untracked (ScoreTrack.untrackedAt); null or absent: all tracked. */
  untracked?: ArrayLike<number> | null;
}

export class BodyMap {
  readonly element: SVGSVGElement;
  private readonly partGroups: SVGGElement[] = [];
  private readonly dots: SVGCircleElement[] = [];
  private readonly rings: SVGCircleElement[] = [];
  private readonly dotTitles: SVGTitleElement[] = [];
  private readonly sideLabels: SVGTextElement[] = [];

  constructor() {
    const root = svg('svg', { viewBox: '0 0 200 310', class: 'body-map', role: 'img' });
    this.element = root;
    const limbs = svg('g', { class: 'bm-limbs' });
    root.append(limbs);
    PART_NAMES.forEach((part) => {
      const g = svg('g', { class: 'bm-part', 'data-part': part });
      const w = LIMB[part];
      if (part === 'head') {
        g.append(svg('circle', { cx: P[J.Head]![0], cy: P[J.Head]![1] - 2, r: 19, class: 'bm-shape' }));
        g.append(line(J.Head, J.Neck, w));
      } else if (part === 'torso') {
        const ls = P[J.ShoulderLeft]!;
        const rs = P[J.ShoulderRight]!;
        const lh = P[J.HipLeft]!;
        const rh = P[J.HipRight]!;
        const d = `M${rs[0] + 4} ${rs[1] - 8} L${ls[0] - 4} ${ls[1] - 8} Q${ls[0] + 2} ${ls[1] + 30} ${lh[0] + 8} ${lh[1]} L${rh[0] - 8} ${rh[1]} Q${rs[0] - 2} ${rs[1] + 30} ${rs[0] + 4} ${rs[1] - 8} Z`;
        g.append(svg('path', { d, class: 'bm-shape', 'stroke-width': 10, 'stroke-linejoin': 'round' }));
      } else {
        for (const j of PART_JOINTS[part]) {
          const p = PARENT[j]!;
          // Thumbs and finger tips are drawn as dots only; the limb ends at the hand.
          if (j === J.ThumbLeft || j === J.ThumbRight || j === J.HandTipLeft || j === J.HandTipRight) continue;
          const from = part.endsWith('arm') && (j === J.ShoulderLeft || j === J.ShoulderRight) ? -1 : p;
          if (from < 0) continue;
          g.append(line(from, j, w));
        }
      }
      limbs.append(g);
      this.partGroups.push(g);
    });
    const bones = svg('g', { class: 'bm-bones' });
    for (let j = 0; j < JOINT_COUNT; j++) {
      const p = PARENT[j]!;
      if (p >= 0) bones.append(line(p, j, 1.2));
    }
    root.append(bones);
    const dots = svg('g', { class: 'bm-dots' });
    for (let j = 0; j < JOINT_COUNT; j++) {
      const [x, y] = P[j]!;
      const small = JOINT_NAMES[j]!.startsWith('Thumb') || JOINT_NAMES[j]!.startsWith('HandTip');
      const ring = svg('circle', { cx: x, cy: y, r: small ? 6 : 8.5, class: 'bm-ring' });
      // A limb root is drawn faded: scored and shown, but it never flags its limb.
      const cls = flagsItsPart(j) ? 'bm-dot' : 'bm-dot bm-root';
      const dot = svg('circle', { cx: x, cy: y, r: small ? 3.2 : 5.5, class: cls, 'data-joint': JOINT_NAMES[j]! });
      const title = svg('title');
      dot.append(title);
      dots.append(ring, dot);
      this.rings.push(ring);
      this.dots.push(dot);
      this.dotTitles.push(title);
    }
    root.append(dots);
    // Which side is which: the performer faces the viewer.
    const r = svg('text', { x: 22, y: 306, class: 'bm-side' });
    const l = svg('text', { x: 178, y: 306, class: 'bm-side', 'text-anchor': 'end' });
    this.sideLabels.push(r, l);
    root.append(r, l);
    this.translate();
  }

  translate(): void {
    this.element.setAttribute('aria-label', t('panel.bodyMapDesc'));
    this.sideLabels[0]!.textContent = t('panel.side.right');
    this.sideLabels[1]!.textContent = t('panel.side.left');
  }

  update(s: BodyMapState): void {
    for (let p = 0; p < PART_COUNT; p++) {
      const f = s.partFlags?.[p] ?? 0;
      const g = this.partGroups[p]!;
      g.classList.toggle('flagged', f !== 0);
      g.classList.toggle('untracked', s.joints !== null && (s.untracked?.[p] ?? 0) !== 0);
    }
    for (let j = 0; j < JOINT_COUNT; j++) {
      const dot = this.dots[j]!;
      const name = t(`joint.${JOINT_NAMES[j]!}`);
      if (!s.joints) {
        dot.style.fill = '';
        dot.classList.add('unscored');
        dot.classList.remove('untracked');
        this.rings[j]!.classList.remove('on');
        this.dotTitles[j]!.textContent = name;
        continue;
      }
      dot.classList.remove('unscored');
      const { score, threshold: thr, ratio } = s.joints[j]!;
      const untracked = (s.untracked?.[JOINT_PART[j]!] ?? 0) !== 0;
      dot.classList.toggle('untracked', untracked);
      // Dots never fade into the figure: the low end of the scale starts at a visible green. An untracked
      // joint's score is no evidence: no colour (the stylesheet draws it hollow).
      dot.style.fill = untracked ? '' : ratioCss(Math.max(0.5, ratio));
      const flagged = (s.jointFlags?.[j] ?? 0) !== 0;
      this.rings[j]!.classList.toggle('on', flagged);
      dot.classList.toggle('flagged', flagged);
      const reading = t('panel.flags.score', { score: score.toFixed(2), threshold: thr.toFixed(2) });
      // A limb root's score is shown, faded, but never flags its limb (flags.ts says why): say so.
      const why = flagsItsPart(j) ? '' : ` (${t('panel.root.joint')})`;
      this.dotTitles[j]!.textContent = untracked
        ? `${name}: ${t('panel.untracked.joint')}`
        : `${name}: ${reading}${why}`;
    }
  }
}

function line(a: number, b: number, width: number): SVGLineElement {
  const [x1, y1] = P[a]!;
  const [x2, y2] = P[b]!;
  return svg('line', { x1, y1, x2, y2, 'stroke-width': width, 'stroke-linecap': 'round', class: 'bm-shape' });
}
