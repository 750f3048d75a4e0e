/*
 * The live webcam in Chromium, with a fake camera playing a clip made from a real photo of a person
 * (tests/fixtures/camera/person-video.ts): MediaPipe finds him, his skeleton arrives in our world axes,
 * the pipeline scores every 30 fps frame and the avatar moves; the overlay shows the rates and the
 * latency; a take is recorded as Azure Kinect JSON that the readers open; unplugging the camera shows
 * a clear state and it recovers by itself; nothing leaves the app's origin.
 */
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { J, JOINT_COUNT } from '../../src/core/skeleton/joints.js';
import { readRecording } from '../../src/io/read-recording.js';
import { isSwiftShaderNote } from './helpers/chromium-lines.js';
import { CHROMIUM_VIDEOFRAME, openLiveApp, waitForPhase, type LiveSession } from '../fixtures/camera/chromium.js';
import { personVideo } from '../fixtures/camera/person-video.js';

let s: LiveSession;

beforeAll(async () => {
  s = await openLiveApp(inject('appUrl'), '?live=1&delegate=cpu', { video: personVideo() });
  await waitForPhase(s.page, 'running');
});

afterAll(async () => {
  await s?.page.screenshot({ path: '/tmp/decorum-e2e-live.png' }).catch(() => undefined);
  await s?.close();
});

/** What the live window holds now (copied out of the page). */
async function windowState(): Promise<{
  length: number;
  /** Frames the window has dropped from its front so far: index i here is frame dropped + i of the run. */
  dropped: number;
  present: number[];
  idle: number[];
  trackPresent: number[];
  scores: number[];
  positions: number[];
}> {
  return s.page.evaluate(() => {
    const w = window.decorumLive!.live.window!;
    const n = w.length;
    return {
      length: n,
      dropped: w.dropped,
      present: Array.from(w.recording.present.subarray(0, n)),
      idle: Array.from(w.track.idle.subarray(0, n)),
      trackPresent: Array.from(w.track.present.subarray(0, n)),
      scores: Array.from(w.track.scores.subarray(0, n * 25)),
      positions: Array.from(w.recording.positions.subarray(0, n * 75)),
    };
  });
}

