import { JOINT_NAMES, PART_COUNT, PART_JOINTS, PART_NAMES } from '../../core/index.js';
import type { AppStore } from '../app-state.js';
import { h } from '../dom.js';
import { fmtRatio, t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import { FLAG_BASELINE, FLAG_GUESS, FLAG_PROPOSED } from '../../scoring/index.js';
import { flagsItsPart, methodsOf } from '../../pipeline/index.js';
import { BodyMap } from './body-map.js';
import { ratioCss } from './colour.js';
import { ratioLabel } from './ratio-label.js';
import { segmentColour } from './colour.js';
import { untrackedLine, untrackedParts } from './untracked-line.js';

/**
 * The explanation for the frame under the playhead: the body map, what is replaced (part, which method
 * flagged it, the joints with how many times their threshold they score: "12.2× threshold"; the raw
 * scores and thresholds in each number's tooltip and under "Scores and thresholds"), the parts that are
 * not tracked (only inferred joints: never flagged by the autoencoder, and never called replaced for it)
 * and the replacement segment.
 */
export function methodKeys(flags: number): StringKey[] {
  const out: StringKey[] = [];
  if (flags & FLAG_PROPOSED) out.push('method.proposed');
  if (flags & FLAG_BASELINE) out.push('method.baseline');
  if (flags & FLAG_GUESS) out.push('method.guess');
  return out;
}

export class ExplainPanel {
  readonly bodyMapSection: HTMLElement;
  /** What is replaced: the flagged parts and, under them, the segment that replaces them. */
  readonly flagsSection: HTMLElement;
  private readonly map = new BodyMap();
  private readonly summary: HTMLElement;
  private readonly list: HTMLElement;
  /** The raw numbers for experts: closed by default, and it stays as the user left it while playing. */
  private readonly raw: HTMLDetailsElement;
  private readonly rawBody: HTMLElement;
  /** "Not tracked (…): left leg" for the frame, hidden when every part is tracked. */
  private readonly untrackedNote: HTMLElement;
  private readonly untrackedText: HTMLElement;
  private lastUntracked = '\u0000';
  private readonly segBody: HTMLElement;
  private readonly frameLabel: HTMLElement;
  private lastSummary = '';

  constructor(private readonly store: AppStore) {
    this.frameLabel = h('span', { class: 'card-meta' });
    const legend = h(
      'ul',
      { class: 'legend', attrs: { 'aria-hidden': 'true' } },
      legendItem(0.5, 'panel.legend.low'),
      legendItem(0.97, 'panel.legend.near'),
      legendItem(1.4, 'panel.legend.over'),
      h(
        'li',
        { attrs: { 'data-legend': 'untracked' } },
        h('span', { class: 'swatch swatch-untracked' }),
        h('span', { i18n: 'panel.legend.untracked' }),
      ),
    );
    this.bodyMapSection = h(
      'section',
      { class: 'card card-bodymap', attrs: { 'aria-labelledby': 'bm-h' } },
      h('header', { class: 'card-head' }, h('h2', { id: 'bm-h', i18n: 'panel.bodyMap' }), this.frameLabel),
      h('div', { class: 'body-map-wrap' }, this.map.element),
      legend,
    );
    this.summary = h('p', { class: 'flags-summary', attrs: { 'aria-live': 'polite', 'data-testid': 'flags-summary' } });
    this.list = h('ul', { class: 'flag-list', attrs: { 'data-testid': 'flag-list' } });
    this.untrackedText = h('span');
    this.untrackedNote = h(
      'p',
      { class: 'untracked-note', attrs: { 'data-testid': 'untracked', hidden: true } },
      h('span', { class: 'swatch swatch-untracked', attrs: { 'aria-hidden': 'true' } }),
      this.untrackedText,
    );
    this.rawBody = h('tbody');
    this.raw = h(
      'details',
      { class: 'flag-raw', attrs: { 'data-testid': 'flag-raw', hidden: true } },
      h('summary', { i18n: 'panel.flags.raw' }),
      h(
        'table',
        { class: 'flag-raw-table num' },
        h(
          'thead',
          {},
          h(
            'tr',
            {},
            h('th', { i18n: 'panel.flags.raw.joint', attrs: { scope: 'col' } }),
            h('th', { i18n: 'panel.flags.raw.method', attrs: { scope: 'col' } }),
            h('th', { i18n: 'panel.flags.raw.score', attrs: { scope: 'col' } }),
            h('th', { i18n: 'panel.flags.raw.threshold', attrs: { scope: 'col' } }),
            h('th', { i18n: 'panel.flags.raw.ratio', attrs: { scope: 'col' } }),
          ),
        ),
        this.rawBody,
      ),
    );
    this.segBody = h('div', { class: 'segment-body', attrs: { 'data-testid': 'segment', 'aria-live': 'polite' } });
    this.flagsSection = h(
      'section',
      { class: 'card card-flags', attrs: { 'aria-labelledby': 'fl-h' } },
      h('header', { class: 'card-head' }, h('h2', { id: 'fl-h', i18n: 'panel.flags' })),
      this.summary,
      this.list,
      this.raw,
      this.untrackedNote,
      h(
        'div',
        { class: 'segment-block', attrs: { role: 'group', 'aria-labelledby': 'sg-h' } },
        h('h3', { id: 'sg-h', class: 'sub-head', i18n: 'panel.segment' }),
        this.segBody,
      ),
    );

    store.on('frame', () => this.render());
    store.on('scores', (r) => {
      const f = store.frame;
      if (f >= r.start && f < r.end) this.render();
    });
    store.on('recording', () => this.render());
    store.on('locale', () => {
      this.map.translate();
      this.lastSummary = '';
      this.lastUntracked = '\u0000';
      this.render();
    });
    this.render();
  }

  render(): void {
    const track = this.store.track;
    const f = this.store.frame;
    this.frameLabel.textContent = this.store.frameCount ? t('panel.frameInfo', { frame: f }) : '';
    if (!track?.has(f)) {
      this.map.update({ joints: null, jointFlags: null, partFlags: null, untracked: null });
      this.setSummary(t('panel.notScored'), 'pending');
      this.list.replaceChildren();
      this.setRaw([]);
      this.setUntracked(null);
      this.segBody.replaceChildren(h('p', { class: 'muted', text: t('panel.notScored') }));
      return;
    }
    const joints = JOINT_NAMES.map((_, j) => track.explain(f, j));
    const jf = track.jointFlagsAt(f);
    const pf = track.partFlagsAt(f);
    // Untracked parts: only with a body (without one nothing is tracked, and the summary says idle).
    const ut = track.present[f] ? track.untrackedAt(f) : null;
    this.map.update({ joints, jointFlags: jf, partFlags: pf, untracked: ut });
    this.setUntracked(ut);

    const flaggedParts: number[] = [];
    for (let p = 0; p < PART_COUNT; p++) if (pf[p]) flaggedParts.push(p);
    const idle = track.idle[f] === 1;
    if (idle) this.setSummary(t(track.present[f] ? 'stage.status.allFlagged' : 'stage.status.idle'), 'idle');
    else if (!flaggedParts.length) this.setSummary(t('panel.flags.none'), 'live');
    else
      this.setSummary(
        t('stage.status.replacing', {
          parts: flaggedParts.map((p) => t(`part.${PART_NAMES[p]!}`)).join(t('list.sep')),
        }),
        'flagged',
      );

    const rawRows: HTMLElement[] = [];
    const items = flaggedParts.map((p) => {
      const part = PART_NAMES[p]!;
      const partJoints = PART_JOINTS[part];
      // The joints that flagged it. Held for the sensor's guess alone, no score flagged it: say why instead.
      // Held by a method with none of its joints over the threshold now (hysteresis, dwell, the legs kept
      // together, crossed legs kept until they uncross): say why, and list its highest-scoring joint that
      // can flag it, if any scores at all (a limb root never flags; nothing measured scores 0).
      const guessOnly = methodsOf(pf[p]!) === 'guess';
      let shown = partJoints.filter((j) => jf[j]);
      const held = !guessOnly && !shown.length;
      if (held) {
        const best = partJoints.filter(flagsItsPart).reduce((a, b) => (joints[b]!.ratio > joints[a]!.ratio ? b : a));
        if (joints[best]!.ratio > 0) shown = [best];
      }
      const methods = methodKeys(pf[p]!);
      // Why in words where no joint's score says it: an arm is replaced for its guess as shown (ShownGuard),
      // legs for a guess bringing them together; a part held with no joint over its threshold.
      const why: { id: string; key: StringKey } | null = guessOnly
        ? { id: 'guess-why', key: part.endsWith('_arm') ? 'panel.flags.guessArm' : 'panel.flags.guess' }
        : held
          ? { id: 'held-why', key: part.endsWith('_leg') ? 'panel.flags.heldLeg' : 'panel.flags.held' }
          : null;
      return h(
        'li',
        { class: 'flag-item', attrs: { 'data-part': part, 'data-methods': methods.map((m) => m.slice(7)).join(' ') } },
        h(
          'div',
          { class: 'flag-head' },
          h('span', { class: 'flag-part', text: t(`part.${part}`) }),
          ...methods.map((m) => h('span', { class: `badge badge-${m.slice(7)}`, text: t(m) })),
        ),
        ...(why ? [h('p', { class: 'flag-why', attrs: { 'data-testid': why.id }, text: t(why.key) })] : []),
        h(
          'ul',
          { class: 'flag-joints' },
          ...shown.map((j) => {
            const r = joints[j]!;
            rawRows.push(
              h(
                'tr',
                { attrs: { 'data-joint': JOINT_NAMES[j]! } },
                h('th', { attrs: { scope: 'row' }, text: t(`joint.${JOINT_NAMES[j]!}`) }),
                h('td', { text: t(`method.${r.method}`) }),
                h('td', { text: r.score.toFixed(2) }),
                h('td', { text: r.threshold.toFixed(2) }),
                h('td', { text: fmtRatio(r.ratio) }),
              ),
            );
            return h(
              'li',
              { class: 'flag-joint', attrs: { 'data-joint': JOINT_NAMES[j]!, 'data-method': r.method } },
              h('span', { class: 'swatch', attrs: { style: `background:${ratioCss(r.ratio)}` } }),
              h(
                'span',
                { class: 'flag-joint-name' },
                h('span', { text: t(`joint.${JOINT_NAMES[j]!}`) }),
                // A joint scored by a contact channel: say in words what its number means.
                ...(r.method === 'proposed' && this.store.contactHints[j]
                  ? [
                      h('span', {
                        class: 'flag-joint-why',
                        attrs: { 'data-testid': 'contact-hint', 'data-kind': this.store.contactHints[j]! },
                        text: t(`panel.flags.contact.${this.store.contactHints[j]!}`),
                      }),
                    ]
                  : []),
              ),
              ratioChip(r),
            );
          }),
        ),
      );
    });
    this.list.replaceChildren(...items);
    this.setRaw(rawRows);

    const seg = track.segment[f]!;
    if (seg < 0) {
      this.segBody.replaceChildren(h('p', { class: 'muted', text: t('panel.segment.none') }));
      this.segBody.dataset.segment = '';
    } else {
      const name = this.store.segmentNames[seg] ?? `#${seg}`;
      this.segBody.dataset.segment = name;
      this.segBody.replaceChildren(
        h(
          'div',
          { class: 'segment-name' },
          h('span', { class: 'swatch', attrs: { style: `background:${segmentColour(seg)}` } }),
          h('strong', { text: name }),
        ),
        h(
          'dl',
          { class: 'segment-facts' },
          h('div', {}, h('dt', { text: t('panel.segment.index') }), h('dd', { class: 'num', text: String(seg) })),
          h(
            'div',
            {},
            h('dt', { text: t('panel.segment.tau') }),
            h('dd', { class: 'num', text: String(track.tau[f]) }),
          ),
        ),
      );
    }
  }

  private setRaw(rows: HTMLElement[]): void {
    this.rawBody.replaceChildren(...rows);
    this.raw.hidden = rows.length === 0;
  }

  private setUntracked(bits: ArrayLike<number> | null): void {
    const text = untrackedLine(bits);
    if (text === this.lastUntracked) return;
    this.lastUntracked = text;
    this.untrackedText.textContent = text;
    this.untrackedNote.hidden = !text;
    this.untrackedNote.dataset.parts = untrackedParts(bits)
      .map((p) => PART_NAMES[p]!)
      .join(' ');
  }

  private setSummary(text: string, state: string): void {
    const key = `${state}|${text}`;
    if (key === this.lastSummary) return;
    this.lastSummary = key;
    this.summary.textContent = text;
    this.summary.dataset.state = state;
  }
}

/** "12.2× threshold", with the raw numbers in its tooltip. */
export function ratioChip(r: { score: number; threshold: number; ratio: number }): HTMLElement {
  const long = t('panel.flags.ratioLong', {
    ratio: fmtRatio(r.ratio),
    score: r.score.toFixed(2),
    threshold: r.threshold.toFixed(2),
  });
  return h('span', {
    class: `num flag-ratio${r.ratio >= 1 ? ' flag-ratio-over' : ''}`,
    attrs: { title: long, 'data-testid': 'flag-ratio', 'data-score': r.score, 'data-threshold': r.threshold },
    text: ratioLabel(r.ratio),
  });
}

function legendItem(ratio: number, key: StringKey): HTMLElement {
  return h(
    'li',
    {},
    h('span', { class: 'swatch', attrs: { style: `background:${ratioCss(ratio)}` } }),
    h('span', { i18n: key }),
  );
}
