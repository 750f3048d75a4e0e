// The public surface of src/live: what the rest of the tree imports from it.
export { CameraFrameCount } from './camera-frame-count.js';
export { DirtyRange } from './dirty-range.js';
export { HOPS, STAMP, STAMP_COUNT } from './frame-stamps.js';
export type { Hop, HopTimes } from './frame-stamps.js';
export { frameToRgba, isConvertible } from './frame-to-rgba.js';
export { LatencyMeter } from './latency-meter.js';
export { LiveChunkBuilder } from './live-chunk.js';
export type { LiveChunk } from './live-chunk.js';
export { LiveFeed } from './live-feed.js';
export { LiveWindow } from './live-window.js';
export { PlayoutDelay } from './playout-delay.js';
export { PlayoutFollower } from './playout.js';
export type { LiveTick } from './resampler.js';
export { RateMeter, RecentSamples } from './stats.js';
export { TakeRecorder } from './take.js';
export { NO_ESTIMATE, TickDelay } from './tick-delay.js';
export type { EstimateTimes } from './tick-delay.js';
