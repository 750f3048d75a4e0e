/**
 * The camera's frames for browsers without MediaStreamTrackProcessor: a hidden video element plays the
 * track, requestVideoFrameCallback says when a new frame is there, and the frame is copied into an
 * ImageBitmap (at most 640 px on its long side) and handed to `send`. One frame in flight: until
 * done() is called, new frames are dropped (counted), never queued.
 */
type VideoWithFrames = HTMLVideoElement & {
  requestVideoFrameCallback?: (cb: (now: number, meta: { captureTime?: number }) => void) => number;
  cancelVideoFrameCallback?: (h: number) => void;
};

const MAX_EDGE = 640;

export class VideoPump {
  private readonly video: VideoWithFrames;
  private track: MediaStreamTrack | null = null;
  private inFlight = false;
  private inFlightSince = 0;
  private handle = 0;
  frames = 0;
  dropped = 0;
  /** Called when a frame has been in flight for 10 s (the worker hung). */
  onHung: () => void = () => {};

  constructor(
    host: HTMLElement,
    private readonly send: (image: ImageBitmap, time: number) => void,
  ) {
    const v = document.createElement('video') as VideoWithFrames;
    v.muted = true;
    v.playsInline = true;
    v.autoplay = true;
    v.setAttribute('aria-hidden', 'true');
    // In the DOM (so the browser keeps decoding it) but never seen: the display shows the avatar only.
    v.className = 'live-video';
    host.append(v);
    this.video = v;
  }

  attach(track: MediaStreamTrack): void {
    this.detach();
    this.track = track;
    const v = this.video;
    v.srcObject = new MediaStream([track]);
    void v.play().catch(() => undefined);
    if (v.requestVideoFrameCallback) {
      const loop = (now: number, meta: { captureTime?: number }): void => {
        if (this.track !== track) return;
        this.frame(meta.captureTime && meta.captureTime > 0 ? meta.captureTime : now);
        this.handle = v.requestVideoFrameCallback!(loop);
      };
      this.handle = v.requestVideoFrameCallback(loop);
    } else {
      let last = -1;
      const poll = (): void => {
        if (this.track !== track) return;
        if (v.readyState >= 2 && v.currentTime !== last) {
          last = v.currentTime;
          this.frame(performance.now());
        }
        setTimeout(poll, 1000 / 60);
      };
      poll();
    }
  }

  detach(): void {
    if (this.handle && this.video.cancelVideoFrameCallback) this.video.cancelVideoFrameCallback(this.handle);
    this.handle = 0;
    this.track = null;
    this.video.srcObject = null;
    this.inFlight = false;
  }

  /** The worker answered for the frame in flight. */
  done(): void {
    this.inFlight = false;
  }

  dispose(): void {
    this.detach();
    this.video.remove();
  }

  private frame(time: number): void {
    const v = this.video;
    if (!v.videoWidth) return;
    this.frames++;
    const now = performance.now();
    if (this.inFlight) {
      this.dropped++;
      if (now - this.inFlightSince > 10_000) {
        this.inFlight = false;
        this.onHung();
      }
      return;
    }
    this.inFlight = true;
    this.inFlightSince = now;
    const s = Math.min(1, MAX_EDGE / Math.max(v.videoWidth, v.videoHeight));
    const opts: ImageBitmapOptions =
      s < 1
        ? {
            resizeWidth: Math.round(v.videoWidth * s),
            resizeHeight: Math.round(v.videoHeight * s),
            resizeQuality: 'low',
          }
        : {};
    const track = this.track;
    createImageBitmap(v, opts).then(
      (image) => {
        if (this.track !== track) {
          image.close();
          return;
        }
        this.send(image, time);
      },
      () => {
        this.inFlight = false;
      },
    );
  }
}
