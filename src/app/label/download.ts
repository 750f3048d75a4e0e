/** Saves a blob as a file through the browser's download (nothing leaves the machine). */
export function downloadBlob(fileName: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = fileName;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  // Revoking at once can cancel the download in some browsers.
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

/** Saves text as a file through the browser's download. */
export function downloadText(fileName: string, text: string, mime: string): void {
  downloadBlob(fileName, new Blob([text], { type: `${mime};charset=utf-8` }));
}

/** A file-name-safe stem from a recording name and an annotator, e.g. "walk.kim". */
export function fileStem(recordingName: string, annotator: string): string {
  const base = recordingName.replace(/\.[a-z0-9]+$/i, '') || 'recording';
  const safe = (s: string) => s.replace(/[^\p{L}\p{N}_.-]+/gu, '_').replace(/^_+|_+$/g, '');
  return annotator ? `${safe(base)}.${safe(annotator) || 'labels'}` : safe(base) || 'recording';
}
