import { PART_NAMES, type PartName } from '../../core/index.js';
import type { AppStore } from '../app-state.js';
import { isTextEntry } from '../dom.js';

/**
 * Label mode's keys (the controller; Space and the arrows are the shell's):
 *   D/F one frame (Shift: ten), hold L to mark the frames the playhead passes, hold E to erase them,
 *   1-6 toggle a body part, N the note, Delete removes the range under the playhead,
 *   [ ] jump between range edges, Ctrl+Z undo, Ctrl+Shift+Z (or Ctrl+Y) redo.
 * Which key means what is a pure function (labelCommand), unit-tested in Node.
 */
export type LabelCommand =
  | { kind: 'undo' }
  | { kind: 'redo' }
  | { kind: 'step'; frames: number }
  /** A held key repeats: only its first press starts a stroke, but every repeat is still label mode's. */
  | { kind: 'paint'; erase: boolean; repeat: boolean }
  | { kind: 'note' }
  | { kind: 'remove' }
  | { kind: 'jump'; dir: -1 | 1 }
  | { kind: 'part'; part: PartName };

/** The fields of a KeyboardEvent the map reads. */
export interface KeyPress {
  code: string;
  ctrlKey: boolean;
  metaKey: boolean;
  altKey: boolean;
  shiftKey: boolean;
  repeat: boolean;
}

const PART_KEYS = ['Digit1', 'Digit2', 'Digit3', 'Digit4', 'Digit5', 'Digit6'];

/** The command a key press means in label mode; null leaves the key to the shell. */
export function labelCommand(e: KeyPress): LabelCommand | null {
  if (e.ctrlKey || e.metaKey) {
    if (e.altKey) return null;
    if (e.code === 'KeyZ' || e.code === 'KeyY') return { kind: e.code === 'KeyY' || e.shiftKey ? 'redo' : 'undo' };
    return null;
  }
  if (e.altKey) return null;
  switch (e.code) {
    case 'KeyD':
    case 'KeyF':
      return { kind: 'step', frames: (e.code === 'KeyD' ? -1 : 1) * (e.shiftKey ? 10 : 1) };
    case 'KeyL':
    case 'KeyE':
      return { kind: 'paint', erase: e.code === 'KeyE', repeat: e.repeat };
    case 'KeyN':
      return { kind: 'note' };
    case 'Delete':
    case 'Backspace':
      return { kind: 'remove' };
    case 'BracketLeft':
    case 'BracketRight':
      return { kind: 'jump', dir: e.code === 'BracketLeft' ? -1 : 1 };
  }
  const part = PART_KEYS.indexOf(e.code);
  return part >= 0 ? { kind: 'part', part: PART_NAMES[part]! } : null;
}

/** Releasing a paint key ends the stroke. */
export function endsStroke(code: string): boolean {
  return code === 'KeyL' || code === 'KeyE';
}

/** What the keys act on (label mode, without exposing its internals). */
export interface LabelKeyTarget {
  /** Label mode is on and the current recording's labels are open. */
  active(): boolean;
  painting(): boolean;
  undo(): void;
  redo(): void;
  startPaint(erase: boolean): void;
  endPaint(): void;
  focusNote(): void;
  removeHere(): void;
  jump(dir: -1 | 1): void;
  togglePart(part: PartName): void;
}

/** Routes the shell's key presses, and the releases and focus loss that end a stroke, to label mode. */
export function bindLabelKeys(store: AppStore, target: LabelKeyTarget): void {
  store.addKeyHandler((e) => {
    if (!target.active() || isTextEntry(e.target)) return false;
    // A modal dialog (the evaluation view) has the keyboard.
    if (document.querySelector('dialog[open]')) return false;
    const cmd = labelCommand(e);
    if (!cmd) return false;
    switch (cmd.kind) {
      case 'undo':
      case 'redo':
        target.endPaint();
        if (cmd.kind === 'redo') target.redo();
        else target.undo();
        break;
      case 'step':
        store.step(cmd.frames);
        break;
      case 'paint':
        if (!cmd.repeat && !target.painting()) target.startPaint(cmd.erase);
        break;
      case 'note':
        target.focusNote();
        break;
      case 'remove':
        target.removeHere();
        break;
      case 'jump':
        target.jump(cmd.dir);
        break;
      case 'part':
        target.togglePart(cmd.part);
        break;
    }
    return true;
  });
  window.addEventListener('keyup', (e) => {
    if (target.painting() && endsStroke(e.code)) target.endPaint();
  });
  // A held key never gets its keyup when the window loses focus: end the stroke there.
  window.addEventListener('blur', () => target.endPaint());
}
