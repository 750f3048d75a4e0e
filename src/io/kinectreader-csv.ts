import { JOINT_COUNT, JOINT_NAMES, type Recording } from '../core/index.js';
import { BodyTracks } from './body-tracks.js';
import { buildRecording, sourceFrames } from './build-recording.js';
import type { TextSink } from './text-input.js';
import { LineSplitter } from './text-input.js';
import { plural, WarningLog } from './warnings.js';

/**
 * Microsoft KinectReader CSV (Kinect v2), as in the Labanotation Suite's recordings: one line per
 * tracked frame, no header, `Timestamp` in 100 ns ticks then 25 x (X, Y, Z, TrackingState) in Kinect v2
 * camera space (metres, X to the sensor's left, Y up, Z away) and JointType order, with a trailing
 * comma; LF or CRLF.
 * - Camera -> world is a half turn about Y, (x, y, z) -> (-x, y, -z): a performer facing the sensor faces
 *   +Z with their left at +X.
 * - TrackingState 0 NotTracked, 1 Inferred, 2 Tracked -> confidence 0, 0.5, 1. A frame with every joint
 *   NotTracked is "no body".
 * - Kinect v2 frames come 33 or 34 ms apart and some are dropped, so the timeline is resampled to 30 fps.
 * A bad line (wrong field count, a field that is not a number, NaN, a tracking state outside 0..2) is a
 * warning naming line and field, and that frame becomes no body.
 */
export const CSV_FIELDS = 1 + JOINT_COUNT * 4;
const AXES = ['X', 'Y', 'Z'] as const;

export class KinectReaderCsvReader implements TextSink<Recording> {
  private readonly tracks = new BodyTracks(JOINT_COUNT);
  private readonly log: WarningLog;
  private readonly lines = new LineSplitter((l, n) => this.line(l, n));
  private readonly pos = new Float64Array(JOINT_COUNT * 3);
  private readonly conf = new Float64Array(JOINT_COUNT);
  private untracked = 0;

  constructor(file: string) {
    this.log = new WarningLog(file);
  }

  write(text: string): void {
    this.lines.write(text);
  }

  end(): Recording {
    this.lines.end();
    const n = this.tracks.frameCount;
    if (this.untracked) this.log.note(`${plural(this.untracked, 'frame')} with every joint NotTracked: no body`);
    const src = sourceFrames(n);
    src.times.set(this.tracks.times.view());
    const t = this.tracks.bodies.get('0');
    if (t) {
      for (let k = 0; k < t.frames.length; k++) {
        const f = t.frames.data[k]!;
        src.present[f] = 1;
        src.positions.set(
          t.positions.data.subarray(k * JOINT_COUNT * 3, (k + 1) * JOINT_COUNT * 3),
          f * JOINT_COUNT * 3,
        );
        src.confidence.set(t.confidence.data.subarray(k * JOINT_COUNT, (k + 1) * JOINT_COUNT), f * JOINT_COUNT);
      }
    }
    return buildRecording(
      src,
      { format: 'kinectreader-csv', bodiesSeen: t ? ['0'] : [], bodyChosen: t ? '0' : null },
      this.log,
    );
  }

  private line(raw: string, lineNo: number): void {
    if (raw.trim() === '') return;
    const frame = this.tracks.frameCount;
    const f = raw.split(',');
    if (f.length === CSV_FIELDS + 1 && f[CSV_FIELDS]!.trim() === '') f.pop();
    const ts = f[0]!.trim();
    const timeOk = /^-?\d+$/.test(ts);
    this.tracks.addFrame(timeOk ? Number(ts) / 1e7 : NaN);
    const bad = (field: string, message: string): void => this.log.badFrame({ line: lineNo, frame, field, message });
    if (!timeOk)
      return bad('Timestamp', `timestamp must be an integer (100 ns ticks), got ${JSON.stringify(ts.slice(0, 20))}`);
    if (f.length !== CSV_FIELDS) {
      const expected = `${CSV_FIELDS} (timestamp + 25 joints x X,Y,Z,TrackingState)`;
      return bad('', `wrong joint count: ${f.length} fields, expected ${expected}`);
    }
    let tracked = 0;
    for (let j = 0; j < JOINT_COUNT; j++) {
      for (let k = 0; k < 3; k++) {
        const s = f[1 + j * 4 + k]!;
        const v = Number(s);
        if (s.trim() === '' || !Number.isFinite(v)) {
          return bad(`${JOINT_NAMES[j]}.${AXES[k]}`, `not a finite number: ${JSON.stringify(s.slice(0, 20))}`);
        }
        this.pos[j * 3 + k] = k === 1 ? v : -v;
      }
      const s = f[4 + j * 4]!.trim();
      if (s !== '0' && s !== '1' && s !== '2') {
        const got = JSON.stringify(s.slice(0, 20));
        return bad(`${JOINT_NAMES[j]}.TrackingState`, `tracking state must be 0, 1 or 2, got ${got}`);
      }
      const state = Number(s);
      if (state > 0) tracked++;
      this.conf[j] = state / 2;
    }
    if (tracked === 0) {
      this.untracked++;
      return;
    }
    this.tracks.addBody('0', this.pos, this.conf);
  }
}

/** Reads a whole KinectReader CSV text (the streaming reader fed at once). */
export function readKinectReaderCsvText(text: string, source = 'input.csv'): Recording {
  const r = new KinectReaderCsvReader(source);
  r.write(text);
  return r.end();
}

/**
 * A Recording as KinectReader CSV, one chunk per line. Like the tool, only frames with a body are written
 * (the timestamps keep the gaps); confidence -> TrackingState 2 (>= 0.75), 1 (>= 0.25), 0; numbers in
 * printf %g style with 6 significant digits (10 um at 3 m); ticks count from 0 at the first frame.
 */
export function* writeKinectReaderCsv(rec: Recording): Generator<string> {
  const g = (v: number): string => String(Number(v.toPrecision(6)) || 0);
  for (let i = 0; i < rec.frameCount; i++) {
    if (!rec.present[i]) continue;
    let line = String(Math.round(rec.timestamps[i]! * 1e7)) + ',';
    for (let j = 0; j < JOINT_COUNT; j++) {
      const o = (i * JOINT_COUNT + j) * 3;
      const c = rec.confidence[i * JOINT_COUNT + j]!;
      const state = c >= 0.75 ? 2 : c >= 0.25 ? 1 : 0;
      line += `${g(-rec.positions[o]!)},${g(rec.positions[o + 1]!)},${g(-rec.positions[o + 2]!)},${state},`;
    }
    yield line + '\n';
  }
}
