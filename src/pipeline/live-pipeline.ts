import { FEATURE_SIZE, JOINT_COUNT } from '../core/index.js';
import type { Models } from '../models/index.js';
import { FrameStep, StageTimer } from './frame-step.js';
import { PoseHistory } from './history.js';
import { measuredFlags, prepareInput } from './input-check.js';
import { checkLiveBlend } from './live-blend.js';
import type { FrameOutput, Pipeline, PipelineInput, PipelineOptions } from './pipeline-types.js';
import { evidenceFor, scoreHoldFor, scoreWindows, useMeasured } from './reliability-windows.js';
import type { PipelineSettings } from './settings.js';

/** Creates a live pipeline: one frame in, one FrameOutput out, in order. */
export function createPipeline(models: Models, settings: PipelineSettings, options: PipelineOptions = {}): Pipeline {
  const step = new FrameStep(models, settings, options.fps ?? 30);
  const timer = options.clock ? new StageTimer(options.clock) : null;
  step.timer = timer;
  if (options.initialRoot) step.rootBlend.initial = options.initialRoot;
  step.liveBlend = checkLiveBlend(options.liveBlend);
  const W = models.reliability.window;
  const inputs = new PoseHistory(W);
  const masks = new PoseHistory(W, JOINT_COUNT);
  const window = new Float32Array(2 * W * FEATURE_SIZE);
  const windowMask = new Uint8Array(2 * W * JOINT_COUNT);
  const flags = new Uint8Array(JOINT_COUNT);
  const hold = scoreHoldFor(models, options.lookahead);
  const evidence = evidenceFor(models);
  let queue: Promise<unknown> = Promise.resolve();
  /** Frames taken in since the reset: this frame's index (step.frame lags it by the lookahead). */
  let taken = 0;
  const run = async (input: PipelineInput): Promise<FrameOutput | null> => {
    // A malformed frame, or one whose scores are not finite numbers, throws here, before any state
    // changes (the window is scored before the frame joins the history), so the pipeline carries on
    // after it as if it had not come.
    const frame = taken;
    const clock = options.clock;
    const t0 = clock ? clock() : 0;
    const p = prepareInput(input, frame, step.settings);
    const t1 = clock ? clock() : 0;
    let proposed: Float32Array | null = null;
    if (p) {
      inputs.windowWith(W, p.features, window.subarray(0, W * FEATURE_SIZE));
      masks.windowWith(W, measuredFlags(p, flags), windowMask.subarray(0, W * JOINT_COUNT));
      proposed = await scoreWindows(models, window, windowMask, 1, () => frame);
      inputs.push(p.features);
      masks.push(flags);
      useMeasured(evidence, p, proposed);
    } else {
      inputs.clear();
      masks.clear();
      evidence.reset();
    }
    taken++;
    const ready = hold.push(p, proposed);
    if (clock && timer) {
      const t2 = clock();
      const out = ready ? await step.step(ready.item, ready.scores) : null;
      timer.record('features', t1 - t0);
      timer.record('reliability', t2 - t1);
      return out;
    }
    return ready ? step.step(ready.item, ready.scores) : null;
  };
  const flush = async (): Promise<FrameOutput[]> => {
    const out: FrameOutput[] = [];
    for (const f of hold.flush()) out.push(await step.step(f.item, f.scores));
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
