import type { Recording } from '../../core/index.js';
import { writeKinectReaderCsv } from '../kinectreader-csv.js';
import { readBack } from './common.js';

/**
 * The recording as Kinect v2 gives it: our skeleton is Kinect v2's (same 25 joints, same places), so the
 * view is the KinectReader CSV the tool would have written (tracked frames only, 6 significant digits,
 * TrackingState from confidence) read back through readRecording: the real reader path, its resampling
 * of dropped frames and the joint definition included.
 */
export function asKinect2(rec: Recording): Promise<Recording> {
  return readBack(rec, 'kinect2', writeKinectReaderCsv(rec));
}
