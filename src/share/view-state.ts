import { DecorumError } from '../core/index.js';
import { type LabelFile, validateLabelFile } from '../labels/index.js';
import { type PipelineSettings, serializeSettings, validateSettings } from '../pipeline/index.js';

/** What the receiver should see besides the motion: the same settings, labels and playhead. */
export interface ShareView {
  settings: PipelineSettings;
  /** The labels for the shared frames (frame 0 = the clip's first frame), or null when none. */
  labels: LabelFile | null;
  /** Frame under the playhead, within the clip. */
  playhead: number;
  /**
   * How the raw input is shown beside the avatar. Optional: links made before it existed have none, and a
   * view without one serializes exactly as they did (so those links keep decoding to equal view state).
   */
  ghost?: GhostView;
}

export const GHOST_VIEWS = ['off', 'overlay', 'side'] as const;
export type GhostView = (typeof GHOST_VIEWS)[number];

/** Where the shared frames came from in the sender's recording (shown to the receiver, never trusted as HTML). */
export interface ClipOrigin {
  /** The recording's name (file or sample), at most MAX_NAME characters. */
  name: string | null;
  /** First frame of the clip in the sender's recording, and the frame after its last. */
  start: number;
  end: number;
  /** Frames in the sender's whole recording. */
  frameCount: number;
}

export const MAX_NAME = 200;
const MAX_SOURCE_FRAMES = 12_000_000;
const META_KEYS = new Set(['settings', 'labels', 'playhead', 'ghost', 'origin']);
const ORIGIN_KEYS = new Set(['name', 'start', 'end', 'frameCount']);

/** The labels of frames [start, end) of a recording, renumbered so the clip starts at frame 0. */
export function labelsForClip(labels: LabelFile, start: number, end: number): LabelFile {
  const segments = labels.segments.flatMap((s) => {
    const a = Math.max(s.start, start);
    const b = Math.min(s.end, end);
    return b > a ? [{ ...s, start: a - start, end: b - start, ...(s.parts ? { parts: [...s.parts] } : {}) }] : [];
  });
  return { version: 1, frameCount: end - start, fps: labels.fps, segments };
}

/** Canonical JSON of the view (settings in their fixed key order), as link v1 stores it. */
export function serializeView(view: ShareView, origin: ClipOrigin): string {
  const name = origin.name === null ? null : origin.name.slice(0, MAX_NAME);
  return JSON.stringify({
    settings: JSON.parse(serializeSettings(view.settings)) as unknown,
    labels: view.labels,
    playhead: view.playhead,
    ...(view.ghost !== undefined ? { ghost: view.ghost } : {}),
    origin: { name, start: origin.start, end: origin.end, frameCount: origin.frameCount },
  });
}

/**
 * Parses and checks the view of an untrusted link. clipFrames: the number of frames the link shows, or
 * null for a source link (the clip is then origin.start..origin.end of the file it names).
 */
export function parseView(text: string, clipFrames: number | null): { view: ShareView; origin: ClipOrigin } {
  const field = 'view';
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch {
    throw new DecorumError('the link is damaged (its view state is not valid JSON)', { field });
  }
  if (!isObject(raw)) throw new DecorumError('the link is damaged (view state is not an object)', { field });
  for (const k of Object.keys(raw))
    if (!META_KEYS.has(k)) throw new DecorumError('the link has an unknown field', { field: k });
  const origin = parseOrigin(raw.origin);
  const frames = clipFrames ?? origin.end - origin.start;
  if (origin.end - origin.start !== frames) {
    throw new DecorumError(`the clip range holds ${origin.end - origin.start} frames but the link shows ${frames}`, {
      field: 'origin.end',
    });
  }
  const settings = validateSettings(raw.settings, 'link');
  let labels: LabelFile | null = null;
  if (raw.labels !== null) {
    labels = validateLabelFile(raw.labels, 'link labels');
    if (labels.frameCount !== frames) {
      throw new DecorumError(`labels cover ${labels.frameCount} frames but the link shows ${frames}`, {
        field: 'labels.frameCount',
      });
    }
  }
  const playhead = raw.playhead;
  if (!isInt(playhead) || playhead < 0 || playhead >= frames) {
    throw new DecorumError(`playhead must be a frame in [0, ${frames})`, { field: 'playhead' });
  }
  const view: ShareView = { settings, labels, playhead };
  if (raw.ghost !== undefined) {
    if (typeof raw.ghost !== 'string' || !(GHOST_VIEWS as readonly string[]).includes(raw.ghost)) {
      throw new DecorumError(`must be one of ${GHOST_VIEWS.join(', ')}`, { field: 'ghost' });
    }
    view.ghost = raw.ghost as GhostView;
  }
  return { view, origin };
}

function parseOrigin(o: unknown): ClipOrigin {
  if (!isObject(o)) throw new DecorumError('the link is damaged (origin is not an object)', { field: 'origin' });
  for (const k of Object.keys(o))
    if (!ORIGIN_KEYS.has(k)) throw new DecorumError('the link has an unknown field', { field: `origin.${k}` });
  const { name, start, end, frameCount } = o;
  if (name !== null && (typeof name !== 'string' || name.length > MAX_NAME)) {
    throw new DecorumError(`must be null or a string of at most ${MAX_NAME} characters`, { field: 'origin.name' });
  }
  if (!isInt(frameCount) || frameCount < 1 || frameCount > MAX_SOURCE_FRAMES) {
    throw new DecorumError(`must be a frame count in [1, ${MAX_SOURCE_FRAMES}]`, { field: 'origin.frameCount' });
  }
  if (!isInt(start) || !isInt(end) || start < 0 || end <= start || end > frameCount) {
    throw new DecorumError(`must be a non-empty range inside the recording's ${frameCount} frames`, {
      field: 'origin.start',
    });
  }
  return { name: name as string | null, start, end, frameCount };
}

function isObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function isInt(v: unknown): v is number {
  return typeof v === 'number' && Number.isSafeInteger(v);
}
