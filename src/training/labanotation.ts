import type { Recording } from '../core/index.js';

/**
 * The real Kinect v2 recordings (public/samples/labanotation, MIT), all appropriate conversational
 * gestures. Split by recording, never by frame, so the false-positive figure comes from gestures the
 * models never saw: train and calibration each get their own, the rest is the real test set.
 */
export type Split = 'train' | 'validation' | 'test';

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

/** Reads one of them by file name (src/training/node/labanotation-files.ts reads them from disk). */
export type ReadRealRecording = (file: string) => Recording;
