import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Recording } from '../core/recording/recording.js';
import { readKinectReaderCsvText } from '../io/kinectreader-csv.js';

/**
 * The real Kinect v2 recordings (public/samples/labanotation, MIT), all appropriate conversational
 * gestures. Split by recording, never by frame, so the false-positive figure comes from gestures the
 * models never saw: train and calibration each get their own, the rest is the real test set.
 */
export type Split = 'train' | 'validation' | 'test';

export const LABANOTATION_DIR = new URL('../../public/samples/labanotation/', import.meta.url).pathname;

export const LABANOTATION_SPLIT: Readonly<Record<string, Split>> = {
  'KinectReader_sample_joints.csv': 'train',
  // The calibration's margin for people it has not seen is measured by leaving one real recording out at
  // a time, so each one here is a fold: with two, one odd gesture set it (MODEL_CARD.md, "Design choices").
  'Ges01_wavehand.csv': 'validation',
  'Ges05_demopoint.csv': 'validation',
  'Ges03_drawlines.csv': 'validation',
  'Ges02_balancinghands.csv': 'test',
  'Ges04_comehere.csv': 'test',
  'Ges06_chickenwing.csv': 'test',
};

export function readLabanotation(file: string, dir = LABANOTATION_DIR): Recording {
  return readKinectReaderCsvText(readFileSync(join(dir, file), 'utf8'), file);
}
