import { fmt, fmtRatio, fmtTime, t } from '../i18n/i18n.js';
import type { StringKey } from '../i18n/strings.js';
import { h } from '../dom.js';
import type { OutputView } from '../../scoring/index.js';

/**
 * The judged output in words, for the panel and the evaluation view: one table of the measures that
 * `decorum score` prints as summary.output (each with its goal), and the worst moment of the clip.
 */
export function outputTable(v: OutputView): HTMLElement {
  const s = v.summary;
  const row = (key: StringKey, value: string, goal: string, met: boolean, field: string) =>
    h(
      'tr',
      { attrs: { 'data-measure': field, 'data-met': String(met) } },
      h('td', { i18n: key }),
      h('td', { class: 'num', text: value }),
      h('td', { class: 'muted', text: t('output.goal', { goal }) }),
    );
  return h(
    'table',
    { class: 'eval-table output-table', attrs: { 'data-testid': 'output-measures' } },
    h(
      'tbody',
      {},
      row('output.flaggedFrames', String(s.flaggedFrames), '0', s.flaggedFrames === 0, 'flaggedFrames'),
      row('output.worstSeam', fmt(s.worstSeamStepRatio, 2), '≤ 1', s.worstSeamStepRatio <= 1, 'worstSeamStepRatio'),
      row('output.addedGestures', String(s.addedGestures), '0', s.addedGestures === 0, 'addedGestures'),
      row(
        'output.interpenetration',
        String(s.interpenetrationFrames),
        '0',
        s.interpenetrationFrames === 0,
        'interpenetrationFrames',
      ),
      row('output.footSlide', fmt(s.footSlideMm, 1), '0', s.footSlideMm === 0, 'footSlideMm'),
    ),
  );
}

/** "Worst moment: 0:12.9, a seam 1.6× the operator's own fastest step." (null: nothing stands out). */
export function worstMomentText(v: OutputView, fps: number): string | null {
  const w = v.worst;
  if (!w) return null;
  const what = t(`output.measure.${w.measure}` as StringKey, { ratio: fmtRatio(w.score) });
  return t('panel.output.worst', { time: fmtTime(w.frame / fps), what });
}
