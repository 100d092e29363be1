// "Keys at t = 1, 2, …, n": every key retimed to the lecture's sample program's times as one edit, one undo step.
import { describe, expect, it } from 'vitest';
import type { Key } from '../../web/core/types';
import { EditorState } from '../../web/state/EditorState';
import { EditRefused } from '../../web/state/document/EditRefused';
import { KeyCommands } from '../../web/state/document/KeyCommands';
import { defaultDocument } from '../../web/state/document/StudioDocument';
import { UndoHistory } from '../../web/state/document/UndoHistory';
import { UnsavableDocument } from '../../web/state/persistence/savableDocument';
import type { DocumentModel } from '../../web/app/DocumentModel';
import { newStore } from '../support/newStore';

const at = (...times: number[]): Key[] => times.map((time, i) => ({ time, position: [i, 0, 0], rotation: [0, 0, 0, 1] }));

function setup(keys: Key[]): { store: DocumentModel; history: UndoHistory; commands: KeyCommands; refusals: unknown[]; changes: number[] } {
  const doc = defaultDocument();
  const store = newStore({ ...doc, track: { ...doc.track, keys } });
  const history = new UndoHistory(store);
  const refusals: unknown[] = [];
  const changes: number[] = [];
  store.onRefused(({ error }) => refusals.push(error));
  store.subscribe(() => changes.push(changes.length));
  return { store, history, commands: new KeyCommands(store, new EditorState()), refusals, changes };
}

const times = (store: DocumentModel) => store.document.track.keys.map((k) => k.time);

describe('keys at t = 1, 2, …, n', () => {
  it('retimes every key in one change, keeping positions and rotations', () => {
    const { store, commands, changes, refusals } = setup(at(0.5, 0.8, 2.25, 7, 7.5));
    const before = store.document.track.keys;
    expect(commands.retimeToLecture()).toBe(true);
    expect(times(store)).toEqual([1, 2, 3, 4, 5]);
    expect(changes).toHaveLength(1);
    expect(refusals).toEqual([]);
    store.document.track.keys.forEach((k, i) => {
      expect(k.position).toEqual(before[i].position);
      expect(k.rotation).toEqual(before[i].rotation);
    });
  });

  it('works where the new times cross the old ones (a key moving past where its neighbour was)', () => {
    const { store, commands } = setup(at(-3, 0.2, 0.3, 10));
    expect(commands.retimeToLecture()).toBe(true);
    expect(times(store)).toEqual([1, 2, 3, 4]);
  });

  it('is one undo step: one undo brings every time back, redo retimes again', () => {
    const { store, history, commands } = setup(at(0.5, 0.8, 2.25, 7));
    commands.retimeToLecture();
    expect(history.undo()).toBe(true);
    expect(times(store)).toEqual([0.5, 0.8, 2.25, 7]);
    expect(history.canUndo).toBe(false);
    expect(history.redo()).toBe(true);
    expect(times(store)).toEqual([1, 2, 3, 4]);
  });

  it('the edit goes through the store\'s checks: wrong count, non-numbers and times out of order are refused', () => {
    const { store, refusals } = setup(at(1, 2, 3));
    expect(store.apply({ type: 'setKeyTimes', times: [1, 2] })).toBe(false);
    expect(store.apply({ type: 'setKeyTimes', times: [1, NaN, 3] })).toBe(false);
    expect(store.apply({ type: 'setKeyTimes', times: [1, 3, 2] })).toBe(false);
    expect(refusals[0]).toBeInstanceOf(EditRefused);
    expect((refusals[1] as EditRefused).reason).toBe('notANumber');
    expect(refusals[2]).toBeInstanceOf(UnsavableDocument);
    expect(times(store)).toEqual([1, 2, 3]);
  });
});
