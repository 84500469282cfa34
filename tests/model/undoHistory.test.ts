// UndoHistory: one step per settled change, gestures as one step, exact restores, redo cleared by a new change.
import { describe, expect, test } from 'vitest';
import { UndoHistory, type Snapshot } from '../../src/model/undoHistory';

/** A stand-in lab: a value and a mode; restore puts both back. */
function fakeLab(): { state: { value: number; mode: string }; history: UndoHistory; restores: number[] } {
  const state = { value: 0, mode: 'fk' };
  const restores: number[] = [];
  const take = (): Snapshot => {
    const { value, mode } = state;
    return {
      key: `${mode}:${String(value)}`,
      discrete: mode,
      restore: () => {
        restores.push(value);
        state.value = value;
        state.mode = mode;
      },
    };
  };
  return { state, history: new UndoHistory(take), restores };
}

describe('UndoHistory', () => {
  test('a correction is the new settled state, not a step: nothing to undo back to what was corrected', () => {
    const { state, history } = fakeLab();
    state.value = 7;
    history.corrected();
    expect(history.canUndo).toBe(false);
    expect(history.changed(false)).toBe('none');
    // Later steps undo back to the corrected state, not past it.
    state.value = 8;
    expect(history.changed(false)).toBe('step');
    expect(history.undo()).toBe(true);
    expect(state.value).toBe(7);
    expect(history.undo()).toBe(false);
  });

  test('each settled change is one step; undo and redo walk them exactly', () => {
    const { state, history } = fakeLab();
    for (const v of [1, 2, 3]) {
      state.value = v;
      expect(history.changed(false)).toBe('step');
    }
    expect(history.undo()).toBe(true);
    expect(state.value).toBe(2);
    expect(history.undo()).toBe(true);
    expect(history.undo()).toBe(true);
    expect(state.value).toBe(0);
    expect(history.undo()).toBe(false);
    expect(history.redo()).toBe(true);
    expect(history.redo()).toBe(true);
    expect(state.value).toBe(2);
    expect(history.canRedo).toBe(true);
  });

  test('a gesture is one step: changes while busy are not recorded, the end records them together', () => {
    const { state, history } = fakeLab();
    for (const v of [0.1, 0.2, 0.3]) {
      state.value = v;
      expect(history.changed(true)).toBe('none');
    }
    expect(history.changed(false)).toBe('step');
    expect(history.undo()).toBe(true);
    expect(state.value).toBe(0);
  });

  test('no step without a change, and none for what a restore itself changes', () => {
    const { state, history } = fakeLab();
    expect(history.changed(false)).toBe('none');
    state.value = 5;
    history.changed(false);
    history.undo();
    // The restore's own change notification (the lab redraws and reports) is not a new step.
    expect(history.changed(false)).toBe('none');
    expect(history.canRedo).toBe(true);
  });

  test('a mode change is discrete (Back and Forward stop there), a value change is not', () => {
    const { state, history } = fakeLab();
    state.value = 1;
    expect(history.changed(false)).toBe('step');
    state.mode = 'ik';
    expect(history.changed(false)).toBe('discrete');
  });

  test('a new change clears redo; undo first records a change not yet recorded', () => {
    const { state, history } = fakeLab();
    state.value = 1;
    history.changed(false);
    history.undo();
    state.value = 7;
    // Not reported yet (the frame has not run): undo records it, then takes it back.
    expect(history.undo()).toBe(true);
    expect(state.value).toBe(0);
    expect(history.redo()).toBe(true);
    expect(state.value).toBe(7);
    expect(history.redo()).toBe(false);
  });

  test('nothing moves during a gesture', () => {
    const { state, history } = fakeLab();
    state.value = 1;
    history.changed(false);
    expect(history.undo(true)).toBe(false);
    expect(state.value).toBe(1);
  });
});
