import { CONTACT_CHANNEL_COUNTS, DecorumError } from '../core/index.js';
import type { ModelCard } from './card.js';
import { MODEL_CARD_FILE, parseModelCard } from './card.js';
import { parseLibrary } from './library.js';
import type { OrtOptions } from './ort.js';
import { type OrtSession, SerialSession, createSession } from './ort.js';
import { ReliabilityPool } from './reliability-pool.js';
import type { ReliabilitySpec, ScorerPort } from './reliability-protocol.js';
import { OnnxReliabilityModel } from './reliability.js';
import { OnnxSelectorModel } from './selector.js';
import type { ModelSource } from './source.js';
import type { Models, ReliabilityModel } from './model-types.js';

export interface LoadOptions extends OrtOptions {
  /** Largest batch per reliability run (default 512). */
  maxBatch?: number;
  /**
   * Workers to run the autoencoder on, each with its own session (a ReliabilityPool, for batch scoring).
   * Without it, or when they cannot start, the autoencoder runs in this thread; `onPoolFailed` says why.
   */
  scorers?: () => ScorerPort[];
  onPoolFailed?: (reason: string) => void;
}

/**
 * Loads the model card, both ONNX models and the segment library from one source. Each file's sha256 is
 * checked against the card where Web Crypto is available (Node, and browsers on https or localhost), so
 * a card and models from different training runs are never mixed.
 */
export async function loadModels(source: ModelSource, opts: LoadOptions = {}): Promise<Models> {
  const cardBytes = await source.bytes(MODEL_CARD_FILE);
  const card: ModelCard = parseModelCard(
    new TextDecoder().decode(cardBytes),
    `${source.name.replace(/\/?$/, '/')}${MODEL_CARD_FILE}`,
  );
  const [relBytes, selBytes, libBytes] = await Promise.all([
    source.bytes(card.reliability.file),
    source.bytes(card.selector.file),
    source.bytes(card.library.file),
  ]);
  await Promise.all([
    checkHash(relBytes, card.reliability.sha256, card.reliability.file),
    checkHash(selBytes, card.selector.sha256, card.selector.file),
    checkHash(libBytes, card.library.sha256, card.library.file),
  ]);
  const [rel, sel] = await Promise.all([createSession(relBytes, opts), createSession(selBytes, opts)]);
  const input = (s: typeof rel, name: string, file: string): void => {
    if (!s.inputNames.includes(name))
      throw new DecorumError(`no input "${name}" (has ${s.inputNames.join(', ')})`, { file });
  };
  input(rel, card.reliability.inputs[0]!.name, card.reliability.file);
  input(sel, card.selector.inputs[0]!.name, card.selector.file);
  const contact = proximityInput(card, rel.inputNames);
  const spec: ReliabilitySpec = {
    window: card.reliability.window,
    maxBatch: opts.maxBatch ?? 512,
    inputName: card.reliability.inputs[0]!.name,
    outputName: card.reliability.outputs[0]!.name,
    proximityName: contact?.name,
    channels: contact?.channels,
  };
  let reliability: ReliabilityModel = reliabilityOn(rel, spec);
  if (opts.scorers) {
    try {
      reliability = await ReliabilityPool.start(opts.scorers(), relBytes, spec, opts.wasmPaths);
      // The pool's workers hold their own sessions: this thread's (built to check the model) is not used.
      await rel.release();
    } catch (e) {
      opts.onPoolFailed?.(e instanceof Error ? e.message : String(e));
    }
  }
  return {
    reliability,
    selector: new OnnxSelectorModel(
      new SerialSession(sel),
      card.selector.window,
      card.library.K,
      card.selector.inputs[0]!.name,
      card.selector.outputs[0]!.name,
    ),
    library: parseLibrary(libBytes, card),
    thresholds: {
      joint: Float32Array.from(card.thresholds.joint),
      holdFrames: card.thresholds.holdFrames,
      lookaheadFrames: card.thresholds.lookaheadFrames,
    },
    card,
  };
}

/**
 * The reliability model's contact input and its channel count, when the card lists one (models trained
 * before it have none; models before the posture channels take the 2 face channels).
 */
function proximityInput(
  card: ModelCard,
  sessionInputs: readonly string[],
): { name: string; channels: number } | undefined {
  const spec = card.reliability.inputs[1];
  if (!spec) return undefined;
  const file = card.reliability.file;
  const channels = Number(spec.shape[2]);
  if (spec.name !== 'proximity' || !CONTACT_CHANNEL_COUNTS.includes(channels)) {
    throw new DecorumError(`second input must be "proximity" [batch, window, ${CONTACT_CHANNEL_COUNTS.join(' or ')}]`, {
      file,
      field: 'reliability.inputs[1]',
    });
  }
  if (!sessionInputs.includes(spec.name))
    throw new DecorumError(`no input "${spec.name}" (has ${sessionInputs.join(', ')})`, { file });
  return { name: spec.name, channels };
}

function reliabilityOn(session: OrtSession, spec: ReliabilitySpec): OnnxReliabilityModel {
  return new OnnxReliabilityModel(
    new SerialSession(session),
    spec.window,
    spec.maxBatch,
    spec.inputName,
    spec.outputName,
    spec.proximityName,
    spec.channels,
  );
}

/** The autoencoder from its ONNX bytes as loadModels built it (what a pool worker runs). */
export async function createReliabilityModel(
  bytes: Uint8Array,
  spec: ReliabilitySpec,
  opts: OrtOptions = {},
): Promise<ReliabilityModel> {
  return reliabilityOn(await createSession(bytes, opts), spec);
}

async function checkHash(bytes: Uint8Array, expected: string, file: string): Promise<void> {
  const subtle = globalThis.crypto?.subtle;
  if (!subtle) return;
  const digest = new Uint8Array(await subtle.digest('SHA-256', bytes.slice().buffer));
  const hex = Array.from(digest, (b) => b.toString(16).padStart(2, '0')).join('');
  if (hex !== expected) throw new DecorumError(`sha256 ${hex} differs from the model card's ${expected}`, { file });
}
