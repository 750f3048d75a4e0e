import type { Recording } from '../../core/index.js';
import { asAzure } from './azure-view.js';
import type { BvhViewOptions } from './bvh-view.js';
import { asBvh } from './bvh-view.js';
import { asKinect1 } from './kinect1-view.js';
import { asKinect2 } from './kinect2-view.js';
import type { WebcamViewOptions } from './webcam-view.js';
import { asWebcam } from './webcam-view.js';

/*
 * Source views: a recording re-expressed "as another source would have produced it", each through that
 * source's own joint definition and the real reader path (issue #15, "How it is measured"). Pure: no
 * DOM, no Node APIs; deterministic. Each keeps the input's frame count and fps.
 */
export { asAzure, azurePoints, AZURE_PLACEMENT } from './azure-view.js';
export { asBvh, BVH_PLACEMENT, BVH_RIG, writeRigBvh } from './bvh-view.js';
export type { BvhViewOptions } from './bvh-view.js';
export { asKinect1, kinect1Points, KINECT1_JOINT_NAMES, KINECT1_PLACEMENT } from './kinect1-view.js';
export { asKinect2 } from './kinect2-view.js';
export { asWebcam, DEFAULT_DEPTH_NOISE_M, landmarksOf, WEBCAM } from './webcam-view.js';
export type { WebcamViewOptions } from './webcam-view.js';

export const SOURCE_VIEWS = ['webcam', 'azure', 'kinect2', 'bvh', 'kinect1'] as const;
export type SourceView = (typeof SOURCE_VIEWS)[number];

export interface SourceViewOptions {
  /** The webcam view's depth noise (see WebcamViewOptions). */
  depthNoise?: number | boolean;
  seed?: number;
  /** The BVH view's head End Site. */
  headEnd?: BvhViewOptions['headEnd'];
}

export const isSourceView = (s: string): s is SourceView => (SOURCE_VIEWS as readonly string[]).includes(s);

/** The recording as `view` would have produced it. */
export async function asSource(rec: Recording, view: SourceView, options: SourceViewOptions = {}): Promise<Recording> {
  switch (view) {
    case 'webcam':
      return asWebcam(rec, { depthNoise: options.depthNoise, seed: options.seed } satisfies WebcamViewOptions);
    case 'azure':
      return asAzure(rec);
    case 'kinect2':
      return asKinect2(rec);
    case 'bvh':
      return asBvh(rec, { headEnd: options.headEnd });
    case 'kinect1':
      return asKinect1(rec);
  }
}
