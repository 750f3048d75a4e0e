/**
 * The webcam, kept running for a kiosk that runs all day: it opens the chosen camera, hands its video
 * track to `onTrack` (whoever reads the frames calls frameSeen(), which feeds the stall watchdog), and
 * when something goes wrong it says so (`state`) and recovers on its own, without a reload:
 *   denied     permission refused: retries when the permission changes (and slowly, in case it does
 *              so without telling), or on retry()
 *   no-camera  none plugged in: retries on devicechange and every few seconds
 *   busy       another program holds it: retries every few seconds
 *   lost       unplugged (the track ended) or frozen (no frame for a while): retries as for no-camera
 * The frozen check (the stall watchdog) runs only once frames are coming back: from the first
 * frameSeen() after the track opened or after awaitFrames(). Before that the pose model may still be
 * loading (seconds; tens of seconds on a busy machine) and nothing comes back although the camera is
 * fine; an unplug is still seen then (the track's 'ended' event).
 *   hidden     the page is hidden: the camera is released and reopened when it is visible again
 * Frames are only ever read in memory (by the live worker, or a video element nobody sees); nothing is
 * stored.
 */
export type CameraState =
  'off' | 'starting' | 'running' | 'denied' | 'no-camera' | 'busy' | 'lost' | 'hidden' | 'unsupported';

export interface CameraOptions {
  /** Preferred device; any camera when it is gone. */
  deviceId?: string | null;
  width?: number;
  height?: number;
  /** Retry period for no-camera / busy / lost, ms. */
  retryMs?: number;
  /** Retry period while permission is denied, ms. */
  deniedRetryMs?: number;
  /** A running camera with no new frame for this long (once frames came back) counts as lost, ms. */
  stallMs?: number;
}

export class Camera {
  state: CameraState = 'off';
  /** Last error's name and message, for the overlay. */
  detail = '';
  onState: (s: CameraState) => void = () => {};
  /** The running track (null when it goes away). */
  onTrack: (track: MediaStreamTrack | null) => void = () => {};
  private deviceId: string | null;
  private readonly opts: Required<Omit<CameraOptions, 'deviceId'>>;
  private stream: MediaStream | null = null;
  private wanted = false;
  private opening = false;
  private retryTimer: ReturnType<typeof setTimeout> | null = null;
  private watchdog: ReturnType<typeof setInterval> | null = null;
  private lastFrameAt = 0;
  /** The stall watchdog counts: a frame was seen since the track opened (or since awaitFrames()). */
  private armed = false;
  private session = 0;
  private readonly cleanups: (() => void)[] = [];

  constructor(opts: CameraOptions = {}) {
    this.deviceId = opts.deviceId ?? null;
    this.opts = {
      width: opts.width ?? 640,
      height: opts.height ?? 480,
      retryMs: opts.retryMs ?? 2000,
      deniedRetryMs: opts.deniedRetryMs ?? 10_000,
      stallMs: opts.stallMs ?? 10_000,
    };

    const onVisibility = (): void => {
      if (!this.wanted) return;
      if (document.visibilityState === 'hidden') {
        this.release();
        this.set('hidden');
      } else this.open();
    };
    document.addEventListener('visibilitychange', onVisibility);
    this.cleanups.push(() => document.removeEventListener('visibilitychange', onVisibility));
    const md = navigator.mediaDevices as MediaDevices | undefined;
    if (md?.addEventListener) {
      const onDevices = (): void => {
        if (this.wanted && this.state !== 'running' && this.state !== 'hidden') this.open();
      };
      md.addEventListener('devicechange', onDevices);
      this.cleanups.push(() => md.removeEventListener('devicechange', onDevices));
    }
    void navigator.permissions?.query({ name: 'camera' as PermissionName }).then(
      (status) => {
        const onChange = (): void => {
          if (this.wanted && status.state !== 'denied' && this.state !== 'running') this.open();
        };
        status.addEventListener('change', onChange);
        this.cleanups.push(() => status.removeEventListener('change', onChange));
      },
      () => undefined,
    );
  }

  /** Turns the camera on (and keeps it on, recovering from failures) until stop(). */
  start(): void {
    this.wanted = true;
    this.open();
  }

  stop(): void {
    this.wanted = false;
    this.clearRetry();
    this.release();
    this.set('off');
  }

  /** Asks again now (e.g. a "try again" button after allowing the camera). */
  retry(): void {
    if (this.wanted && this.state !== 'running') this.open();
  }

  setDevice(id: string | null): void {
    if (id === this.deviceId) return;
    this.deviceId = id;
    if (this.wanted) {
      this.release();
      this.open();
    }
  }

  get currentDevice(): string | null {
    return this.stream?.getVideoTracks()[0]?.getSettings().deviceId ?? this.deviceId;
  }

  /** The video inputs (labels appear once permission is granted). */
  async devices(): Promise<MediaDeviceInfo[]> {
    try {
      return (await navigator.mediaDevices.enumerateDevices()).filter((d) => d.kind === 'videoinput');
    } catch {
      return [];
    }
  }

