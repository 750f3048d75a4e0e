/**
 * Console lines that headless Chromium itself prints, which the app cannot cause, each matched exactly once
 * the parts that change from run to run are taken out (withoutRunParts). Shared by every browser test that
 * has to let one through; never a broad pattern.
 *
 * SwiftShader's performance note: headless Chromium composites the page's WebGL canvas (and takes
 * screenshots) by reading it back on its software GL; the app never calls readPixels (no
 * preserveDrawingBuffer).
 */
export const SWIFTSHADER_READPIXELS: readonly string[] = [
  '[.WebGL-<context>]GL Driver Message (OpenGL, Performance, GL_CLOSE_PATH_NV, High): GPU stall due to ReadPixels',
  '[.WebGL-<context>]GL Driver Message (OpenGL, Performance, GL_CLOSE_PATH_NV, High): GPU stall due to ReadPixels (this message will no longer repeat)',
];

/** A console line without what changes from run to run: a WebGL context's address, glog's header. */
export function withoutRunParts(text: string): string {
  return text
    .replace(/^\[\.WebGL-0x[0-9a-f]+\]/, '[.WebGL-<context>]')
    .replace(/^([IWEF])\d{4} \d\d:\d\d:\d\d\.\d+ +\d+ /, '$1 <glog> ');
}

/** Whether `text` (a console line, optionally prefixed "console: ") is SwiftShader's ReadPixels note. */
export function isSwiftShaderNote(text: string): boolean {
  return SWIFTSHADER_READPIXELS.includes(withoutRunParts(text.replace(/^console: /, '')));
}
