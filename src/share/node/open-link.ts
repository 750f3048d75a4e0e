import { isAbsolute, join } from 'node:path';
import { DecorumError, type Recording } from '../../core/index.js';
import { readRecordingFile } from '../../io/node/read-recording-file.js';
import { sliceRecording } from '../clip.js';
import type { SharedLink } from '../link.js';
import { decodeLink } from '../link.js';

/**
 * A replay link as the CLI sees it: the recording it shows and the view state it carries. A clip link
 * holds its motion; a source link names a file, which the CLI reads from disk only (a path relative to
 * `baseDir`, the app's public folder by default, where the app would serve it): it never downloads.
 */
export interface LinkedRecording {
  link: SharedLink;
  recording: Recording;
}

export async function recordingFromLink(text: string, baseDir = 'public'): Promise<LinkedRecording> {
  const link = decodeLink(text);
  if (link.kind === 'clip') return { link, recording: link.recording };
  if (/^[a-z][a-z0-9+.-]*:/i.test(link.src) || link.src.startsWith('//')) {
    throw new DecorumError(
      `the link's recording is at ${link.src}; the CLI does not download: fetch it and pass the file`,
      { field: 'src' },
    );
  }
  let rel: string;
  try {
    rel = decodeURI(link.src.split(/[?#]/)[0]!);
  } catch {
    throw new DecorumError("the link's file address has a bad %-escape", { field: 'src' });
  }
  const path = join(baseDir, isAbsolute(rel) ? rel.slice(1) : rel);
  const whole = await readRecordingFile(path);
  const { origin } = link;
  if (whole.frameCount !== origin.frameCount) {
    throw new DecorumError(`the file has ${whole.frameCount} frames; the link was made for ${origin.frameCount}`, {
      file: path,
    });
  }
  return { link, recording: sliceRecording(whole, origin.start, origin.end) };
}
