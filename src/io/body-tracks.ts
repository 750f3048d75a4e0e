import { GrowableFloat32, GrowableFloat64, GrowableInt32 } from './growable.js';

/** One body's samples as a reader saw them: the frames it was in and its joints there (source units). */
export interface BodyTrack {
  id: string;
  frames: GrowableInt32;
  /** jointCount * 3 per sample. */
  positions: GrowableFloat32;
  /** jointCount per sample, in [0,1]. */
  confidence: GrowableFloat32;
}

/**
 * Every body of a multi-person source (Azure Kinect, NTU RGB+D), kept by id so that the performer's
 * identity holds across frames, in the source's own joints and units until one body is chosen. Costs
 * ~0.5 KB per body per frame, a small fraction of the text it came from.
 */
export class BodyTracks {
  readonly times = new GrowableFloat64();
  readonly bodies = new Map<string, BodyTrack>();

  constructor(readonly jointCount: number) {}

  get frameCount(): number {
    return this.times.length;
  }

  /** Starts a frame; time in seconds (NaN when the frame's timestamp was unusable). */
  addFrame(time: number): number {
    this.times.push(time);
    return this.times.length - 1;
  }

  /** Adds a body to the current frame; false when that id is already in this frame. */
  addBody(id: string, positions: ArrayLike<number>, confidence: ArrayLike<number>): boolean {
    const frame = this.times.length - 1;
    let t = this.bodies.get(id);
    if (!t) {
      t = {
        id,
        frames: new GrowableInt32(256),
        positions: new GrowableFloat32(256 * this.jointCount * 3),
        confidence: new GrowableFloat32(256 * this.jointCount),
      };
      this.bodies.set(id, t);
    }
    const n = t.frames.length;
    if (n > 0 && t.frames.data[n - 1] === frame) return false;
    t.frames.push(frame);
    const p = t.positions.reserve(this.jointCount * 3);
    for (let i = 0; i < this.jointCount * 3; i++) t.positions.data[p + i] = positions[i]!;
    const c = t.confidence.reserve(this.jointCount);
    for (let i = 0; i < this.jointCount; i++) t.confidence.data[c + i] = confidence[i]!;
    return true;
  }
}

export interface MainBodyChoice {
  track: BodyTrack;
  /** One line for the recording's warnings, when there was a choice to make. */
  note: string | null;
}

/**
 * The main performer: among the bodies tracked in at least half as many frames as the longest-tracked
 * one (which rules out brief ghosts), the one whose joints vary most over its frames. The second rule
 * is NTU RGB+D's own advice against noise skeletons (coats, chairs, reflections stay still); the first
 * keeps a ghost that jitters wildly for a few frames from winning on variance alone.
 */
export function chooseMainBody(tracks: BodyTracks): MainBodyChoice | null {
  const all = [...tracks.bodies.values()].filter((t) => t.frames.length > 0);
  if (!all.length) return null;
  if (all.length === 1) return { track: all[0]!, note: null };
  const longest = Math.max(...all.map((t) => t.frames.length));
  const candidates = all.filter((t) => t.frames.length * 2 >= longest);
  let best = candidates[0]!;
  let bestMotion = -1;
  for (const t of candidates) {
    const m = motionOf(t, tracks.jointCount);
    if (m > bestMotion) {
      bestMotion = m;
      best = t;
    }
  }
  const seen = all.map((t) => `${t.id} (${t.frames.length} frames)`).join(', ');
  return {
    track: best,
    note:
      `${all.length} bodies seen: ${seen}; kept body ${best.id} ` +
      '(the most moving of those tracked at least half as long as the longest); the others are ignored',
  };
}

/** Sum over joints and axes of the position variance: how much the body moves and changes shape. */
function motionOf(t: BodyTrack, jointCount: number): number {
  const n = t.frames.length;
  const stride = jointCount * 3;
  const p = t.positions.data;
  let total = 0;
  for (let k = 0; k < stride; k++) {
    let mean = 0;
    for (let i = 0; i < n; i++) mean += p[i * stride + k]!;
    mean /= n;
    let v = 0;
    for (let i = 0; i < n; i++) {
      const d = p[i * stride + k]! - mean;
      v += d * d;
    }
    total += v / n;
  }
  return total;
}
