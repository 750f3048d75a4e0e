import { describe, expect, it } from 'vitest';
import { endsStroke, labelCommand, type KeyPress } from '../../../../src/app/label/label-keys.js';

const key = (code: string, mods: Partial<KeyPress> = {}): KeyPress => ({
  code,
  ctrlKey: false,
  metaKey: false,
  altKey: false,
  shiftKey: false,
  repeat: false,
  ...mods,
});

describe('label mode keys', () => {
  it('undo with Ctrl/Cmd+Z, redo with Ctrl+Shift+Z or Ctrl+Y; other shortcuts are left alone', () => {
    expect(labelCommand(key('KeyZ', { ctrlKey: true }))).toEqual({ kind: 'undo' });
    expect(labelCommand(key('KeyZ', { metaKey: true }))).toEqual({ kind: 'undo' });
    expect(labelCommand(key('KeyZ', { ctrlKey: true, shiftKey: true }))).toEqual({ kind: 'redo' });
    expect(labelCommand(key('KeyY', { ctrlKey: true }))).toEqual({ kind: 'redo' });
    expect(labelCommand(key('KeyZ', { ctrlKey: true, altKey: true }))).toBeNull();
    expect(labelCommand(key('KeyL', { ctrlKey: true }))).toBeNull();
    expect(labelCommand(key('KeyZ'))).toBeNull();
  });

  it('steps one frame with D/F, ten with Shift', () => {
    expect(labelCommand(key('KeyD'))).toEqual({ kind: 'step', frames: -1 });
    expect(labelCommand(key('KeyF'))).toEqual({ kind: 'step', frames: 1 });
    expect(labelCommand(key('KeyD', { shiftKey: true }))).toEqual({ kind: 'step', frames: -10 });
    expect(labelCommand(key('KeyF', { shiftKey: true }))).toEqual({ kind: 'step', frames: 10 });
  });

  it('paints with L, erases with E, and keeps their repeats (which start nothing)', () => {
    expect(labelCommand(key('KeyL'))).toEqual({ kind: 'paint', erase: false, repeat: false });
    expect(labelCommand(key('KeyE', { repeat: true }))).toEqual({ kind: 'paint', erase: true, repeat: true });
    expect(endsStroke('KeyL')).toBe(true);
    expect(endsStroke('KeyE')).toBe(true);
    expect(endsStroke('KeyD')).toBe(false);
  });

  it('maps 1-6 to the body parts in order, and N, Delete, Backspace, [ ]', () => {
    expect(['Digit1', 'Digit2', 'Digit3', 'Digit4', 'Digit5', 'Digit6'].map((c) => labelCommand(key(c)))).toEqual(
      ['head', 'torso', 'left_arm', 'right_arm', 'left_leg', 'right_leg'].map((part) => ({ kind: 'part', part })),
    );
    expect(labelCommand(key('Digit7'))).toBeNull();
    expect(labelCommand(key('KeyN'))).toEqual({ kind: 'note' });
    expect(labelCommand(key('Delete'))).toEqual({ kind: 'remove' });
    expect(labelCommand(key('Backspace'))).toEqual({ kind: 'remove' });
    expect(labelCommand(key('BracketLeft'))).toEqual({ kind: 'jump', dir: -1 });
    expect(labelCommand(key('BracketRight'))).toEqual({ kind: 'jump', dir: 1 });
  });

  it("leaves Alt combinations and the shell's keys to the shell", () => {
    expect(labelCommand(key('KeyL', { altKey: true }))).toBeNull();
    expect(labelCommand(key('Digit1', { altKey: true }))).toBeNull();
    expect(labelCommand(key('Space'))).toBeNull();
    expect(labelCommand(key('ArrowLeft'))).toBeNull();
  });
});
