// The public surface of src/share: what the rest of the tree imports from it.
export { fitClip, sliceRecording } from './clip.js';
export { crc32 } from './crc32.js';
export {
  decodeLink,
  DEFAULT_LINK_CHARS,
  encodeClipLink,
  encodeSourceLink,
  looksLikeLink,
  resolveSource,
} from './link.js';
export type { SharedLink } from './link.js';
export type { ClipOrigin, GhostView, ShareView } from './view-state.js';
