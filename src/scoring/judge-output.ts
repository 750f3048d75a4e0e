import type { Recording } from '../core/index.js';
import { inputTrack, judgeOutput, type OutputRecorder, type OutputReport } from '../eval/index.js';
import type { Models } from '../models/index.js';
import type { PipelineSettings } from '../pipeline/index.js';

/** What the page shows of the judged output: the summary, the per-frame score and the worst moment. */
export type OutputView = Pick<OutputReport, 'summary' | 'frameScore' | 'frameMeasure' | 'worst' | 'worstSeam'>;

/**
 * Judges a scored recording's output in the worker (src/eval/output-quality, what `decorum score` puts in
 * its summary). "Still polite" runs the pipeline once more over the output, so before every model call
 * `keepGoing` yields to the worker's messages and throws when a newer job has come: a re-score never
 * waits for the judging of the old one.
 */
export async function judgeForPage(
  rec: Recording,
  shown: OutputRecorder,
  models: Models,
  settings: PipelineSettings,
  keepGoing: () => Promise<void>,
): Promise<OutputView> {
  const inner = models.reliability;
  const checked: Models = {
    ...models,
    reliability: {
      window: inner.window,
      score: async (w, b, m) => {
        await keepGoing();
        return inner.score(w, b, m);
      },
    },
  };
  const r = await judgeOutput(inputTrack(rec), shown.finish(), checked, settings);
  return {
    summary: r.summary,
    frameScore: r.frameScore,
    frameMeasure: r.frameMeasure,
    worst: r.worst,
    worstSeam: r.worstSeam,
  };
}
