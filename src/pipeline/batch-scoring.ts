import { bodyFrame, bridgeShortGaps, FEATURE_SIZE, headingOf, JOINT_COUNT, type RootTransform } from '../core/index.js';
import type { Models } from '../models/index.js';
import { FrameStep } from './frame-step.js';
import { PoseHistory } from './history.js';
import type { PreparedFrame } from './input-check.js';
import { prepareInput } from './input-check.js';
import type { LiveBlend } from './live-blend.js';
import { checkLiveBlend } from './live-blend.js';
import type { FrameOutput } from './pipeline-types.js';
import { evidenceFor, scoreHoldFor, scoreWindows, useMeasured, type WindowScores } from './reliability-windows.js';
import type { HeldFrame } from './score-hold.js';
import { SummaryCounter, type ScoreSummary } from './score-summary.js';
import type { PipelineSettings } from './settings.js';
import { WindowMasks } from './window-masks.js';

export interface ScoreOptions {
  /** Autoencoder windows per batch (throughput only; the outputs do not depend on it). */
  batch?: number;
  /** Root shown before the first tracked frame (default: that frame's root, so the avatar waits there). */
  initialRoot?: RootTransform;
  /** As PipelineOptions.liveBlend (default off); the same value gives createPipeline's outputs. */
  liveBlend?: LiveBlend;
  /** As PipelineOptions.lookahead (default: the model card's). */
  lookahead?: number;
}

/**
 * A whole recording through the pipeline. The autoencoder's windows are batched (they depend on the
 * input alone); everything else runs frame by frame exactly as createPipeline's step and then its flush,
 * so the outputs are the same (bit for bit, given the same initialRoot: here the first tracked frame's by
 * default). With onFrame the frames stream out and are not kept; without it they come back in `frames`.
 *
 * A gap of nobody of up to 1 s between two bodies is first bridged (bridgeShortGaps), as the live camera's
 * presence rule bridges it before createPipeline sees it: the frames play the motion between the bodies,
 * never idle motion and a swing back (development stretch 610058: arms up, lost twice for 0.8 s, came
 * back down and up again 3 rad, and our own detector flagged 50 output frames of it).
 */
export async function scoreRecording(
  source: {
    fps: number;
    frameCount: number;
    positions: Float32Array;
    confidence: Float32Array;
    present: Uint8Array;
  },
  models: Models,
  settings: PipelineSettings,
  onFrame?: (f: FrameOutput) => void | Promise<void>,
  options: ScoreOptions = {},
): Promise<{ frames: FrameOutput[]; summary: ScoreSummary }> {
  const recording = bridgeShortGaps(source);
  const step = new FrameStep(models, settings, recording.fps);
  step.rootBlend.initial = options.initialRoot ?? firstTrackedRoot(recording);
  step.liveBlend = checkLiveBlend(options.liveBlend);
  const W = models.reliability.window;
  const B = Math.max(1, Math.floor(options.batch ?? 256));
  // With a pool of workers, that many batches are scored at once while this thread runs the frames of
  // the oldest (in frame order, as ever); one more is prepared meanwhile. One thread: one at a time.
  const depth = Math.max(1, Math.floor(models.reliability.parallelism ?? 1));
  const ahead = depth > 1 ? depth + 1 : 1;
  const inputs = new PoseHistory(W);
  const masks = new WindowMasks(W, models);
  const buffers = Array.from({ length: ahead }, () => ({
    windows: new Float32Array(Math.max(2, B) * W * FEATURE_SIZE),
    masks: new Uint8Array(Math.max(2, B) * W * JOINT_COUNT),
    shown: { masks: new Uint8Array(B * W * JOINT_COUNT), sides: new Uint8Array(B) },
    frames: new Int32Array(B),
  }));
  const hold = scoreHoldFor(models, options.lookahead);
  const evidence = evidenceFor(models);
  const frames: FrameOutput[] = [];
  const counter = new SummaryCounter(step.settings.method);
  const n = recording.frameCount;
  if (recording !== source)
    for (let f = 0; f < n; f++) if (!source.present[f]) counter.summary.bridged += recording.present[f]!;
  const emit = async (f: HeldFrame<PreparedFrame>): Promise<void> => {
    const out = await step.stepHeld(f);
    counter.add(out);
    if (onFrame) await onFrame(out);
    else frames.push(out);
  };
  // A frame whose scores are not finite numbers fails the whole recording (DecorumError naming the frame),
  // as a malformed frame does: a recording is scored for its summary, its flags and its output motion,
  // and none has a per-frame recovery that would not hide it (left out, the frames after it would shift
  // and their windows would join motion across it; scored 0 or untracked, it would count as appropriate
  // or as nobody there). The live pipeline (createPipeline) refuses the frame and goes on instead.
  const batches: { prepared: (PreparedFrame | null)[]; scores: Promise<WindowScores | null> }[] = [];
  const runFrames = async (batch: (typeof batches)[number]): Promise<void> => {
    const scores = await batch.scores;
    let k = 0;
    for (const p of batch.prepared) {
      // In frame order, as the live path does: the evidence runs over consecutive tracked frames.
      if (!p) evidence.reset();
      const ready = hold.push(p, p ? useMeasured(evidence, p, scores!, k++) : null);
      if (ready) await emit(ready);
    }
  };
  for (let start = 0, b = 0; start < n; start += B, b = (b + 1) % ahead) {
    const end = Math.min(n, start + B);
    const { windows, masks: windowMasks, shown, frames: windowFrames } = buffers[b]!;
    const prepared: (PreparedFrame | null)[] = [];
    let count = 0;
    for (let f = start; f < end; f++) {
      const p = recording.present[f]
        ? prepareInput(
            {
              positions: recording.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE),
              confidence: recording.confidence.subarray(f * JOINT_COUNT, (f + 1) * JOINT_COUNT),
            },
            f,
            step.settings,
          )
        : null;
      prepared.push(p);
      if (p) {
        inputs.push(p.features);
        inputs.window(W, windows.subarray(count * W * FEATURE_SIZE, (count + 1) * W * FEATURE_SIZE));
        masks.take(p);
        masks.push();
        const rows = [count * W * JOINT_COUNT, (count + 1) * W * JOINT_COUNT] as const;
        shown.sides[count] = masks.window(W, windowMasks.subarray(...rows), shown.masks.subarray(...rows));
        windowFrames[count++] = f;
      } else {
        inputs.clear();
        masks.clear();
      }
    }
    const scores = count
      ? scoreWindows(models, windows, windowMasks, count, (k) => windowFrames[k]!, shown)
      : Promise.resolve(null);
    // Awaited in order below; until then a failure must not count as unhandled.
    scores.catch(() => undefined);
    batches.push({ prepared, scores });
    // A buffer is reused `ahead` batches later, once its batch's frames have run.
    if (batches.length >= ahead) await runFrames(batches.shift()!);
  }
  while (batches.length) await runFrames(batches.shift()!);
  for (const f of hold.flush()) await emit(f);
  return { frames, summary: counter.summary };
}

/** Root of the first frame with a body (the origin when there is none). */
export function firstTrackedRoot(rec: {
  frameCount: number;
  positions: Float32Array;
  present: Uint8Array;
}): RootTransform {
  for (let f = 0; f < rec.frameCount; f++) {
    if (!rec.present[f]) continue;
    const p = rec.positions.subarray(f * FEATURE_SIZE, (f + 1) * FEATURE_SIZE);
    return { position: [p[0]!, p[1]!, p[2]!], heading: headingOf(bodyFrame(p)) };
  }
  return { position: [0, 0, 0], heading: 0 };
}
