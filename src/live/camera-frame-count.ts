import { CounterRate } from './stats.js';

/**
 * The camera's frame rate and the frames dropped, for the stats. Exact where the browser counts the
 * camera's frames itself (MediaStreamTrack.stats.totalFrames: every frame the camera produced; dropped
 * = produced - estimated): that count starts again with each new track (a replug, a new device), so
 * the counts of the tracks before are carried over. Else the worker's estimate: frames it read plus
 * those it (or the page's pump) dropped, seen from gaps in the timestamps. Pure: times come from the
 * caller.
 */
export class CameraFrameCount {
  /** Frames dropped in this live session. */
  dropped = 0;
  private readonly rate = new CounterRate();
  /** Camera frames the worker estimated poses on (all tracks), and that count when this track opened. */
  private processed = 0;
  private processedAtTrack = 0;
  private workerDropped = 0;
  /** Dropped, and produced by the tracks before this one. */
  private droppedBefore = 0;
  private framesBefore = 0;
  /** This track's own count when last read. */
  private lastTotal = 0;

  /** A new live session: nothing dropped yet. */
  restart(): void {
    this.dropped = 0;
  }

  /** The camera opened a new track: its own count starts again from 0. */
  newTrack(): void {
    this.droppedBefore = this.dropped;
    this.processedAtTrack = this.processed;
    this.framesBefore += this.lastTotal;
    this.lastTotal = 0;
  }

  /** The worker's counts: camera frames estimated (all tracks), and frames it or the pump dropped. */
  fromWorker(processed: number, dropped: number): void {
    this.processed = processed;
    this.workerDropped = dropped;
  }

  /** Reads the counts at `now`; `total`: the track's own frame count where the browser reports one. */
  sample(now: number, total: number | undefined): void {
    if (typeof total === 'number' && Number.isFinite(total)) {
      this.lastTotal = total;
      this.rate.push(now, this.framesBefore + total);
      this.dropped = this.droppedBefore + Math.max(0, total - (this.processed - this.processedAtTrack));
    } else {
      this.rate.push(now, this.processed + this.workerDropped);
      this.dropped = this.workerDropped;
    }
  }

  /** Camera frames per second at `now` (0 without two samples in the last two seconds). */
  fps(now: number): number {
    return this.rate.rate(now);
  }
}
