import { JOINT_COUNT } from '../core/skeleton/joints.js';
import type { Recording } from '../core/recording/recording.js';
import { emptyRecording } from '../core/recording/recording.js';

/**
 * Microsoft KinectReader CSV (Kinect v2): one line per frame, no header, `timestamp` in 100 ns ticks then
 * 25 x (X, Y, Z, TrackingState) in Kinect v2 camera space. Camera -> world is a half turn about Y:
 * (x, y, z) -> (-x, y, -z), so a performer facing the sensor faces +Z with their left at +X.
 * (Minimal first version; the readers module grows errors, resampling and detection around it.)
 */
export function readKinectReaderCsvText(text: string, source = 'input.csv'): Recording {
  const lines = text.split(/\r?\n/).filter((l) => l.trim().length > 0);
  const rec = emptyRecording(lines.length, {
    format: 'kinectreader-csv', source, bodiesSeen: ['0'], bodyChosen: '0', sourceFps: 30, resampled: false, warnings: [],
  });
  let t0 = 0;
  lines.forEach((line, f) => {
    const v = line.split(',');
    const ticks = Number(v[0]);
    if (f === 0) t0 = ticks;
    rec.timestamps[f] = (ticks - t0) / 1e7;
    for (let j = 0; j < JOINT_COUNT; j++) {
      const o = 1 + j * 4;
      rec.positions[(f * JOINT_COUNT + j) * 3] = -Number(v[o]);
      rec.positions[(f * JOINT_COUNT + j) * 3 + 1] = Number(v[o + 1]);
      rec.positions[(f * JOINT_COUNT + j) * 3 + 2] = -Number(v[o + 2]);
      rec.confidence[f * JOINT_COUNT + j] = Number(v[o + 3]) / 2;
    }
    rec.present[f] = 1;
  });
  return rec;
}
