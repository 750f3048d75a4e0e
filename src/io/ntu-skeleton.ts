import { CANONICAL_FPS, DecorumError, JOINT_COUNT, JOINT_NAMES, type Recording } from '../core/index.js';
import { BodyTracks, chooseMainBody } from './body-tracks.js';
import { buildRecording, sourceFrames } from './build-recording.js';
import type { TextSink } from './text-input.js';
import { LineSplitter } from './text-input.js';
import { plural, WarningLog } from './warnings.js';

/**
 * NTU RGB+D `.skeleton` text (Kinect v2, 30 fps), read line by line, LF or CRLF:
 *
 *   <frameCount>
 *   per frame:  <bodyCount>                       (0: nobody in that frame)
 *     per body: <bodyID> <clipedEdges> <handLeftConfidence> <handLeftState> <handRightConfidence>
 *               <handRightState> <isResticted> <leanX> <leanY> <trackingState>
 *               <jointCount>                      (25)
 *               jointCount lines: x y z depthX depthY colorX colorY orientW orientX orientY orientZ trackingState
 *
 * bodyID is a 64-bit number beyond 2^53 and stays a string. x y z are Kinect v2 camera space, mapped to
 * world like the KinectReader CSV: (-x, y, -z). Joint trackingState 0/1/2 -> confidence 0/0.5/1.
 * Frames can hold noise skeletons: every body is kept by id and the main one chosen at the end (the one
 * whose joints vary most among those tracked long enough, the dataset's own advice).
 * A malformed joint or body line drops that body from its frame (warning); a count line that is not a
 * count, or a file that ends early, is an error.
 */
enum S {
  FrameCount,
  BodyCount,
  BodyHeader,
  JointCount,
  Joint,
  Done,
}

export class NtuSkeletonReader implements TextSink<Recording> {
  private readonly tracks = new BodyTracks(JOINT_COUNT);
  private readonly log: WarningLog;
  private readonly lines = new LineSplitter((l, n) => this.line(l, n));
  private state = S.FrameCount;
  private frameCount = 0;
  private bodiesLeft = 0;
  private jointsLeft = 0;
  private jointCount = 0;
  private bodyId = '';
  private bodyProblem: { field: string; message: string; line: number } | null = null;
  private extraLines = 0;
  private readonly pos = new Float64Array(JOINT_COUNT * 3);
  private readonly conf = new Float64Array(JOINT_COUNT);

  constructor(private readonly file: string) {
    this.log = new WarningLog(file);
  }

  write(text: string): void {
    this.lines.write(text);
  }

  end(): Recording {
    this.lines.end();
    if (this.state !== S.Done) {
      const frame = this.tracks.frameCount - (this.state === S.BodyCount ? 0 : 1);
      throw new DecorumError(
        this.state === S.FrameCount
          ? 'empty .skeleton file'
          : `truncated: the header says ${this.frameCount} frames and the file ends in frame ${frame}`,
        { file: this.file, line: this.lines.lines, frame: this.state === S.FrameCount ? undefined : frame },
      );
    }
    if (this.extraLines) this.log.note(`${plural(this.extraLines, 'line')} after the last frame ignored`);
    if (this.frameCount === 0)
      throw new DecorumError('the file holds 0 frames', { file: this.file, field: 'frameCount' });
    const choice = chooseMainBody(this.tracks);
    if (!choice) throw this.log.noBodyError();
    if (choice.note) this.log.note(choice.note);
    const src = sourceFrames(this.tracks.frameCount);
    src.times.set(this.tracks.times.view());
    const t = choice.track;
    for (let k = 0; k < t.frames.length; k++) {
      const f = t.frames.data[k]!;
      src.present[f] = 1;
      src.positions.set(t.positions.data.subarray(k * JOINT_COUNT * 3, (k + 1) * JOINT_COUNT * 3), f * JOINT_COUNT * 3);
      src.confidence.set(t.confidence.data.subarray(k * JOINT_COUNT, (k + 1) * JOINT_COUNT), f * JOINT_COUNT);
    }
    const meta = { format: 'ntu-skeleton', bodiesSeen: [...this.tracks.bodies.keys()], bodyChosen: t.id };
    return buildRecording(src, meta, this.log);
  }

