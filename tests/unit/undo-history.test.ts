// The undo history over the document store: every kind of edit is one step back and forth, a drag is
// one step, and what changes nothing (a cancelled drag, a refused or idle edit) is no step.
import { describe, expect, it } from 'vitest';
import type { Edit } from '../../web/state/document/Edit';
import { copyDocument, defaultDocument, quatFromYawPitchRoll } from '../../web/state/document/StudioDocument';
import { UndoHistory } from '../../web/state/document/UndoHistory';
import { newStore } from '../support/newStore';


/** One edit of every kind the editor makes. */
const EVERY_KIND: readonly Edit[] = [
  { type: 'addKey', position: [1, 2, 3], rotation: quatFromYawPitchRoll(30), after: 1 },
  { type: 'moveKey', index: 2, position: [0.5, 1.25, -2.125] },
  { type: 'rotateKey', index: 0, rotation: quatFromYawPitchRoll(10, 20, 30) },
  { type: 'retimeKey', index: 3, time: 3.7, clamp: false },
  { type: 'retimeKey', index: 4, time: 9, clamp: true },
  { type: 'deleteKey', index: 1 },
  { type: 'setPositionMethod', method: 'bezier' },
  { type: 'setOrientationMethod', method: 'euler' },
  { type: 'setTangentMode', mode: 'forward-axis' },
  { type: 'setEulerOrder', order: 'ZYX' },
  { type: 'setView', options: { showTrajectory: false, playbackSpeed: 2.5 } },
  { type: 'setView', options: { loop: false } },
];

describe('UndoHistory', () => {
  it('takes every kind of edit back one step at a time, and forward again', () => {
    const store = newStore();
    const history = new UndoHistory(store);
    const states = [copyDocument(store.document)];
    for (const edit of EVERY_KIND) {
      expect(store.apply(edit), edit.type).toBe(true);
      states.push(copyDocument(store.document));
    }
    // Each edit changed something, so each earlier state is a distinct step.
    for (let i = 1; i < states.length; i++) expect(states[i], EVERY_KIND[i - 1].type).not.toEqual(states[i - 1]);
    for (let i = states.length - 2; i >= 0; i--) {
      expect(history.undo()).toBe(true);
      expect(store.document, `after undoing ${EVERY_KIND[i].type}`).toEqual(states[i]);
    }
    expect(history.canUndo).toBe(false);
    expect(history.undo()).toBe(false);
    for (let i = 1; i < states.length; i++) {
      expect(history.redo()).toBe(true);
      expect(store.document, `after redoing ${EVERY_KIND[i - 1].type}`).toEqual(states[i]);
    }
    expect(history.canRedo).toBe(false);
  });

  it('makes one step of a whole drag (previews, then commit)', () => {
    const store = newStore();
    const history = new UndoHistory(store);
    const before = copyDocument(store.document);
    for (let x = 0; x <= 2; x += 0.25) store.preview({ type: 'moveKey', index: 1, position: [x, 2, -1] });
    expect(history.canUndo, 'nothing is a step while dragging').toBe(false);
    store.commit();
    const after = copyDocument(store.document);
    expect(after.track.keys[1].position).toEqual([2, 2, -1]);
    expect(history.undo()).toBe(true);
    expect(store.document).toEqual(before);
    expect(history.canUndo).toBe(false);
    expect(history.redo()).toBe(true);
    expect(store.document).toEqual(after);
  });

  it('makes one step of a timeline drag, however many moves it had', () => {
    const store = newStore();
    const history = new UndoHistory(store);
    store.apply({ type: 'setPositionMethod', method: 'linear' });
    const before = copyDocument(store.document);
    for (const time of [2.1, 2.3, 2.6, 2.9, 3.4]) store.preview({ type: 'retimeKey', index: 1, time, clamp: true });
    store.commit();
    expect(store.document.track.keys[1].time).toBeCloseTo(2.95, 12); // clamped before key 3 at 3
    history.undo();
    expect(store.document).toEqual(before);
    history.undo();
    expect(store.document.track.position).toBe('hermite');
  });

  it('records no step for a cancelled drag, an edit that changes nothing, or a refused edit', () => {
    const store = newStore();
    const history = new UndoHistory(store);
    store.preview({ type: 'moveKey', index: 0, position: [9, 9, 9] });
    store.cancel();
    store.apply({ type: 'setPositionMethod', method: 'hermite' }); // already hermite
    store.apply({ type: 'setView', options: { loop: true } }); // already looping
    expect(store.apply({ type: 'deleteKey', index: 7 })).toBe(false); // no such key
    expect(store.apply({ type: 'retimeKey', index: 1, time: 4, clamp: false })).toBe(false); // past key 3
    expect(history.canUndo).toBe(false);
  });

  it('forgets the redo steps when a new edit is made after an undo', () => {
    const store = newStore();
    const history = new UndoHistory(store);
    store.apply({ type: 'setPositionMethod', method: 'bspline' });
    history.undo();
    expect(history.canRedo).toBe(true);
    store.apply({ type: 'setOrientationMethod', method: 'none' });
    expect(history.canRedo).toBe(false);
    history.undo();
    expect(store.document.track.position).toBe('hermite');
    expect(store.document.track.orientation).toBe('slerp');
  });

  it('does not undo in the middle of a drag', () => {
    const store = newStore();
    const history = new UndoHistory(store);
    store.apply({ type: 'setPositionMethod', method: 'linear' });
    store.preview({ type: 'moveKey', index: 0, position: [1, 1, 1] });
    expect(history.undo()).toBe(false);
    expect(store.previewing).toBe(true);
    store.commit();
    expect(history.undo()).toBe(true);
    expect(store.document.track.keys[0].position).toEqual(defaultDocument().track.keys[0].position.map((x) => Number(x.toPrecision(6))));
  });

  it('keeps at most `limit` steps, dropping the oldest', () => {
    const store = newStore();
    const history = new UndoHistory(store, 3);
    for (const speed of [1.5, 2, 2.5, 3]) store.apply({ type: 'setView', options: { playbackSpeed: speed } });
    let steps = 0;
    while (history.undo()) steps++;
    expect(steps).toBe(3);
    expect(store.document.view.playbackSpeed).toBe(1.5);
  });

  it('tells its listeners when undo or redo become possible, and clear() forgets everything', () => {
    const store = newStore();
    const history = new UndoHistory(store);
    const seen: [boolean, boolean][] = [];
    history.subscribe(() => seen.push([history.canUndo, history.canRedo]));
    store.apply({ type: 'setTangentMode', mode: 'forward-axis' });
    history.undo();
    history.redo();
    history.clear();
    expect(seen).toEqual([[true, false], [false, true], [true, false], [false, false]]);
    store.apply({ type: 'setTangentMode', mode: 'catmull-rom' });
    history.undo();
    expect(store.document.track.tangents).toBe('forward-axis'); // the state at clear(), not before it
  });
});
