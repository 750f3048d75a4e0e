import { LiveResampler } from './resampler.js';
import type { LiveTick, ResamplerOptions } from './resampler.js';
import { PresenceHold } from './presence.js';
import type { PresenceRule } from './presence.js';

/**
 * What the live worker hands the pipeline, from pose estimates and idle ticks: the resampler (camera
 * rate -> 30 fps) behind the presence rule (presence.ts). Pure and deterministic (times from the caller,
 * ms on the page clock), so the worker's timing is tested in Node (tests/unit/live/live-feed.test.ts).
 *
 * - An estimate that finds a body goes to the resampler.
 * - One that finds nobody while the person still counts as present is held: the resampler only notes
 *   the miss (`miss`), so no "nobody" frame reaches the pipeline and the avatar moves on from the last
 *   body seen to the next one, bridged, its joints placed. Only when the person has left (the rule) does
 *   an empty frame go in: idle motion.
 * - Idle ticks keep the pipeline running when no camera frame comes at all (no camera, camera lost, pose
 *   still loading). They start only after a clear pause in camera frames, counted from the last frame
 *   read or estimate finished, whichever is later: a slow estimate is never a pause.
 */
export interface FeedPose {
  positions: ArrayLike<number>;
  confidence: ArrayLike<number>;
}

export interface FeedOptions {
  presence?: Partial<PresenceRule>;
  resampler?: ResamplerOptions;
  /** Idle ticks only after this long without a camera frame, ms. Default 1500. */
  idleAfterMs?: number;
}

export class LiveFeed {
  readonly resampler: LiveResampler;
  private readonly presence: PresenceHold;
  private readonly idleAfterMs: number;
  private lastCameraAt = Number.NEGATIVE_INFINITY;

  constructor(opts: FeedOptions = {}) {
    this.resampler = new LiveResampler(opts.resampler);
    this.presence = new PresenceHold(opts.presence);
    this.idleAfterMs = opts.idleAfterMs ?? 1500;
  }

  get fps(): number {
    return this.resampler.fps;
  }

  /** The person counts as present (held through missed and slow estimates). */
  get person(): boolean {
    return this.presence.person;
  }

  /** A camera frame is being read at `nowMs`. */
  cameraFrame(nowMs: number): void {
    this.lastCameraAt = Math.max(this.lastCameraAt, nowMs);
  }

  /**
   * The estimate of the frame captured at `timeMs` finished at `nowMs`: the body found, or null. Returns
   * the 30 fps ticks it releases (none while a missing body is held).
   */
  estimate(timeMs: number, pose: FeedPose | null, nowMs: number): LiveTick[] {
    this.cameraFrame(nowMs);
    if (this.presence.estimate(timeMs / 1000, pose !== null) === 'hold') {
      this.resampler.miss(timeMs / 1000);
      return [];
    }
    return this.resampler.push(timeMs / 1000, pose?.positions ?? null, pose?.confidence ?? null);
  }

  /**
   * An idle tick at `nowMs` (no job running). Null when there is nothing to run: camera frames came
   * recently, or the person is still held; else the ticks of an empty frame (nobody: idle motion).
   */
  idle(nowMs: number): LiveTick[] | null {
    if (nowMs - this.lastCameraAt < this.idleAfterMs) return null;
    if (this.presence.silence(nowMs / 1000) === 'hold') return null;
    return this.resampler.push(nowMs / 1000, null, null);
  }

  /** A new camera session: the resampler's clock and the person are forgotten. */
  reset(): void {
    this.resampler.reset();
    this.presence.reset();
  }
}
