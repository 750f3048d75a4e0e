import { CANONICAL_FPS, FEATURE_SIZE, JOINT_COUNT, type Recording } from '../core/index.js';
import { type AzureWriteOptions, GrowableFloat32, writeAzureJson } from '../io/index.js';
import type { LiveChunk } from './live-chunk.js';

/**
 * A recorded live take: the input skeleton at 30 fps (exactly what the pipeline saw, never video),
 * written as Azure Kinect offline_processor JSON so the app, the CLI and every reader open it to replay,
 * label or share. Bounded: recording stops by itself at `maxFrames` (default 10 minutes: 7 MB of
 * skeleton in memory, ~60 MB of compact JSON), so a forgotten Record button cannot eat a kiosk's memory.
 */
export const TAKE_MAX_FRAMES = 10 * 60 * CANONICAL_FPS;

export class TakeRecorder {
  private positions = new GrowableFloat32(FEATURE_SIZE * 300);
  private confidence = new GrowableFloat32(JOINT_COUNT * 300);
  private present: number[] = [];
  /** Frames recorded. */
  frames = 0;
  /** True once the take hit maxFrames and stopped taking frames. */
  full = false;

  constructor(
    readonly maxFrames = TAKE_MAX_FRAMES,
    readonly sourceFps = CANONICAL_FPS,
  ) {}

  /** Appends a chunk's input frames; returns false once the take is full. */
  add(c: LiveChunk): boolean {
    for (let k = 0; k < c.count; k++) {
      if (this.frames >= this.maxFrames) {
        this.full = true;
        return false;
      }
      // reserve() first: it may replace `data`.
      const p = this.positions.reserve(FEATURE_SIZE);
      this.positions.data.set(c.inputPositions.subarray(k * FEATURE_SIZE, (k + 1) * FEATURE_SIZE), p);
      const q = this.confidence.reserve(JOINT_COUNT);
      this.confidence.data.set(c.inputConfidence.subarray(k * JOINT_COUNT, (k + 1) * JOINT_COUNT), q);
      this.present.push(c.inputPresent[k]!);
      this.frames++;
    }
    return true;
  }

  /** The take as a canonical Recording (copies). */
  recording(name = 'live take'): Recording {
    const n = this.frames;
    const timestamps = new Float64Array(n);
    for (let i = 0; i < n; i++) timestamps[i] = i / CANONICAL_FPS;
    const present = Uint8Array.from(this.present);
    const any = present.some((p) => p === 1);
    return {
      fps: CANONICAL_FPS,
      frameCount: n,
      positions: this.positions.view().slice(),
      confidence: this.confidence.view().slice(),
      present,
      timestamps,
      info: {
        format: 'live-take',
        source: name,
        bodiesSeen: any ? ['1'] : [],
        bodyChosen: any ? '1' : null,
        sourceFps: this.sourceFps,
        resampled: this.sourceFps !== CANONICAL_FPS,
        warnings: [],
      },
    };
  }

  /** Azure Kinect JSON text chunks of the take (for a Blob or a file). */
  azureJson(name?: string, options: AzureWriteOptions = {}): Iterable<string> {
    return writeAzureJson(this.recording(name), options);
  }
}
