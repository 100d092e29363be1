// Retiming keys of documents the format allows but the editor never makes: keys closer than MIN_KEY_GAP,
// and times before 0. Dragging must never reorder keys (a refusal on every move), nor jump a key away, nor bring
// keys closer than the smallest gap the core takes.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Key } from '../../web/core/types';
import { timeRange } from '../../web/state/document/applyEdit';
import { defaultDocument, MIN_KEY_GAP } from '../../web/state/document/StudioDocument';
import { SMALLEST_KEY_GAP } from '../../web/core/trackLimits';
import { toSavedDocument } from '../../web/state/persistence/documentIo';
import { MAX_MAGNITUDE, parseDocument } from '../../web/state/persistence/documentSchema';
import { refusalMessage } from '../../web/ui/messages';
import { Localizer } from '../../web/ui/strings';
import type { DocumentModel } from '../../web/app/DocumentModel';
import { newStore } from '../support/newStore';

const at = (...times: number[]): Key[] => times.map((time) => ({ time, position: [time, 0, 0], rotation: [0, 0, 0, 1] }));

function storeWith(keys: Key[]): { store: DocumentModel; refusals: unknown[] } {
  const doc = defaultDocument();
  const store = newStore({ ...doc, track: { ...doc.track, keys } });
  const refusals: unknown[] = [];
  store.onRefused(({ error }) => refusals.push(error));
  return { store, refusals };
}

const times = (store: DocumentModel) => store.document.track.keys.map((k) => k.time);

describe('timeRange', () => {
  it('is MIN_KEY_GAP inside the neighbours, from 0 up to the format\'s limit, for keys the editor made', () => {
    expect(timeRange(at(1, 2, 3), 1)).toEqual({ min: 1 + MIN_KEY_GAP, max: 3 - MIN_KEY_GAP });
    expect(timeRange(at(1, 2, 3), 0)).toEqual({ min: 0, max: 2 - MIN_KEY_GAP });
    expect(timeRange(at(1, 2, 3), 2)).toEqual({ min: 2 + MIN_KEY_GAP, max: MAX_MAGNITUDE });
  });

  it('always contains the key\'s own time, even between keys closer than MIN_KEY_GAP or before 0', () => {
    for (const [keys, i] of [[at(1, 1.01, 1.02), 1], [at(1, 1.01, 3), 1], [at(-3, -2.99), 0], [at(-3, -2.99), 1], [at(-1e6, 1e6), 0]] as const) {
      const { min, max } = timeRange(keys, i);
      expect(min).toBeLessThanOrEqual(keys[i].time);
      expect(max).toBeGreaterThanOrEqual(keys[i].time);
      if (i > 0) expect(min).toBeGreaterThan(keys[i - 1].time);
      if (i < keys.length - 1) expect(max).toBeLessThan(keys[i + 1].time);
    }
  });
});

