import type { App } from '../app-shell.js';
import type { PartName } from '../../core/index.js';
import type { StageRenderInfo } from '../stage/stage.js';
import { h } from '../dom.js';
import { onLocale, t } from '../i18n/i18n.js';
import { enterKiosk } from './kiosk.js';
import { isPoseModelName, type PoseModelName } from '../../live/index.js';
import { LiveMode } from './live-mode.js';
import type { LiveStats } from './live-mode.js';
import { LiveOverlay } from './live-overlay.js';
import { LivePanel, loadPrefs } from './live-panel.js';
import type { Delegate } from './live-protocol.js';
import { downloadBlob } from '../label/download.js';
import { takeBlob, takeFileName } from './save-take.js';
import type { TakeRecorder } from '../../live/index.js';
import './live.css';

/**
 * Plugs the live camera into the app. Call right after startApp (before the default sample loads, so
 * the live view wins in kiosk mode). URL switches:
 *   ?live=1          start the camera at once (the app around it stays)
 *   ?kiosk=1         the store display: full screen, no controls, camera on by itself, ghost off, no
 *                    outline or tint on replaced parts (those are for staff)
 *   ?stats=1         with kiosk: show the fps / latency chip anyway
 *   ?delegate=cpu    run pose estimation on the CPU (default: GPU, falling back to the CPU)
 *   ?pose=lite       the lite pose model, a third faster a frame on the CPU, hands less exact (default:
 *                    the live panel's choice, full; see src/live/pose-models.ts)
 *   ?camera=<text>   prefer the camera whose name contains <text> (or whose device id is <text>)
 *   ?lookahead=<n>   frames the detector looks ahead, which is how far the avatar lags the camera: 0 = no
 *                    added delay (the paper's causal detector, catches each reach later); at most, and by
 *                    default, the model's calibrated lookahead (10 frames, 0.33 s)
 *   ?frames=copy     copy camera frames on the page instead of streaming them to the worker (the path
 *                    browsers without MediaStreamTrackProcessor take; for tests and diagnosis)
 *   ?debug=1         adds window.decorumLive.debug: read-only figures for soak runs (what three's renderer
 *                    holds on the GPU); without it there is no such hook
 * The root element carries the state for tests and monitoring: data-live (phase), data-live-person.
 * window.decorumLive exposes the mode (stats, stage inspection, highlighting parts as replaced,
 * simulateUnplug) for tests.
 */
declare global {
  interface Window {
    decorumLive?: {
      live: LiveMode;
      stats(): LiveStats & { phase: string };
      inspect(): unknown;
      /** Marks parts as replaced on the stage now (what the stage draws of it follows the outline setting). */
      highlight(parts: PartName[]): void;
      simulateUnplug(): boolean;
      /** Only with ?debug=1 (bench/kiosk-soak.bench.ts): read-only figures, no control. */
      debug?: { renderInfo(): StageRenderInfo | null };
    };
  }
}