  /** The frame being read: the next one while waiting for its bodyCount, none before the first. */
  private currentFrame(): number | undefined {
    if (this.state === S.FrameCount) return undefined;
    return this.tracks.frameCount - (this.state === S.BodyCount ? 0 : 1);
  }

  private count(line: string, lineNo: number, field: string): number {
    const s = line.trim();
    if (!/^\d+$/.test(s)) {
      throw new DecorumError(`${field} must be a whole number, got ${JSON.stringify(s.slice(0, 30))}`, {
        file: this.file,
        line: lineNo,
        frame: this.currentFrame(),
        field,
      });
    }
    return Number(s);
  }

  private line(raw: string, lineNo: number): void {
    if (raw.trim() === '') return;
    switch (this.state) {
      case S.FrameCount:
        this.frameCount = this.count(raw, lineNo, 'frameCount');
        this.state = this.frameCount > 0 ? S.BodyCount : S.Done;
        return;
      case S.BodyCount:
        this.bodiesLeft = this.count(raw, lineNo, 'bodyCount');
        this.tracks.addFrame(this.tracks.frameCount / CANONICAL_FPS);
        this.state = this.bodiesLeft > 0 ? S.BodyHeader : this.nextFrame();
        return;
      case S.BodyHeader: {
        const v = raw.trim().split(/\s+/);
        this.bodyId = v[0]!;
        const message = `body ${this.bodyId}: the body line has ${v.length} values, expected 10`;
        this.bodyProblem = v.length === 10 ? null : { line: lineNo, field: 'body', message };
        this.state = S.JointCount;
        return;
      }
      case S.JointCount:
        this.jointCount = this.jointsLeft = this.count(raw, lineNo, 'jointCount');
        if (this.jointCount !== JOINT_COUNT) {
          const message = `body ${this.bodyId}: wrong joint count: ${this.jointCount}, expected ${JOINT_COUNT}`;
          this.bodyProblem ??= { line: lineNo, field: 'jointCount', message };
        }
        this.state = this.jointsLeft > 0 ? S.Joint : this.endBody();
        return;
      case S.Joint:
        if (!this.bodyProblem) this.joint(raw, lineNo, this.jointCount - this.jointsLeft);
        if (--this.jointsLeft === 0) this.state = this.endBody();
        return;
      case S.Done:
        this.extraLines++;
    }
  }

  private joint(raw: string, lineNo: number, j: number): void {
    const v = raw.trim().split(/\s+/);
    const name = JOINT_NAMES[j]!;
    if (v.length !== 12) {
      const message = `body ${this.bodyId}: joint ${name} has ${v.length} values, expected 12`;
      this.bodyProblem = { line: lineNo, field: name, message };
      return;
    }
    for (let k = 0; k < 3; k++) {
      const x = Number(v[k]);
      if (!Number.isFinite(x)) {
        const message = `body ${this.bodyId}: not a finite number: ${JSON.stringify(v[k]!.slice(0, 20))}`;
        this.bodyProblem = { line: lineNo, field: `${name}.${'xyz'[k]}`, message };
        return;
      }
      this.pos[j * 3 + k] = k === 1 ? x : -x;
    }
    const st = v[11]!;
    if (st !== '0' && st !== '1' && st !== '2') {
      const message = `body ${this.bodyId}: tracking state must be 0, 1 or 2, got ${JSON.stringify(st.slice(0, 20))}`;
      this.bodyProblem = { line: lineNo, field: `${name}.trackingState`, message };
      return;
    }
    this.conf[j] = Number(st) / 2;
  }

  private endBody(): S {
    const frame = this.tracks.frameCount - 1;
    if (this.bodyProblem) this.log.badFrame({ frame, ...this.bodyProblem });
    else if (!this.tracks.addBody(this.bodyId, this.pos, this.conf)) {
      const message = `body ${this.bodyId} appears twice in the frame; the second was ignored`;
      this.log.badFrame({ frame, field: 'bodyID', message });
    }
    return --this.bodiesLeft > 0 ? S.BodyHeader : this.nextFrame();
  }

  private nextFrame(): S {
    return this.tracks.frameCount < this.frameCount ? S.BodyCount : S.Done;
  }
}

export function readNtuSkeletonText(text: string, file = 'input.skeleton'): Recording {
  const r = new NtuSkeletonReader(file);
  r.write(text);
  return r.end();
}
