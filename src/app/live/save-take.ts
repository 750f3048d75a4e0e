import type { TakeRecorder } from '../../live/index.js';

/**
 * Saves a take through the browser's download (the file never leaves the machine), as compact Azure
 * Kinect JSON. The text is gathered in ~1 MB pieces so a long take does not build one giant string.
 */
export function takeFileName(at: Date): string {
  const p = (n: number): string => String(n).padStart(2, '0');
  return `decorum-live-${at.getFullYear()}${p(at.getMonth() + 1)}${p(at.getDate())}-${p(at.getHours())}${p(at.getMinutes())}${p(at.getSeconds())}.json`;
}

export function takeBlob(take: TakeRecorder, name: string): Blob {
  const parts: string[] = [];
  let piece = '';
  for (const chunk of take.azureJson(name, { pretty: false })) {
    piece += chunk;
    if (piece.length > 1 << 20) {
      parts.push(piece);
      piece = '';
    }
  }
  parts.push(piece);
  return new Blob(parts, { type: 'application/json' });
}
