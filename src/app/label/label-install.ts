import type { AppStore } from '../app-state.js';
import { EvalView } from './eval-view.js';
import { LabelMode } from './label-mode.js';
import { LabelStore } from './label-store.js';

/** Plugs label mode and the evaluation view into the shell (panels, keys and a timeline layer). */
export async function installLabelMode(
  store: AppStore,
  modelsUrl: string,
): Promise<{ labels: LabelMode; evaluation: EvalView }> {
  const labelStore = await LabelStore.open();
  const labels = new LabelMode(store, labelStore);
  const evaluation = new EvalView(store, labels, modelsUrl);
  return { labels, evaluation };
}
