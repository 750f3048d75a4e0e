import { FEATURE_SIZE, JOINT_COUNT } from '../core/index.js';
import type { Models } from '../models/index.js';
import { FrameStep, StageTimer } from './frame-step.js';
import { PoseHistory } from './history.js';
import { prepareInput } from './input-check.js';
import { checkLiveBlend } from './live-blend.js';
import type { PreparedFrame } from './input-check.js';
import type { FrameOutput, Pipeline, PipelineInput, PipelineOptions, StepResult } from './pipeline-types.js';
import { evidenceFor, scoreHoldFor, scoreWindows, useMeasured, type WindowScores } from './reliability-windows.js';
import type { PipelineSettings } from './settings.js';
import { WindowMasks } from './window-masks.js';

/** Creates a live pipeline: one frame in, one FrameOutput out, in order. */
export function createPipeline(models: Models, settings: PipelineSettings, options: PipelineOptions = {}): Pipeline {
  const step = new FrameStep(models, settings, options.fps ?? 30);
  const timer = options.clock ? new StageTimer(options.clock) : null;
  step.timer = timer;
  if (options.initialRoot) step.rootBlend.initial = options.initialRoot;
  step.liveBlend = checkLiveBlend(options.liveBlend);
  const W = models.reliability.window;
  const inputs = new PoseHistory(W);
  const masks = new WindowMasks(W, models);
  let window = new Float32Array(2 * W * FEATURE_SIZE);
  let windowMask = new Uint8Array(2 * W * JOINT_COUNT);
  let shown = { masks: new Uint8Array(2 * W * JOINT_COUNT), sides: new Uint8Array(2) };
  // stepMany's checkpoint: the histories as they were before its frames, should their batch fail.
  const inputsBefore = new PoseHistory(W);
  const masksBefore = new WindowMasks(W, models);
  const hold = scoreHoldFor(models, options.lookahead);
  const evidence = evidenceFor(models);
  let queue: Promise<unknown> = Promise.resolve();
  /** Frames taken in since the reset: this frame's index (step.frame lags it by the lookahead). */
  let taken = 0;
  /**
   * A frame with its scores in (or nobody tracked): the evidence mask, the frame count and the score hold
   * move on, step() and stepMany() alike; gives the frame the hold releases, if any.
   */
  const admit = (p: PreparedFrame | null, scores: WindowScores | null, k: number) => {
    if (!p) evidence.reset();
    taken++;
    return hold.push(p, p ? useMeasured(evidence, p, scores!, k) : null);
  };
  const run = async (input: PipelineInput): Promise<FrameOutput | null> => {
    // A malformed frame, or one whose scores are not finite numbers, throws here, before any state
    // changes (the window is scored before the frame joins the history), so the pipeline carries on
    // after it as if it had not come.
    const frame = taken;
    const clock = options.clock;
    const t0 = clock ? clock() : 0;
    const p = prepareInput(input, frame, step.settings);
    const t1 = clock ? clock() : 0;
    let proposed: WindowScores | null = null;
    if (p) {
      inputs.windowWith(W, p.features, window.subarray(0, W * FEATURE_SIZE));
      masks.take(p);
      shown.sides[0] = masks.windowWith(W, windowMask.subarray(0, W * JOINT_COUNT), shown.masks);
      proposed = await scoreWindows(models, window, windowMask, 1, () => frame, shown);
      inputs.push(p.features);
      masks.push();
    } else {
      inputs.clear();
      masks.clear();
    }
    const ready = admit(p, proposed, 0);
    if (clock && timer) {
      const t2 = clock();
      const out = ready ? await step.stepHeld(ready) : null;
      timer.record('features', t1 - t0);
      timer.record('reliability', t2 - t1);
      return out;
    }
    return ready ? step.stepHeld(ready) : null;
  };
  /** Room for `n` windows (and two at least: a lone window runs as a pair). */
  const roomFor = (n: number): void => {
    if (window.length >= n * W * FEATURE_SIZE) return;
    window = new Float32Array(n * W * FEATURE_SIZE);
    windowMask = new Uint8Array(n * W * JOINT_COUNT);
    shown = { masks: new Uint8Array(n * W * JOINT_COUNT), sides: new Uint8Array(n) };
  };
  const runMany = async (batch: readonly PipelineInput[]): Promise<StepResult[]> => {
    const one = async (input: PipelineInput): Promise<StepResult> => {
      const before = taken;
      try {
        return { output: await run(input) };
      } catch (error) {
        return { error, taken: taken > before };
      }
    };
    const oneByOne = async (): Promise<StepResult[]> => {
      const out: StepResult[] = [];
      for (const input of batch) out.push(await one(input));
      return out;
    };
    if (batch.length < 2) return oneByOne();
    const clock = options.clock;
    const t0 = clock ? clock() : 0;
    inputsBefore.copyFrom(inputs);
    masksBefore.copyFrom(masks);
    // Input checks in order, each frame's window built as run() builds it; nothing but the histories
    // changes until the batch is scored.
    const results: (StepResult | null)[] = [];
    const accepted: (PreparedFrame | null)[] = [];
    const windowFrames: number[] = [];
    roomFor(Math.max(2, batch.length));
    for (const input of batch) {
      const frame = taken + accepted.length;
      let p: PreparedFrame | null;
      try {
        p = prepareInput(input, frame, step.settings);
      } catch (error) {
        results.push({ error, taken: false });
        continue;
      }
      results.push(null);
      accepted.push(p);
      if (p) {
        const k = windowFrames.length;
        inputs.push(p.features);
        inputs.window(W, window.subarray(k * W * FEATURE_SIZE, (k + 1) * W * FEATURE_SIZE));
        masks.take(p);
        masks.push();
        const rows = [k * W * JOINT_COUNT, (k + 1) * W * JOINT_COUNT] as const;
        shown.sides[k] = masks.window(W, windowMask.subarray(...rows), shown.masks.subarray(...rows));
        windowFrames.push(frame);
      } else {
        inputs.clear();
        masks.clear();
      }
    }
    const t1 = clock ? clock() : 0;
    let scores: WindowScores | null;
    try {
      scores = windowFrames.length
        ? await scoreWindows(models, window, windowMask, windowFrames.length, (k) => windowFrames[k]!, shown)
        : null;
    } catch {
      // A window the model cannot score (not finite): back to the checkpoint, and frame by frame, so
      // that frame alone is refused, as step() refuses it.
      inputs.copyFrom(inputsBefore);
      masks.copyFrom(masksBefore);
      return oneByOne();
    }
    const t2 = clock ? clock() : 0;
    let k = 0;
    let a = 0;
    for (let r = 0; r < results.length; r++) {
      if (results[r]) continue;
      const p = accepted[a++]!;
      const ready = admit(p, scores, p ? k++ : 0);
      try {
        if (timer) {
          // The batch's shared work, shared out: each frame's stage times as if it had run alone.
          timer.record('features', (t1 - t0) / batch.length);
          timer.record('reliability', (t2 - t1) / batch.length);
        }
        results[r] = { output: ready ? await step.stepHeld(ready) : null };
      } catch (error) {
        results[r] = { error, taken: true };
      }
    }
    return results as StepResult[];
  };
  const flush = async (): Promise<FrameOutput[]> => {
    const out: FrameOutput[] = [];
    for (const f of hold.flush()) out.push(await step.stepHeld(f));
    inputs.clear();
    masks.clear();
    hold.reset();
    evidence.reset();
    return out;
  };
  // Calls are chained so overlapping step() and flush() calls still see frames in order.
  const chain = <R>(f: () => Promise<R>): Promise<R> => {
    const r = queue.then(f);
    queue = r.catch(() => undefined);
    return r;
  };
  return {
    step: (input) => chain(() => run(input)),
    stepMany: (batch) => chain(() => runMany(batch)),
    flush: () => chain(flush),
    delay: hold.ahead,
    get taken() {
      return taken;
    },
    reset() {
      taken = 0;
      inputs.clear();
      masks.clear();
      hold.reset();
      evidence.reset();
      step.reset();
    },
    setSettings(s) {
      step.setSettings(s);
    },
    get settings() {
      return step.settings;
    },
    get stageMs() {
      return timer ? timer.ms : null;
    },
  };
}
