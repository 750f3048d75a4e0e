import { deflateSync } from 'fflate';
import { DecorumError, type Recording } from '../core/index.js';
import { decodeBase64url, encodeBase64url } from './base64url.js';
import { inflateBounded } from './bounded-inflate.js';
import { decodePayloadV1, encodePayloadV1, KIND_CLIP } from './payload-v1.js';
import type { ClipOrigin, ShareView } from './view-state.js';
import { labelsForClip } from './view-state.js';

/**
 * Replay links. Everything lives in the URL fragment, which browsers never send to a server:
 *
 *   #v=1&d=<base64url(deflate(payload))>                 a clip: motion, settings, labels, playhead
 *   #v=1&src=<percent-encoded URL>&d=<base64url(...)>    a recording too long for a link: the view
 *                                                        state, and the file to fetch for the motion
 *
 * `v` picks the decoder; each format version keeps its own decoder forever (payload-v1.ts), so a link
 * made today opens in every later Decorum. A link is untrusted input: its length is checked before
 * anything else, inflating stops at MAX_INFLATED_BYTES, and every field is validated. Any problem is a
 * DecorumError with a message meant for the person who clicked the link.
 */
export const LINK_VERSION = 1;
/** Versions this build opens. */
export const SUPPORTED_VERSIONS: readonly number[] = [1];
/** Longest link text looked at (Chrome's URL limit is 2 MB); anything longer is refused unread. */
export const MAX_LINK_CHARS = 2_000_000;
/** Most bytes a payload may inflate to (a 20-minute clip needs well under this). */
export const MAX_INFLATED_BYTES = 16 * 1024 * 1024;
/** Longest link "Copy link" makes by default: under Slack's 40,000-character cut with room for the page address. */
export const DEFAULT_LINK_CHARS = 32_000;
const MAX_SRC_CHARS = 2048;

export interface ClipLink {
  kind: 'clip';
  version: number;
  /** The clip exactly as the sender's view shows it after clipForSharing (bit-identical on every decode). */
  recording: Recording;
  view: ShareView;
  origin: ClipOrigin;
}

export interface SourceLink {
  kind: 'source';
  version: number;
  /** The recording file, as written in the link (relative or http(s)); see resolveSource before fetching. */
  src: string;
  view: ShareView;
  /** Frames origin.start..origin.end of the file are the clip; origin.frameCount is the file's length. */
  origin: ClipOrigin;
}

export type SharedLink = ClipLink | SourceLink;

export interface ClipLinkInput {
  /** The sender's whole recording; frames [start, end) are shared. */
  recording: Recording;
  start: number;
  end: number;
  /** Settings, the labels of the WHOLE recording (cut to the clip here) and the playhead (a frame of the whole recording). */
  settings: ShareView['settings'];
  labels: ShareView['labels'];
  playhead: number;
  name: string | null;
  /** The raw-input view the receiver starts with (omitted: the receiver's own). */
  ghost?: ShareView['ghost'];
}

export function encodeClipLink(input: ClipLinkInput): string {
  const { recording, start, end } = input;
  checkRange(start, end, recording.frameCount);
  const { view, origin } = viewFor(input, recording.frameCount);
  const payload = encodePayloadV1(view, origin, { recording, start, end });
  return `#v=${LINK_VERSION}&d=${pack(payload)}`;
}

export interface SourceLinkInput extends Omit<ClipLinkInput, 'recording'> {
  /** Where the receiver fetches the recording: a path on the same site, or an http(s) URL. */
  src: string;
  /** Frames in that file. */
  frameCount: number;
}

export function encodeSourceLink(input: SourceLinkInput): string {
  checkSrc(input.src);
  checkRange(input.start, input.end, input.frameCount);
  const { view, origin } = viewFor(input, input.frameCount);
  const payload = encodePayloadV1(view, origin, null);
  return `#v=${LINK_VERSION}&src=${encodeURIComponent(input.src)}&d=${pack(payload)}`;
}

/** True when the text looks like a replay link (a fragment, or a URL with one) rather than a file name. */
export function looksLikeLink(text: string): boolean {
  const hash = text.indexOf('#');
  return hash >= 0 && /(^|&)v=/.test(text.slice(hash + 1, hash + 40));
}

/**
 * Opens a link: '#v=1&d=...', 'v=1&d=...' or a whole URL with that fragment. Throws DecorumError for
 * anything broken, truncated, tampered with or too large.
 */
