/**
 * The moments a live frame passes on its way from the camera to the screen, page ms (a worker's times
 * converted by its timeOrigin), carried with the frame: one row of STAMP_COUNT per 30 fps frame in a
 * LiveChunk and in the LiveWindow. With the frame's camera time (sourceTime), its tick time and the
 * moments it was first shown and drawn, they split the camera-to-avatar latency into hops that add up
 * to it (hopsOf). Measured, never estimated: a hop with no stamp is NaN.
 */
export const STAMP = {
  /** The camera frame was handed to pose estimation (read, converted, its turn in the queue). */
  estimateStart: 0,
  /** Its pose estimate was out. */
  estimateEnd: 1,
  /** The pipeline began the steps that gave this frame out (later than estimateEnd by the lookahead). */
  stepStart: 2,
  /** The page received the chunk holding it. */
  received: 3,
} as const;
export const STAMP_COUNT = 4;

/** Camera frame -> avatar, in order. Their sum is the frame's latency (see hopsOf). */
export const HOPS = ['capture', 'estimate', 'resample', 'lookahead', 'pipeline', 'playout', 'draw'] as const;
export type Hop = (typeof HOPS)[number];
export type HopTimes = Record<Hop, number>;

/** A row of stamps, all unknown. */
export function noStamps(): Float64Array {
  return new Float64Array(STAMP_COUNT).fill(Number.NaN);
}

/**
 * The hops of one frame shown at `shownAt` as the moment `moment` (its tick time plus the playhead's
 * part of a frame), ms; `draw` is left NaN (it is known only at the next stage draw). The others
 * telescope: their sum is shownAt - moment, the latency LatencyMeter measures.
 * - capture: camera frame -> handed to pose estimation
 * - estimate: the pose landmarker
 * - resample: the tick is older than the camera frame that released it (ticks between two estimates
 *   wait for the second), plus the playhead's part of a frame
 * - lookahead: held by the pipeline until the frames it looks ahead to came in (by design)
 * - pipeline: the pipeline's steps, posting and the page receiving them
 * - playout: waiting on the page for the playout delay
 */
export function hopsOf(
  camera: number,
  moment: number,
  stamps: ArrayLike<number>,
  row: number,
  shownAt: number,
): HopTimes {
  const s = row * STAMP_COUNT;
  const start = stamps[s + STAMP.estimateStart]!;
  const end = stamps[s + STAMP.estimateEnd]!;
  const step = stamps[s + STAMP.stepStart]!;
  const received = stamps[s + STAMP.received]!;
  return {
    capture: start - camera,
    estimate: end - start,
    resample: camera - moment,
    lookahead: step - end,
    pipeline: received - step,
    playout: shownAt - received,
    draw: Number.NaN,
  };
}
