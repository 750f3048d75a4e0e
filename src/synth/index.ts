// The public surface of src/synth: what the rest of the tree imports from it.
export { generate } from './generate.js';
export type { GenerateOptions, SynthResult } from './generate.js';
export { BEHAVIOURS, SCENARIOS } from './scenarios.js';
