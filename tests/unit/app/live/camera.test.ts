/*
 * The camera's stall watchdog (src/app/live/camera.ts) with a fake getUserMedia and fake timers: it says
 * "lost" only for a real stall (estimates that came back and then stopped), never while the pose model
 * loads before the first estimate (the false "The camera was disconnected" at start-up).
 */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { Camera } from '../../../../src/app/live/camera.js';
import type { CameraState } from '../../../../src/app/live/camera.js';

class FakeTrack extends EventTarget {
  readonly kind = 'video';
  readonly label = 'Fake camera';
  stopped = false;
  stop(): void {
    this.stopped = true;
  }
  getSettings(): MediaTrackSettings {
    return { deviceId: 'fake', frameRate: 30 };
  }
}

let opened = 0;

beforeEach(() => {
  vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout', 'setInterval', 'clearInterval', 'performance'] });
  opened = 0;
  vi.stubGlobal('document', { visibilityState: 'visible', addEventListener: () => {}, removeEventListener: () => {} });
  vi.stubGlobal('navigator', {
    mediaDevices: {
      getUserMedia: async () => {
        opened++;
        const track = new FakeTrack();
        return { getVideoTracks: () => [track], getTracks: () => [track] };
      },
      addEventListener: () => {},
      removeEventListener: () => {},
    },
  });
});

afterEach(() => {
  vi.useRealTimers();
  vi.unstubAllGlobals();
});

async function running(): Promise<{ camera: Camera; states: CameraState[] }> {
  const camera = new Camera({ stallMs: 10_000 });
  const states: CameraState[] = [];
  camera.onState = (s) => states.push(s);
  camera.start();
  await vi.advanceTimersByTimeAsync(0);
  expect(camera.state).toBe('running');
  return { camera, states };
}

describe('the camera stall watchdog', () => {
  it('does not run before the first estimate: 40 s of loading the pose model is no stall', async () => {
    const { camera, states } = await running();
    await vi.advanceTimersByTimeAsync(40_000);
    expect(states).not.toContain('lost');
    expect(camera.state).toBe('running');
    expect(opened).toBe(1);
    camera.dispose();
  });

  it('says lost when estimates came back and then stopped for 10 s, and reopens the camera', async () => {
    const { camera, states } = await running();
    for (let k = 0; k < 20; k++) {
      camera.frameSeen();
      await vi.advanceTimersByTimeAsync(100);
    }
    expect(camera.watching).toBe(true);
    await vi.advanceTimersByTimeAsync(9_000);
    expect(camera.state).toBe('running');
    await vi.advanceTimersByTimeAsync(2_000);
    expect(states).toContain('lost');
    // It retries by itself; the reopened track waits for its first estimate again.
    await vi.advanceTimersByTimeAsync(2_500);
    expect(opened).toBe(2);
    expect(camera.state).toBe('running');
    expect(camera.watching).toBe(false);
    camera.dispose();
  });

  it('waits again while the reader restarts (awaitFrames), and counts from its next estimate', async () => {
    const { camera, states } = await running();
    camera.frameSeen();
    camera.awaitFrames();
    await vi.advanceTimersByTimeAsync(30_000);
    expect(states).not.toContain('lost');
    camera.frameSeen();
    await vi.advanceTimersByTimeAsync(11_000);
    expect(states).toContain('lost');
    camera.dispose();
  });
});
