import { FEATURE_SIZE, PART_COUNT } from '../../core/index.js';
import { addressingGesture, carriesGesture, makesGesture } from '../../pipeline/index.js';
import type { InputTrack, OutputTrack } from './tracks.js';

/*
 * Added gestures: a replaced part playing a gesture that addresses someone while the operator is not
 * making it. What counts as an addressing segment, carrying it and making it is defined once, in
 * src/pipeline/addressing.ts, which the selector uses to avoid them.
 */
export {
  ADDRESSING_GESTURES,
  GESTURE_FROM_REST,
  SAME_GESTURE,
  addressingGesture,
  partDistance,
  restPose,
} from '../../pipeline/index.js';

/** Per output frame, 1 where a replaced part plays an addressing gesture the operator is not making. */
export function addedGestureFrames(
  input: InputTrack,
  out: OutputTrack,
  segments: readonly { index: number; name: string; frames: Float32Array }[],
  rest: Float32Array,
): Uint8Array {
  const added = new Uint8Array(out.frames);
  const byIndex = new Map(segments.map((s) => [s.index, s]));
  for (let t = 0; t < out.frames; t++) {
    const k = out.segment[t]!;
    if (k < 0 || out.idle[t] || !out.present[t] || !input.present[t]) continue;
    const seg = byIndex.get(k);
    if (!seg || !addressingGesture(seg.name)) continue;
    const so = out.tau[t]! * FEATURE_SIZE;
    let carriedByReplaced = false;
    let operatorMakesIt = false;
    for (let q = 0; q < PART_COUNT; q++) {
      if (!carriesGesture(seg.frames, so, rest, q)) continue;
      if (out.replaced[t * PART_COUNT + q]) carriedByReplaced = true;
      else if (makesGesture(input.features, t * FEATURE_SIZE, seg.frames, so, q)) operatorMakesIt = true;
    }
    if (carriedByReplaced && !operatorMakesIt) added[t] = 1;
  }
  return added;
}
