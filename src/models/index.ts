// The public surface of src/models: what the rest of the tree imports from it.
export { CachedReliability } from './cached-reliability.js';
export { contactHintsOf, MODEL_CARD_FILE, parseModelCard } from './card.js';
export { modelInfo } from './info.js';
export type { ModelInfo } from './info.js';
export { createReliabilityModel, loadModels } from './load.js';
export type { Models, MotionSegment, ReliabilityModel } from './model-types.js';
export { checkModelOutput, ModelOutputError } from './output-check.js';
export { urlModelSource } from './source.js';
export { ReliabilityPool } from './reliability-pool.js';
export type { FromScorer, ReliabilitySpec, ScorerPort, ToScorer } from './reliability-protocol.js';
export { serveReliability } from './reliability-service.js';
export { multiplyAddsPerWindow } from './network-cost.js';
