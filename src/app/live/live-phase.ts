import type { CameraState } from './camera.js';

/**
 * What the live view is doing, as the overlay and the panel say it: off, the camera's own state, or
 * 'loading' while the camera runs but pose estimation or the models are not ready yet; a failure to
 * start pose estimation or to load the models holds until a new worker tries again. Pure: LiveMode
 * (live-mode.ts) gathers the inputs.
 */
export type LivePhase = 'off' | 'loading' | CameraState | 'pose-error' | 'models-error';

export interface LivePhaseInputs {
  /** The live view is on (the camera wanted). */
  active: boolean;
  /** The phase so far. */
  phase: LivePhase;
  camera: CameraState;
  /** The worker's pose estimation is running. */
  poseReady: boolean;
  /** The worker's models are loaded. */
  modelsReady: boolean;
}

/** The worker failed to start a part: only a new worker clears it. */
export function isWorkerFailure(p: LivePhase): p is 'pose-error' | 'models-error' {
  return p === 'pose-error' || p === 'models-error';
}

export function livePhase(s: LivePhaseInputs): LivePhase {
  if (!s.active) return 'off';
  if (isWorkerFailure(s.phase)) return s.phase;
  if (s.camera === 'running' && (!s.poseReady || !s.modelsReady)) return 'loading';
  // The camera is asked to start right after the view opens: 'off' here is the moment before it has.
  if (s.camera === 'off') return 'starting';
  return s.camera;
}