export function installLive(app: App, root: HTMLElement): LiveMode | null {
  const params = new URL(location.href).searchParams;
  const kiosk = flag(params.get('kiosk'));
  const host = app.stage.canvas.parentElement;
  if (!host) return null;
  const prefs = loadPrefs();
  const d = params.get('delegate')?.toUpperCase();
  const delegate: Delegate = d === 'CPU' || d === 'GPU' ? d : prefs.delegate;
  const pose = params.get('pose');
  const poseModel: PoseModelName = isPoseModelName(pose) ? pose : prefs.poseModel;
  const la = params.get('lookahead');
  // Anything but a small whole number is ignored: the display keeps the model's default.
  const lookahead = la !== null && /^\d{1,3}$/.test(la) ? Number(la) : undefined;
  const live = new LiveMode(app, host, {
    delegate,
    poseModel,
    deviceId: prefs.deviceId,
    frames: params.get('frames') === 'copy' ? 'copy' : 'auto',
    ...(lookahead !== undefined ? { lookahead } : {}),
  });

  const overlay = new LiveOverlay(live, !kiosk || flag(params.get('stats')));
  host.append(overlay.element);
  let lastTake: TakeRecorder | null = null;
  // The name it was saved under: *Open the take* opens it under the same name (not a new timestamp).
  let lastFile = '';
  const save = (take: TakeRecorder): void => {
    const file = takeFileName(new Date());
    downloadBlob(file, takeBlob(take, file));
    lastTake = take;
    lastFile = file;
    panel.showSaved(t('live.saved', { file, frames: take.frames }), true);
  };
  const panel = new LivePanel(live, prefs, {
    stop: () => live.stop(),
    saveTake: () => {
      const take = live.stopTake();
      if (take?.frames) save(take);
    },
    openTake: () => {
      if (!lastTake) return;
      const rec = lastTake.recording(t('live.name'));
      // Opening it replaces the live view (the camera stops) with the take, scored like any file.
      app.scoring.openRecording(
        {
          recording: rec,
          name: lastFile || takeFileName(new Date()),
          sampleId: null,
          key: `file:live-take:${rec.frameCount}`,
        },
        { autoplay: true },
      );
    },
  });
  live.onTakeFull = (take) => {
    save(take);
    panel.showSaved(t('live.recordFull', { minutes: Math.round(take.maxFrames / 1800) }), true);
  };
  app.store.addPanel({ id: 'live', title: 'live.title', element: panel.element, area: 'side', order: 5 });

  const button = h('button', {
    class: 'btn btn-live',
    attrs: { type: 'button', 'aria-pressed': 'false', 'data-testid': 'live-toggle' },
  });
  button.addEventListener('click', () => (live.active ? live.stop() : live.start()));
  root.querySelector('.topbar-end')?.prepend(button);

  const render = (): void => {
    button.textContent = live.active ? t('live.stop') : t('live.start');
    button.title = t('live.startLabel');
    button.setAttribute('aria-pressed', String(live.active));
    root.dataset.live = live.phase;
    root.dataset.livePerson = String(live.stats.person);
    overlay.render();
    panel.render();
  };
  let lastPhase = live.phase;
  live.onChange = () => {
    render();
    // Camera names appear once the camera is allowed and running.
    if (live.phase !== lastPhase && (live.phase === 'running' || live.phase === 'loading')) void panel.refreshDevices();
    lastPhase = live.phase;
  };
  onLocale(() => {
    overlay.invalidate();
    panel.translate();
    render();
  });

  const wanted = params.get('camera');
  if (wanted) void preferCamera(live, wanted);

  window.decorumLive = {
    live,
    stats: () => ({ ...live.stats, phase: live.phase }),
    inspect: () => app.stage.stage?.inspect() ?? null,
    highlight: (parts) => app.stage.stage?.highlightParts(parts),
    simulateUnplug: () => live.camera.simulateUnplug(),
    ...(flag(params.get('debug')) ? { debug: { renderInfo: () => app.stage.stage?.renderInfo() ?? null } } : {}),
  };

  if (kiosk) {
    enterKiosk(root);
    app.stage.setGhostMode('off');
    // The customer must not see the seam: the outline and tint of replaced parts are for staff only.
    app.stage.lockOutlines();
  }
  if (kiosk || flag(params.get('live'))) live.start();
  render();
  return live;
}

function flag(v: string | null): boolean {
  return v !== null && v !== '0' && v !== 'false';
}

/** ?camera=<text>: a device whose id equals it or whose label contains it (labels need permission). */
async function preferCamera(live: LiveMode, wanted: string): Promise<void> {
  const devices = await live.camera.devices();
  const w = wanted.toLowerCase();
  const hit = devices.find((d) => d.deviceId === wanted) ?? devices.find((d) => d.label.toLowerCase().includes(w));
  if (hit) live.setDevice(hit.deviceId);
}