  /** What the running track reports (size and rate the camera actually gives). */
  trackSettings(): MediaTrackSettings | null {
    return this.stream?.getVideoTracks()[0]?.getSettings() ?? null;
  }

  /**
   * Tests and diagnostics: ends the track as an unplugged camera would (stop, then the 'ended' event the
   * browser sends when a device goes away), so the recovery path runs exactly as for a real unplug.
   */
  simulateUnplug(): boolean {
    const track = this.stream?.getVideoTracks()[0];
    if (!track) return false;
    track.stop();
    track.dispatchEvent(new Event('ended'));
    return true;
  }

  /** A frame of the current track was read: the camera is alive (and the stall watchdog counts). */
  frameSeen(): void {
    this.lastFrameAt = performance.now();
    this.armed = true;
  }

  /**
   * Frames stop coming back for a while on purpose (the reader restarts and loads its model again): the
   * stall watchdog waits for the next frameSeen() before it counts again.
   */
  awaitFrames(): void {
    this.armed = false;
  }

  /** Whether the stall watchdog is counting (for tests). */
  get watching(): boolean {
    return this.armed && this.watchdog !== null;
  }

  dispose(): void {
    this.stop();
    for (const c of this.cleanups.splice(0)) c();
  }

  private set(s: CameraState): void {
    if (s === this.state) return;
    this.state = s;
    this.onState(s);
  }

  private open(): void {
    if (!this.wanted || this.opening || this.state === 'running') return;
    this.clearRetry();
    if (document.visibilityState === 'hidden') {
      this.set('hidden');
      return;
    }
    const md = navigator.mediaDevices as MediaDevices | undefined;
    if (!md?.getUserMedia) {
      this.detail = 'navigator.mediaDevices is missing';
      this.set('unsupported');
      return;
    }
    this.opening = true;
    if (this.state !== 'lost' && this.state !== 'no-camera' && this.state !== 'busy' && this.state !== 'denied')
      this.set('starting');
    const session = ++this.session;
    const video: MediaTrackConstraints = {
      width: { ideal: this.opts.width },
      height: { ideal: this.opts.height },
      frameRate: { ideal: 30 },
      ...(this.deviceId ? { deviceId: { ideal: this.deviceId } } : {}),
    };
    md.getUserMedia({ video, audio: false }).then(
      (stream) => {
        this.opening = false;
        if (session !== this.session || !this.wanted || document.visibilityState === 'hidden') {
          for (const t of stream.getTracks()) t.stop();
          if (this.wanted) this.open();
          return;
        }
        this.attach(stream);
      },
      (e: unknown) => {
        this.opening = false;
        if (session !== this.session || !this.wanted) return;
        const name = (e as { name?: string }).name ?? 'Error';
        this.detail = `${name}: ${(e as { message?: string }).message ?? ''}`;
        if (name === 'NotAllowedError' || name === 'SecurityError' || name === 'PermissionDeniedError')
          this.fail('denied', this.opts.deniedRetryMs);
        else if (name === 'NotFoundError' || name === 'OverconstrainedError' || name === 'DevicesNotFoundError')
          this.fail('no-camera', this.opts.retryMs);
        else if (name === 'TypeError') this.fail('unsupported', this.opts.deniedRetryMs);
        else this.fail('busy', this.opts.retryMs);
      },
    );
  }

  private attach(stream: MediaStream): void {
    this.stream = stream;
    const track = stream.getVideoTracks()[0];
    track?.addEventListener(
      'ended',
      () => {
        if (this.stream !== stream) return;
        this.release();
        this.fail('lost', this.opts.retryMs);
      },
      { once: true },
    );
    this.lastFrameAt = performance.now();
    this.armed = false;
    this.detail = track?.label ?? '';
    this.set('running');
    if (track) this.onTrack(track);
    this.watchdog = setInterval(() => {
      if (
        this.stream === stream &&
        this.armed &&
        performance.now() - this.lastFrameAt > this.opts.stallMs &&
        document.visibilityState === 'visible'
      ) {
        // Frozen: treat as unplugged and reopen.
        this.release();
        this.fail('lost', this.opts.retryMs);
      }
    }, 1000);
  }

  private fail(state: CameraState, retryIn: number): void {
    this.set(state);
    this.clearRetry();
    if (this.wanted) this.retryTimer = setTimeout(() => this.open(), retryIn);
  }

  private clearRetry(): void {
    if (this.retryTimer !== null) clearTimeout(this.retryTimer);
    this.retryTimer = null;
  }

  private release(): void {
    this.session++;
    this.opening = false;
    if (this.watchdog !== null) clearInterval(this.watchdog);
    this.watchdog = null;
    const s = this.stream;
    this.stream = null;
    if (s) {
      for (const t of s.getTracks()) t.stop();
      this.onTrack(null);
    }
    if (this.state === 'running') this.state = 'off';
  }
}
