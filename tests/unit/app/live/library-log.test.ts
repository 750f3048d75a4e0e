/* MediaPipe's own log lines: marked as the library's, at their own level, never on console.error. */
import { describe, expect, it } from 'vitest';
import { LIBRARY_PREFIX, libraryLevel, libraryLog, markLibraryWarnings } from '../../../../src/app/live/library-log.js';

// Lines MediaPipe 1.2.3's WASM prints on stderr (Chromium, CPU delegate), and glog's other severities.
const XNNPACK = 'INFO: Created TensorFlow Lite XNNPACK delegate for CPU.';
const GLOG_W =
  'W0000 00:00:1734512345.678901    1234 landmark_projection_calculator.cc:186] Using NORM_RECT without IMAGE_DIMENSIONS is only supported for the square ROI.';
const GLOG_I =
  'I0000 00:00:1734512345.123456    1234 gl_context_webgl.cc:85] Successfully created a WebGL context with major version 3';
const GLOG_E = 'E0000 00:00:1734512345.123456    1234 calculator_graph.cc:900] Something failed';

describe('libraryLevel', () => {
  it('reads the level the line states', () => {
    expect(libraryLevel(XNNPACK)).toBe('info');
    expect(libraryLevel(GLOG_I)).toBe('info');
    expect(libraryLevel(GLOG_W)).toBe('warn');
    expect(libraryLevel('WARNING: Attempting to use a delegate that only supports static-sized tensors')).toBe('warn');
    expect(libraryLevel(GLOG_E)).toBe('error');
    expect(libraryLevel('ERROR: Node number 3 failed to prepare.')).toBe('error');
    expect(libraryLevel('F0000 00:00:1.0 1 x.cc:1] Check failed')).toBe('error');
    expect(libraryLevel('something else')).toBe('warn');
  });
});

describe('libraryLog', () => {
  const sink = (): {
    info: string[];
    warn: string[];
    error: string[];
    s: { info(m: string): void; warn(m: string): void; error(m: string): void };
  } => {
    const info: string[] = [];
    const warn: string[] = [];
    const error: string[] = [];
    return {
      info,
      warn,
      error,
      s: { info: (m) => info.push(m), warn: (m) => warn.push(m), error: (m) => error.push(m) },
    };
  };

  it('logs the XNNPACK line as MediaPipe information, not as an error', () => {
    const k = sink();
    libraryLog(k.s).printErr(XNNPACK);
    expect(k.info).toEqual([`${LIBRARY_PREFIX} ${XNNPACK}`]);
    expect(k.warn).toEqual([]);
    expect(k.error).toEqual([]);
  });

  it('names the library on every line, splits multi-line text, and keeps console.error for the app', () => {
    const k = sink();
    const log = libraryLog(k.s);
    log.printErr(`${GLOG_I}\n${GLOG_W}\n\n`);
    log.printErr(GLOG_E);
    log.print('plain stdout');
    expect(k.info).toEqual([`${LIBRARY_PREFIX} ${GLOG_I}`, `${LIBRARY_PREFIX} plain stdout`]);
    expect(k.warn).toHaveLength(2);
    expect(k.warn[0]).toBe(`${LIBRARY_PREFIX} ${GLOG_W}`);
    expect(k.warn[1]).toContain(LIBRARY_PREFIX);
    expect(k.warn[1]).toContain(GLOG_E);
    expect(k.error).toEqual([]);
  });
});

describe('markLibraryWarnings', () => {
  it('marks the glog lines MediaPipe hands console.warn itself, and leaves every other call alone', () => {
    const warn: unknown[][] = [];
    const info: unknown[][] = [];
    const target = { warn: (...a: unknown[]) => void warn.push(a), info: (...a: unknown[]) => void info.push(a) };
    const restore = markLibraryWarnings(target);
    target.warn(GLOG_W);
    target.warn(GLOG_I);
    target.warn("the app's own warning");
    target.warn(GLOG_W, 'and a second argument');
    expect(warn).toEqual([
      [`${LIBRARY_PREFIX} ${GLOG_W}`],
      ["the app's own warning"],
      [GLOG_W, 'and a second argument'],
    ]);
    // A line that states it is information goes to info, marked.
    expect(info).toEqual([[`${LIBRARY_PREFIX} ${GLOG_I}`]]);
    restore();
    target.warn(GLOG_W);
    expect(warn.at(-1)).toEqual([GLOG_W]);
  });
});
