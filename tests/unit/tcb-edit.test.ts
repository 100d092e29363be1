// The key's TCB values as an edit: clamped to [−1, 1], removed when all 0, and a slider drag (previews, then
// one commit) is one undo step.
import { describe, expect, it } from 'vitest';
import { UndoHistory } from '../../web/state/document/UndoHistory';
import { newStore } from '../support/newStore';

describe('setKeyTcb', () => {
  it('sets the key\'s values, clamped to [−1, 1]; all 0 removes them', () => {
    const store = newStore();
    expect(store.apply({ type: 'setKeyTcb', index: 1, tcb: [0.5, -3, 1] })).toBe(true);
    expect(store.document.track.keys[1].tcb).toEqual([0.5, -1, 1]);
    expect(store.apply({ type: 'setKeyTcb', index: 1, tcb: [0, 0, 0] })).toBe(true);
    expect('tcb' in store.document.track.keys[1]).toBe(false);
  });

  it('refuses a value that is not a number, or a key that is not there', () => {
    const store = newStore();
    expect(store.apply({ type: 'setKeyTcb', index: 1, tcb: [NaN, 0, 0] })).toBe(false);
    expect(store.apply({ type: 'setKeyTcb', index: 99, tcb: [0, 0, 0] })).toBe(false);
  });

  it('a drag of previews and one commit is one undo step', () => {
    const store = newStore();
    const history = new UndoHistory(store);
    const before = store.document;
    for (const tension of [0.1, 0.2, 0.3, 0.4]) expect(store.preview({ type: 'setKeyTcb', index: 0, tcb: [tension, 0, 0] })).toBe(true);
    store.commit();
    expect(store.document.track.keys[0].tcb).toEqual([0.4, 0, 0]);
    expect(history.undo()).toBe(true);
    expect(store.document).toEqual(before);
  });
});