describe('dragging a key of an opened document', () => {
  it('between keys 10 ms apart keeps every key in order, and refuses nothing', () => {
    const { store, refusals } = storeWith(at(1, 1.01, 1.02, 2));
    for (const time of [0, 0.5, 1.015, 1.5, 3]) store.preview({ type: 'retimeKey', index: 1, time, clamp: true });
    store.commit();
    expect(refusals).toEqual([]);
    expect(times(store)).toEqual([1, 1.01, 1.02, 2]); // it cannot come closer to either neighbour
    store.preview({ type: 'retimeKey', index: 2, time: 1.5, clamp: true }); // away from key 2: allowed
    store.commit();
    expect(times(store)).toEqual([1, 1.01, 1.5, 2]);
  });

  it('before 0 moves freely (the timeline bounds the drag) and never jumps to 0', () => {
    const { store, refusals } = storeWith(at(-2, -1, 0.5));
    store.preview({ type: 'retimeKey', index: 0, time: -1.5, clamp: true });
    expect(times(store)).toEqual([-1.5, -1, 0.5]);
    store.preview({ type: 'retimeKey', index: 0, time: -2, clamp: true });
    store.commit();
    expect(times(store)).toEqual([-2, -1, 0.5]);
    store.preview({ type: 'retimeKey', index: 1, time: -3, clamp: true }); // not past key 1
    store.commit();
    expect(times(store)).toEqual([-2, -1.95, 0.5]);
    expect(refusals).toEqual([]);
  });

  it('types a time for the first key: not before 0, or before its own time when it already is', () => {
    const { store, refusals } = storeWith(at(-2, -1));
    expect(store.apply({ type: 'retimeKey', index: 0, time: -1.5, clamp: false })).toBe(true);
    expect(store.apply({ type: 'retimeKey', index: 0, time: -3, clamp: false })).toBe(false);
    expect(refusals[0]).toMatchObject({ reason: 'timeCollision', params: { key: 1, min: -1.5 } });
  });

  it('types a time between keys at the smallest gap: refused, naming the key and its true bounds, not its neighbours\' times', () => {
    const { store, refusals } = storeWith(at(1, 1.000001, 1.000002, 2));
    expect(store.apply({ type: 'retimeKey', index: 1, time: 1.0000005, clamp: false })).toBe(false);
    expect(store.apply({ type: 'retimeKey', index: 2, time: 1.0000015, clamp: false })).toBe(false);
    expect(refusals[0]).toMatchObject({ reason: 'timeCollision', params: { key: 2, min: 1.000001, max: 1.000001 } });
    expect(refusals[1]).toMatchObject({ reason: 'timeCollision', params: { key: 3, min: 1.000002, max: 1.95 } });
    expect(refusalMessage(new Localizer('en'), refusals[0])).toBe('Key 2 must stay between its neighbours (1.000001–1.000001 s). Its time was not changed.');
    expect(times(store)).toEqual([1, 1.000001, 1.000002, 2]);
  });

  it('never brings keys closer than the smallest gap, dragged or typed, at any time up to the format\'s limit', () => {
    const start = fc.constantFrom(-MAX_MAGNITUDE, -1, 0, 1, MAX_MAGNITUDE - 1);
    const gaps = fc.array(fc.constantFrom(SMALLEST_KEY_GAP, 2e-6, 0.01, 0.05, 0.3), { minLength: 2, maxLength: 5 });
    const moves = fc.array(fc.record({ index: fc.nat(5), time: fc.double({ min: -2, max: 2, noNaN: true }), clamp: fc.boolean() }), { maxLength: 8 });
    fc.assert(fc.property(start, gaps, moves, (t0, steps, edits) => {
      const keys = steps.reduce((ks, gap) => [...ks, ks[ks.length - 1] + gap], [t0]).filter((t) => t <= MAX_MAGNITUDE);
      fc.pre(parseDocument(toSavedDocument({ ...defaultDocument(), track: { ...defaultDocument().track, keys: at(...keys) } })).ok);
      const { store, refusals } = storeWith(at(...keys));
      for (const { index, time, clamp } of edits) {
        const i = index % keys.length;
        const edit = { type: 'retimeKey', index: i, time: store.document.track.keys[i].time + time * (1e-6 + Math.abs(time)), clamp } as const;
        const refused = refusals.length;
        if (clamp) store.preview(edit);
        else store.apply(edit);
        store.commit();
        if (clamp) expect(refusals.length, 'a drag is clamped, never refused').toBe(refused);
        expect(parseDocument(toSavedDocument(store.document)).ok).toBe(true);
      }
    }), { numRuns: 300 });
  });

  it('types a time: refused outside the range with its bounds, within the format\'s limit at the end', () => {
    const { store, refusals } = storeWith(at(1, 2, 3));
    expect(store.apply({ type: 'retimeKey', index: 2, time: 2e6, clamp: false })).toBe(false);
    expect(refusals[0]).toMatchObject({ reason: 'timeCollision', params: { key: 3, min: 2.05, max: MAX_MAGNITUDE } });
    expect(store.apply({ type: 'retimeKey', index: 2, time: 1e6, clamp: false })).toBe(true);
  });
});