describe('live camera', () => {
  it('finds the person in the camera and brings his skeleton in upright, facing the camera', async () => {
    await s.page.waitForFunction(
      () => document.querySelector<HTMLElement>('#app')?.dataset.livePerson === 'true',
      null,
      { timeout: 180_000, polling: 250 },
    );
    await expect
      .poll(async () => (await windowState()).present.filter((p) => p === 1).length, { timeout: 60_000 })
      .toBeGreaterThan(10);
    const w = await windowState();
    const frames = w.present.flatMap((p, i) => (p ? [i] : []));
    for (const f of frames.slice(-10)) {
      const at = (j: number, k: number): number => w.positions[f * 75 + j * 3 + k]!;
      // Y up: head well above the hips, knees below them.
      expect(at(J.Head, 1) - at(J.SpineBase, 1)).toBeGreaterThan(0.35);
      expect(at(J.KneeLeft, 1)).toBeLessThan(at(J.SpineBase, 1) - 0.2);
      // Facing the camera (+Z towards it): his left shoulder and hip are at +X of his right ones.
      expect(at(J.ShoulderLeft, 0)).toBeGreaterThan(at(J.ShoulderRight, 0));
      expect(at(J.HipLeft, 0)).toBeGreaterThan(at(J.HipRight, 0));
    }
  });

  // The committed models are always there: without them this fails (the pipeline never runs), never skips.
  it('runs the pipeline on every 30 fps frame and moves the avatar', async () => {
    // The drawn avatar moves: some joint of the stage's avatar goes more than 5 mm from where it was.
    type Joints = { joints: Record<string, [number, number, number]> };
    const a = await s.page.evaluate(() => window.decorumLive!.inspect() as Joints);
    await expect
      .poll(
        async () => {
          const b = await s.page.evaluate(() => window.decorumLive!.inspect() as Joints);
          return Object.keys(a.joints).reduce(
            (m, k) => Math.max(m, Math.hypot(...a.joints[k]!.map((v, i) => v - b.joints[k]![i]!))),
            0,
          );
        },
        { timeout: 60_000, interval: 500 },
      )
      .toBeGreaterThan(0.005);
    const w = await windowState();
    const tracked = w.trackPresent.flatMap((p, i) => (p ? [i] : []));
    expect(tracked.length).toBeGreaterThan(10);
    // The autoencoder scored the tracked frames (scores are > 0 for a real pose), and the avatar follows
    // the person there rather than the idle motion.
    for (const f of tracked.slice(-10)) {
      const sc = w.scores.slice(f * JOINT_COUNT, (f + 1) * JOINT_COUNT);
      expect(Math.max(...sc)).toBeGreaterThan(0);
    }
    expect(tracked.some((f) => w.idle[f] === 0)).toBe(true);
    // The panel explains the live frame like a recording's.
    await expect
      .poll(() => s.page.locator('[data-testid=flags-summary]').getAttribute('data-state'))
      .toMatch(/live|flagged|idle/);
  });

  it('shows the camera rate, the pose rate and the camera-to-avatar latency', async () => {
    await expect
      .poll(async () => s.page.locator('[data-testid=live-stats]').textContent(), { timeout: 30_000 })
      .toMatch(/[1-9]\d* fps camera · \d+ fps pose · \d+ ms to avatar/);
    const st = await s.page.evaluate(() => window.decorumLive!.stats());
    expect(st.cameraFps).toBeGreaterThan(5); // the clip is 15 fps
    expect(st.latencyMs).toBeGreaterThan(0);
    expect(st.delegate).toBe('CPU');
    // The latency per hop, from the stage times each frame carries (src/live/frame-stamps.ts). Each hop is
    // a median over the last two seconds, so one snapshot is read and judged: read again later, a hop
    // whose samples have all aged out (a draw on a loaded machine) is NaN again.
    type Hops = ReturnType<NonNullable<typeof window.decorumLive>['stats']>['hops'];
    let hops = {} as Hops;
    await expect
      .poll(
        async () => {
          hops = (await s.page.evaluate(() => window.decorumLive!.stats())).hops;
          return Object.values(hops).every(Number.isFinite);
        },
        { timeout: 30_000 },
      )
      .toBe(true);
    expect(hops.estimate).toBeGreaterThan(0);
    expect(hops.capture).toBeGreaterThanOrEqual(0);
    expect(hops.draw).toBeGreaterThan(0);
    await expect
      .poll(() => s.page.locator('[data-testid=live-stats-hops]').textContent(), { timeout: 30_000 })
      .toMatch(
        /^ms: capture \d+ · pose \d+ · resample -?\d+ · lookahead \d+ · pipeline \d+ · playout -?\d+ · draw \d+$/,
      );
  });

  it('records the skeleton (not video) to Azure Kinect JSON that the readers open', async () => {
    const page = s.page;
    await page.locator('[data-testid=live-record]').click();
    await expect
      .poll(() => page.locator('[data-testid=live-record-status]').textContent(), { timeout: 60_000 })
      .toMatch(/Recording 0:0[1-9]/);
    await page.waitForTimeout(2500);
    const download = page.waitForEvent('download');
    await page.locator('[data-testid=live-record]').click();
    const d = await download;
    expect(d.suggestedFilename()).toMatch(/^decorum-live-\d{8}-\d{6}\.json$/);
    const path = await d.path();
    const text = readFileSync(path, 'utf8');
    const rec = await readRecording({ name: d.suggestedFilename(), data: text });
    expect(rec.info.format).toBe('azure-json');
    expect(rec.frameCount).toBeGreaterThan(30);
    // Skeleton only: a few kilobytes a frame, no image data.
    expect(text.length / rec.frameCount).toBeLessThan(8000);
    expect(text).not.toMatch(/data:image|base64/);
    await expect
      .poll(() => page.locator('[data-testid=live-record-status]').textContent(), { timeout: 10_000 })
      .toMatch(/Saved decorum-live-.*frames/);
  });

  it('calibrates the thresholds to the person in view from the last minute of live frames', async () => {
    const page = s.page;
    const out = page.locator('[data-testid=live-calibrated]');
    // Each press calibrates on what the window holds by then; it needs 5 s of tracked motion.
    await expect
      .poll(
        async () => {
          await page.locator('[data-testid=live-calibrate]').click();
          return out.textContent();
        },
        { timeout: 90_000, interval: 2000 },
      )
      .toMatch(/^Calibrated on \d+ frames: [\d.]+% (were )?flagged/);
    const text = (await out.textContent())!;
    await page.screenshot({ path: '/tmp/decorum-e2e-live-calibrated.png' });
    const stored = await page.evaluate(() => localStorage.getItem('decorum.operator'));
    // A lift becomes the settings and the browser's profile; nothing to lift leaves both alone.
    if (/Raised:/.test(text)) {
      expect(JSON.parse(stored!).thresholds).toHaveLength(25);
      await expect.poll(() => page.locator('[data-testid=own-thresholds]').isVisible()).toBe(true);
      await page.locator('[data-testid=use-model-thresholds]').click();
    } else {
      expect(stored).toBeNull();
    }
  });

  it('says the camera is gone when it is unplugged, and picks it up again by itself', async () => {
    const page = s.page;
    expect(await page.evaluate(() => window.decorumLive!.simulateUnplug())).toBe(true);
    await waitForPhase(page, 'lost', 10_000);
    await expect(page.locator('[data-testid=live-banner-text]').textContent()).resolves.toMatch(/disconnected/);
    const framesAtLoss = await page.evaluate(() => window.decorumLive!.stats().frames);
    // Recovery: the camera is retried every 2 s; meanwhile the avatar keeps moving (idle ticks).
    await waitForPhase(page, /running|loading/, 30_000);
    await page.waitForFunction(() => document.querySelector<HTMLElement>('#app')?.dataset.livePerson === 'true', null, {
      timeout: 120_000,
      polling: 250,
    });
    expect(await page.evaluate(() => window.decorumLive!.stats().frames)).toBeGreaterThan(framesAtLoss);
    expect(await page.locator('[data-testid=live-banner]').isHidden()).toBe(true);
  });

  it('also works where frames are copied on the page (browsers without MediaStreamTrackProcessor)', async () => {
    const c = await openLiveApp(inject('appUrl'), '?live=1&delegate=cpu&frames=copy', { video: personVideo() });
    try {
      await waitForPhase(c.page, 'running');
      await c.page.waitForFunction(
        () => document.querySelector<HTMLElement>('#app')?.dataset.livePerson === 'true',
        null,
        { timeout: 180_000, polling: 250 },
      );
      await expect
        .poll(() => c.page.evaluate(() => window.decorumLive!.stats().poseFps), { timeout: 30_000 })
        .toBeGreaterThan(0);
      expect(c.offOrigin).toEqual([]);
    } finally {
      await c.close();
    }
  });

  it('opens a saved take under the name it was saved as', async () => {
    const c = await openLiveApp(inject('appUrl'), '?live=1&delegate=cpu', { video: personVideo() });
    try {
      await waitForPhase(c.page, 'running');
      await c.page.locator('[data-testid=live-record]').click();
      await expect
        .poll(() => c.page.locator('[data-testid=live-record-status]').textContent(), { timeout: 60_000 })
        .toMatch(/Recording 0:0[1-9]/);
      const download = c.page.waitForEvent('download');
      await c.page.locator('[data-testid=live-record]').click();
      const saved = (await download).suggestedFilename();
      // Names carry the time to the second: open it in a later second, so a name made at opening differs.
      await c.page.waitForTimeout(1100);
      await c.page.locator('[data-testid=live-open-take]').click();
      // The take opens like any file, named as the file on disk (not a second, later time stamp).
      await expect
        .poll(() => c.page.locator('[data-testid=recording-name]').textContent(), { timeout: 60_000 })
        .toContain(saved);
      expect(c.errors.filter((e) => e !== CHROMIUM_VIDEOFRAME)).toEqual([]);
    } finally {
      await c.close();
    }
  });

  it('runs pose estimation on the CPU where WebGL is a software renderer, even when the GPU is asked for', async () => {
    // The GPU delegate on SwiftShader took ~1 s a frame against ~50 ms on the CPU (bench/live-camera.bench.ts).
    const g = await openLiveApp(inject('appUrl'), '?live=1&delegate=gpu', { video: personVideo() });
    try {
      const renderer = (await g.page.evaluate(`(() => {
        const gl = new OffscreenCanvas(1, 1).getContext('webgl2');
        if (!gl) return 'none';
        const info = gl.getExtension('WEBGL_debug_renderer_info');
        return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
      })()`)) as string;
      await g.page.waitForFunction(() => window.decorumLive!.stats().delegate !== null, null, {
        timeout: 120_000,
        polling: 250,
      });
      const software = renderer === 'none' || /swiftshader|llvmpipe|softpipe|software/i.test(renderer);
      console.log(
        `WebGL renderer: ${renderer}; pose delegate: ${await g.page.evaluate(() => window.decorumLive!.stats().delegate)}`,
      );
      expect(await g.page.evaluate(() => window.decorumLive!.stats().delegate)).toBe(software ? 'CPU' : 'GPU');
    } finally {
      await g.close();
    }
  });

  it('switches to the lite pose model from the panel, finds him with it, and keeps the choice', async () => {
    const person = (): Promise<boolean> =>
      s.page.evaluate(() => document.querySelector<HTMLElement>('#app')?.dataset.livePerson === 'true');
    expect(await s.page.evaluate(() => window.decorumLive!.stats().poseModel)).toBe('full');
    await s.page.locator('[data-testid=live-model]').selectOption('lite');
    await s.page.waitForFunction(() => window.decorumLive!.stats().poseModel === 'lite', null, {
      timeout: 120_000,
      polling: 250,
    });
    // The worker restarted with the lite bundle; he is found again and his skeleton comes in upright.
    // Counted in frames of the whole run, not window indices: the window drops 10 s from its front when
    // full, so an index taken near its end may never be reached again (CI failed so once).
    const since = await s.page.evaluate(() => {
      const w = window.decorumLive!.live.window!;
      return w.dropped + w.length;
    });
    await expect.poll(person, { timeout: 120_000, interval: 250 }).toBe(true);
    await expect
      .poll(
        async () => {
          const w = await windowState();
          return w.present.slice(Math.max(0, since - w.dropped)).filter((p) => p === 1).length;
        },
        { timeout: 60_000 },
      )
      .toBeGreaterThan(10);
    const w = await windowState();
    const f = w.present.lastIndexOf(1);
    expect(w.positions[f * 75 + J.Head * 3 + 1]! - w.positions[f * 75 + J.SpineBase * 3 + 1]!).toBeGreaterThan(0.35);
    // The choice is kept for the next start (localStorage), and the panel shows it.
    const prefs = await s.page.evaluate(() => JSON.parse(localStorage.getItem('decorum.live') ?? '{}') as object);
    expect(prefs).toMatchObject({ poseModel: 'lite' });
    await s.page.locator('[data-testid=live-model]').selectOption('full');
    await s.page.waitForFunction(() => window.decorumLive!.stats().poseModel === 'full', null, {
      timeout: 120_000,
      polling: 250,
    });
  });

  it('sends nothing off the origin (camera frames never leave the page)', async () => {
    const refused = await s.page.evaluate(() => window.decorumLive!.stats().blockedRequests);
    console.log(`live worker refused ${refused} off-origin request(s); the network saw ${s.offOrigin.length}`);
    expect(s.offOrigin).toEqual([]);
    // One exact line apart, Chromium's own (CHROMIUM_VIDEOFRAME in tests/fixtures/camera/chromium.ts):
    // its MediaStreamTrackProcessor leaves a frame of its own unclosed now and then when the processor's
    // track ends, as this file's unplug does. The page it is logged on never holds a VideoFrame, and
    // the worker closes every frame it reads; tests/fixtures/camera/videoframe-leak/ shows the line with
    // none of our code (a page that reads and closes every frame, then stops the track). Any other
    // console error still fails.
    // And SwiftShader's exact ReadPixels note (helpers/chromium-lines.ts), printed by the browser's GL.
    expect(s.errors.filter((e) => e !== CHROMIUM_VIDEOFRAME && !isSwiftShaderNote(e))).toEqual([]);
  });
});
