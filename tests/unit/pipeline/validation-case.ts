import type { Recording } from '../../../src/core/recording/recording.js';
import { loadModels } from '../../../src/models/load.js';
import type { Models } from '../../../src/models/model-types.js';
import { REPO_MODELS_DIR, fsModelSource } from '../../../src/models/node/fs-source.js';
import { DEFAULT_SETTINGS, type PipelineSettings } from '../../../src/pipeline/settings.js';
import { loadItem, planDataset } from '../../../src/training/dataset-plan.js';
import { readLabanotation } from '../../../src/training/node/labanotation-files.js';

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