export function decodeLink(text: string, opts: { maxFrames?: number } = {}): SharedLink {
  if (typeof text !== 'string') throw new DecorumError('a link must be text', { field: 'link' });
  if (text.length > MAX_LINK_CHARS) {
    throw new DecorumError(`the link is ${text.length} characters long; replay links are at most ${MAX_LINK_CHARS}`, {
      field: 'link',
    });
  }
  const hash = text.indexOf('#');
  const params = parseFragment(hash >= 0 ? text.slice(hash + 1) : text);
  const vText = params.get('v');
  if (vText === undefined) throw new DecorumError('this is not a replay link (no "v=" in it)', { field: 'v' });
  if (!/^[0-9]{1,4}$/.test(vText))
    throw new DecorumError(`the link's format "${vText.slice(0, 20)}" is not a number`, { field: 'v' });
  const version = Number(vText);
  if (!SUPPORTED_VERSIONS.includes(version)) {
    throw new DecorumError(
      version > LINK_VERSION
        ? `this link was made by a newer Decorum (format ${version}); this one opens formats up to ${LINK_VERSION}`
        : `unknown link format ${version}`,
      { field: 'v' },
    );
  }
  const d = params.get('d');
  if (d === undefined || d.length === 0)
    throw new DecorumError('the link has no data (its "d=" part is missing or cut off)', { field: 'd' });
  const src = params.get('src');
  for (const k of params.keys())
    if (k !== 'v' && k !== 'd' && k !== 'src') throw new DecorumError('the link has an unknown part', { field: k });
  return decodeV1(d, src, opts);
}

function decodeV1(d: string, src: string | undefined, opts: { maxFrames?: number }): SharedLink {
  const bytes = inflateBounded(decodeBase64url(d, 'd'), MAX_INFLATED_BYTES, 'd');
  const p = decodePayloadV1(bytes, opts);
  if (p.kind === KIND_CLIP) {
    if (src !== undefined) throw new DecorumError('the link holds a clip and also names a file', { field: 'src' });
    return { kind: 'clip', version: 1, recording: p.recording!, view: p.view, origin: p.origin };
  }
  if (src === undefined)
    throw new DecorumError('the link names no recording (its "src=" part is missing)', { field: 'src' });
  checkSrc(src);
  return { kind: 'source', version: 1, src, view: p.view, origin: p.origin };
}

/**
 * Where a source link's file is, and whether fetching it needs the user's say-so. Decorum fetches a
 * same-origin file on its own; any other host only after the user confirms (the page must never call
 * another host unasked). Only http(s) is ever fetched.
 */
export function resolveSource(src: string, pageUrl: string): { url: string; sameOrigin: boolean; host: string } {
  checkSrc(src);
  const page = new URL(pageUrl);
  const url = new URL(src, page);
  return { url: url.href, sameOrigin: url.origin === page.origin, host: url.host };
}

function parseFragment(frag: string): Map<string, string> {
  const params = new Map<string, string>();
  for (const part of frag.split('&')) {
    if (part === '') continue;
    const eq = part.indexOf('=');
    const key = eq < 0 ? part : part.slice(0, eq);
    if (!/^[a-z]{1,8}$/.test(key))
      throw new DecorumError('this is not a replay link (unexpected text in it)', { field: 'link' });
    if (params.has(key)) throw new DecorumError('the link is damaged (a part appears twice)', { field: key });
    let value = eq < 0 ? '' : part.slice(eq + 1);
    if (key === 'src') {
      try {
        value = decodeURIComponent(value);
      } catch {
        throw new DecorumError('the link is damaged (bad %-escape in its file address)', { field: 'src' });
      }
    }
    params.set(key, value);
  }
  return params;
}

function checkSrc(src: string): void {
  if (src.length === 0 || src.length > MAX_SRC_CHARS)
    throw new DecorumError(`a file address must be 1 to ${MAX_SRC_CHARS} characters`, { field: 'src' });
  if (/[\u0000-\u001f\u007f\s\\]/.test(src))
    throw new DecorumError('the file address contains spaces or control characters', { field: 'src' });
  let url: URL;
  try {
    url = new URL(src, 'https://relative.invalid/');
  } catch {
    throw new DecorumError('the file address is not a valid URL', { field: 'src' });
  }
  if (url.protocol !== 'https:' && url.protocol !== 'http:') {
    throw new DecorumError(`only http(s) file addresses are opened, not "${url.protocol}"`, { field: 'src' });
  }
}

function checkRange(start: number, end: number, frameCount: number): void {
  if (!Number.isInteger(start) || !Number.isInteger(end) || start < 0 || end > frameCount || end <= start) {
    throw new DecorumError(`clip [${start}, ${end}) is not a non-empty range of the recording's ${frameCount} frames`, {
      field: 'clip',
    });
  }
}

function viewFor(input: Omit<ClipLinkInput, 'recording'>, frameCount: number): { view: ShareView; origin: ClipOrigin } {
  const { start, end } = input;
  const playhead = Math.min(end - start - 1, Math.max(0, Math.floor(input.playhead) - start));
  const labels = input.labels ? labelsForClip(input.labels, start, end) : null;
  return {
    view: { settings: input.settings, labels, playhead, ...(input.ghost !== undefined ? { ghost: input.ghost } : {}) },
    origin: { name: input.name, start, end, frameCount },
  };
}

function pack(payload: Uint8Array): string {
  return encodeBase64url(deflateSync(payload, { level: 9 }));
}
