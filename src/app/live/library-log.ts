/**
 * MediaPipe's log, kept off the app's error channel. Its WASM build (Emscripten) prints everything the
 * C++ side logs on stderr with console.error: TensorFlow Lite's "INFO: Created TensorFlow Lite XNNPACK
 * delegate for CPU." and glog's "I0000 00:00:... ] ..." lines at start-up are information, not faults,
 * yet a kiosk's monitoring reads any console error as one. The live worker hands MediaPipe a print and a
 * printErr (Emscripten's Module hooks) that come here: each line is marked as the library's
 * ("[MediaPipe] ...") and logged at the level the line itself states. Only the app's own failures reach
 * console.error; a MediaPipe failure that matters also fails its call, which the live view reports
 * (the 'pose-error' state).
 */
export type LibraryLevel = 'info' | 'warn' | 'error';

/** Marks every line that comes from MediaPipe, not from the app. */
export const LIBRARY_PREFIX = '[MediaPipe]';

/**
 * The level a MediaPipe log line states: TensorFlow Lite's "INFO:" / "WARNING:" / "ERROR:" prefixes, and
 * glog's severity letter (I, W, E, F) before the date. Anything else printed on stderr: 'warn'.
 */
export function libraryLevel(line: string): LibraryLevel {
  const s = line.trimStart();
  const tfl = /^(INFO|VERBOSE|DEBUG|WARNING|WARN|ERROR|FATAL)\b/.exec(s);
  if (tfl)
    return tfl[1] === 'INFO' || tfl[1] === 'VERBOSE' || tfl[1] === 'DEBUG'
      ? 'info'
      : tfl[1]!.startsWith('WARN')
        ? 'warn'
        : 'error';
  const glog = /^([IWEF])\d{4} /.exec(s);
  if (glog) return glog[1] === 'I' ? 'info' : glog[1] === 'W' ? 'warn' : 'error';
  return 'warn';
}

export interface LogSink {
  info(msg: string): void;
  warn(msg: string): void;
}

/**
 * Emscripten's print / printErr for MediaPipe: each line to `sink` (the console), marked as MediaPipe's.
 * Information goes to info; warnings and the library's own errors to warn, named as the library's, so
 * console.error stays the app's.
 */
export function libraryLog(sink: LogSink = console): {
  print: (text: string) => void;
  printErr: (text: string) => void;
} {
  const route = (text: string, fallback: LibraryLevel): void => {
    for (const line of String(text).split('\n')) {
      if (!line.trim()) continue;
      const level = fallback === 'info' ? 'info' : libraryLevel(line);
      if (level === 'info') sink.info(`${LIBRARY_PREFIX} ${line}`);
      else if (level === 'warn') sink.warn(`${LIBRARY_PREFIX} ${line}`);
      else sink.warn(`${LIBRARY_PREFIX} error (the library's, not the app's): ${line}`);
    }
  };
  return { print: (text) => route(text, 'info'), printErr: (text) => route(text, 'warn') };
}

/** glog's header: severity letter, date, time, thread ("W0000 00:00:1734512345.678901    1234 "). */
const GLOG_HEADER = /^[IWEF]\d{4} \d\d:\d\d:[\d.]+ +\d+ /;

/**
 * MediaPipe's JavaScript also hands a few glog lines to console.warn itself, past the print / printErr
 * hooks (its GL context note, the pose graph's feedback-tensor note, the ROI projection note at
 * start-up). In the live worker, which runs MediaPipe alone, a one-string console.warn with glog's header
 * is therefore the library's: it is routed through libraryLog, marked and at the level it states. Every
 * other call goes to console.warn unchanged. Returns a function that puts console.warn back.
 */
export function markLibraryWarnings(
  target: { warn: (...args: unknown[]) => void; info: (...args: unknown[]) => void } = console,
): () => void {
  const warn = target.warn;
  const log = libraryLog({ info: (m) => target.info(m), warn: (m) => warn.call(target, m) });
  target.warn = (...args: unknown[]): void => {
    const [first] = args;
    if (args.length === 1 && typeof first === 'string' && GLOG_HEADER.test(first)) log.printErr(first);
    else warn.apply(target, args);
  };
  return () => {
    target.warn = warn;
  };
}
