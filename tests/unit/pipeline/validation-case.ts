import type { Recording } from '../../../src/core/recording/recording.js';
import { loadModels } from '../../../src/models/load.js';
import type { Models } from '../../../src/models/model-types.js';
import { REPO_MODELS_DIR, fsModelSource } from '../../../src/models/node/fs-source.js';
import { DEFAULT_SETTINGS, type PipelineSettings } from '../../../src/pipeline/settings.js';
import { loadItem, planDataset } from '../../../src/training/dataset-plan.js';
import { readLabanotation } from '../../../src/training/node/labanotation-files.js';
import { SCENARIOS } from '../../../src/synth/index.js';

/**
 * A recording of the validation split, the committed models and the proposed method's settings: the real
 * parts some pipeline tests run on (the test split is never read in tests).
 */
export async function validationCase(
  name: string,
): Promise<{ rec: Recording; models: Models; settings: PipelineSettings }> {
  const item = planDataset(false).find((i) => i.name === name && i.split === 'validation');
  if (!item) throw new Error(`${name} is not a validation recording`);
  const rec = (await loadItem(item, readLabanotation)).recording;
  const models = await loadModels(fsModelSource(REPO_MODELS_DIR));
  return { rec, models, settings: { ...DEFAULT_SETTINGS, method: 'proposed' } };
}

/**
 * A synthetic recording in validation's style (sensor view, jitter 1) from a seed that no split uses
 * (610000 on), with the committed models: behaviour tests where validation has no such moment.
 */
export async function freshSynthCase(
  scenario: string,
  seed: number,
): Promise<{ rec: Recording; models: Models; settings: PipelineSettings }> {
  if (planDataset(false).some((i) => i.source === 'synth' && i.seed === seed))
    throw new Error(`seed ${seed} is in a split`);
  const sc = SCENARIOS.find((x) => x.name === scenario);
  if (!sc) throw new Error(`${scenario} is not a scenario`);
  const k = seed % 1000;
  const item = {
    name: `synth/fresh/${scenario}/${seed}`,
    split: 'validation' as const,
    source: 'synth' as const,
    scenario,
    appropriate: sc.appropriate,
    seed,
    seconds: scenario === 'day' ? 120 : 60,
    height: Math.round((1.5 + (k % 9) * 0.05 + 0.025) * 1000) / 1000,
    view: 'sensor' as const,
    jitter: 1,
  };
  const rec = (await loadItem(item, readLabanotation)).recording;
  const models = await loadModels(fsModelSource(REPO_MODELS_DIR));
  return { rec, models, settings: { ...DEFAULT_SETTINGS, method: 'proposed' } };
}
