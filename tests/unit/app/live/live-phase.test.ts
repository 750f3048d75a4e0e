/* What the live view says it is doing, from the camera's state and the worker's readiness. */
import { describe, expect, it } from 'vitest';
import type { CameraState } from '../../../../src/app/live/camera.js';
import { isWorkerFailure, livePhase } from '../../../../src/app/live/live-phase.js';
import type { LivePhaseInputs } from '../../../../src/app/live/live-phase.js';

const on = (o: Partial<LivePhaseInputs>): LivePhaseInputs => ({
  active: true,
  phase: 'running',
  camera: 'running',
  poseReady: true,
  modelsReady: true,
  ...o,
});

describe('livePhase', () => {
  it('is off while the view is off, whatever else holds', () => {
    expect(livePhase(on({ active: false }))).toBe('off');
    expect(livePhase(on({ active: false, phase: 'models-error' }))).toBe('off');
  });

  it('holds a failure to start pose estimation or the models until a new worker tries', () => {
    expect(livePhase(on({ phase: 'pose-error' }))).toBe('pose-error');
    expect(livePhase(on({ phase: 'models-error', camera: 'lost' }))).toBe('models-error');
    expect(isWorkerFailure('pose-error')).toBe(true);
    expect(isWorkerFailure('models-error')).toBe(true);
    expect(isWorkerFailure('loading')).toBe(false);
  });

  it('says loading while the camera runs but pose estimation or the models are not ready', () => {
    expect(livePhase(on({ poseReady: false }))).toBe('loading');
    expect(livePhase(on({ modelsReady: false }))).toBe('loading');
    expect(livePhase(on({}))).toBe('running');
  });

  it("says starting before the camera has, and the camera's own state otherwise", () => {
    expect(livePhase(on({ camera: 'off', poseReady: false }))).toBe('starting');
    const states: CameraState[] = ['starting', 'denied', 'no-camera', 'busy', 'lost', 'hidden', 'unsupported'];
    for (const camera of states) expect(livePhase(on({ camera, poseReady: false }))).toBe(camera);
  });
});
