// The autosave slots and the start decision: a link never overwrites the user's own work, a broken
// link or storage never leaves the user with an empty scene, and storage that refuses is reported, not thrown.
import { describe, expect, it, vi } from 'vitest';
import { Autosave } from '../../web/state/persistence/Autosave';
import { encodeToHash } from '../../web/state/persistence/DocumentCodec';
import type { SavedDocument } from '../../web/state/persistence/savedDocument';
import { chooseStartDocument as chooseWithTab, readStartDocument, recordStart, type StartDocument, type StartInput } from '../../web/state/persistence/startDocument';
import { SlotStorage, slotKey, type Slot, type SlotRead } from '../../web/state/persistence/SlotStorage';
import { defaultDocument } from '../../web/state/document/StudioDocument';
import { TabMemory } from '../../web/state/persistence/TabMemory';
import { toSavedDocument } from '../../web/state/persistence/documentIo';
import { withDocumentHash } from '../../web/state/persistence/AddressBar';

/** A Storage in memory; `quota` bytes at most (then setItem throws as browsers do). */
class MemoryStorage implements Storage {
  private readonly items = new Map<string, string>();
  constructor(private readonly quota = Infinity) {}
  get length(): number { return this.items.size; }
  clear(): void { this.items.clear(); }
  getItem(key: string): string | null { return this.items.get(key) ?? null; }
  key(index: number): string | null { return [...this.items.keys()][index] ?? null; }
  removeItem(key: string): void { this.items.delete(key); }
  setItem(key: string, value: string): void {
    const used = [...this.items].reduce((n, [k, v]) => n + (k === key ? 0 : k.length + v.length), 0);
    if (used + key.length + value.length > this.quota) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    this.items.set(key, value);
  }
}

/** A document that differs from the default in its work (`speed`), so slots can be told apart. */
function work(speed: number, camera?: SavedDocument['camera']): SavedDocument {
  const doc = toSavedDocument(defaultDocument(), camera && { camera });
  return { ...doc, view: { ...doc.view, playbackSpeed: speed } };
}

const ok = (document: SavedDocument): SlotRead => ({ kind: 'ok', document, notes: [] });
const empty: SlotRead = { kind: 'empty' };
const mine = work(1.5);
const shared = work(2.5);
/** A tab without session storage. */
const noTab = new TabMemory(() => null);

describe('SlotStorage', () => {
  it('reads back what it wrote, through the validator', () => {
    const memory = new MemoryStorage();
    const slots = new SlotStorage(() => memory);
    expect(slots.read('mine')).toEqual(empty);
    expect(slots.write('mine', mine)).toBeNull();
    expect(slots.read('mine')).toEqual(ok(mine));
    expect(slots.read('link')).toEqual(empty);
    expect(slots.active).toBe('mine');
    slots.setActive('link');
    expect(slots.active).toBe('link');
  });

  it('refuses damaged text with the reason, keeping the text aside', () => {
    const memory = new MemoryStorage();
    memory.setItem(slotKey('mine'), '{"v":1,"track":{"keys":[]');
    memory.setItem(slotKey('link'), JSON.stringify({ ...mine, v: 7 }));
    const slots = new SlotStorage(() => memory);
    expect(slots.read('mine')).toMatchObject({ kind: 'damaged', error: { reason: 'badFile' } });
    expect(memory.getItem(`${slotKey('mine')}:damaged`)).toBe('{"v":1,"track":{"keys":[]');
    expect(slots.read('link')).toMatchObject({ kind: 'damaged', error: { reason: 'newerVersion', params: { version: 7 } } });
  });

  it('reports full and unavailable storage instead of throwing', () => {
    const full = new SlotStorage(() => new MemoryStorage(100));
    expect(full.write('mine', mine)).toBe('full');
    const blocked = new SlotStorage(() => {
      throw new DOMException('The operation is insecure.', 'SecurityError');
    });
    expect(blocked.write('mine', mine)).toBe('unavailable');
    expect(blocked.read('mine')).toEqual({ kind: 'unavailable' });
    expect(blocked.has('mine')).toBe(false);
    expect(blocked.active).toBe('mine');
    const broken = new SlotStorage(() => ({ getItem: () => { throw new Error('broken'); }, setItem: () => { throw new Error('broken'); } }) as unknown as Storage);
    expect(broken.read('link')).toEqual({ kind: 'unavailable' });
    expect(broken.write('link', mine)).toBe('unavailable');
  });
});

describe('Autosave', () => {
  it('writes once after a burst of changes, and tells about a problem once until writing works again', () => {
    vi.useFakeTimers();
    try {
      const memory = new MemoryStorage();
      const writes = vi.spyOn(memory, 'setItem');
      let current = mine;
      const problems: string[] = [];
      const autosave = new Autosave(new SlotStorage(() => memory), noTab, () => ({ slot: 'mine', document: current }), (p) => problems.push(p));
      for (let i = 0; i < 10; i++) autosave.schedule();
      expect(writes).not.toHaveBeenCalled();
      vi.advanceTimersByTime(1000);
      expect(memory.getItem(slotKey('mine'))).toBe(JSON.stringify(mine));
      expect(writes).toHaveBeenCalledTimes(2); // the document and the active slot

      writes.mockImplementation(() => {
        throw new DOMException('full', 'QuotaExceededError');
      });
      current = shared;
      autosave.saveNow();
      autosave.saveNow();
      expect(problems).toEqual(['full']);
      writes.mockRestore();
      autosave.saveNow();
      expect(autosave.problem).toBeNull();
      expect(memory.getItem(slotKey('mine'))).toBe(JSON.stringify(shared));
    } finally {
      vi.useRealTimers();
    }
  });

  it('flush() writes a pending change at once (the page is going away)', () => {
    const memory = new MemoryStorage();
    const autosave = new Autosave(new SlotStorage(() => memory), noTab, () => ({ slot: 'link', document: shared }), () => {});
    autosave.flush();
    expect(memory.getItem(slotKey('link'))).toBeNull(); // nothing pending, nothing written
    autosave.schedule();
    autosave.flush();
    expect(memory.getItem(slotKey('link'))).toBe(JSON.stringify(shared));
    expect(memory.getItem('keyframe-studio:active')).toBe('link');
  });
});

/** The start of a fresh load (not a reload of this tab), unless `tab` is given. */
const chooseStartDocument = (input: Omit<StartInput, 'tab'> & { tab?: StartInput['tab'] }) => chooseWithTab({ tab: null, ...input });

describe('chooseStartDocument', () => {
  const link = (doc: SavedDocument) => ({ ok: true as const, document: doc, notes: [] });
  const noLink = { ok: false as const, empty: true as const };

  it('opens a new link in the link slot when the user has work of their own, which stays untouched', () => {
    expect(chooseStartDocument({ link: link(shared), mine: ok(mine), linked: empty, active: 'mine' }))
      .toEqual({ document: shared, slot: 'link', openedLink: true, notes: [], problems: [] });
  });

  it('opens a first link as the user\'s own work when they have none yet', () => {
    expect(chooseStartDocument({ link: link(shared), mine: empty, linked: empty, active: 'mine' })).toMatchObject({ slot: 'mine', openedLink: true });
  });

  it('resumes the slot that holds the link\'s work (a reload), whatever the camera', () => {
    const moved = work(2.5, { position: [1, 2, 3], target: [0, 0, 0] });
    expect(chooseStartDocument({ link: link(moved), mine: ok(mine), linked: ok(shared), active: 'mine' }))
      .toEqual({ document: moved, slot: 'link', openedLink: false, notes: [], problems: [] });
    expect(chooseStartDocument({ link: link(mine), mine: ok(mine), linked: ok(shared), active: 'link' })).toMatchObject({ slot: 'mine', openedLink: false });
  });

  it('after a reload takes the tab\'s autosaved copy over its address, which may be a moment older', () => {
    const older = work(2.25);
    expect(chooseStartDocument({ link: link(older), mine: ok(mine), linked: ok(shared), active: 'link', tab: { slot: 'link', saved: true } }))
      .toEqual({ document: shared, slot: 'link', openedLink: false, notes: [], problems: [] });
    // The autosave was refused (storage full): the address is the newest copy, still the tab's own.
    expect(chooseStartDocument({ link: link(older), mine: ok(mine), linked: ok(shared), active: 'link', tab: { slot: 'link', saved: false } }))
      .toEqual({ document: older, slot: 'link', openedLink: false, notes: [], problems: [] });
  });

  it('after a reload right after a move of the view alone, takes the autosaved copy with its camera', () => {
    // The address has the work with the camera before the move (it follows a moment later); the slot has both.
    const before = { ...shared, camera: { position: [9, 9, 9] as [number, number, number], target: [0, 0, 0] as [number, number, number] } };
    expect(chooseStartDocument({ link: link(before), mine: ok(mine), linked: ok(shared), active: 'link', tab: { slot: 'link', saved: true } }))
      .toEqual({ document: shared, slot: 'link', openedLink: false, notes: [], problems: [] });
    // Not written (storage full): the address is the tab's newest copy.
    expect(chooseStartDocument({ link: link(before), mine: ok(mine), linked: ok(shared), active: 'link', tab: { slot: 'link', saved: false } }))
      .toEqual({ document: before, slot: 'link', openedLink: false, notes: [], problems: [] });
  });

  it('opens the user\'s own work after a refused link, and says why', () => {
    const refused = { ok: false as const, error: { reason: 'badLink' as const, path: '', params: { stage: 'checksum' }, message: '' } };
    expect(chooseStartDocument({ link: refused, mine: ok(mine), linked: ok(shared), active: 'link' }))
      .toEqual({ document: mine, slot: 'mine', openedLink: false, notes: [], problems: [{ kind: 'linkRefused', error: refused.error }] });
    expect(chooseStartDocument({ link: refused, mine: empty, linked: empty, active: 'mine' })).toMatchObject({ document: null, slot: 'mine' });
  });

  it('without a link resumes the slot used last, else the other one, else the default', () => {
    expect(chooseStartDocument({ link: noLink, mine: ok(mine), linked: ok(shared), active: 'link' })).toMatchObject({ document: shared, slot: 'link' });
    expect(chooseStartDocument({ link: noLink, mine: ok(mine), linked: ok(shared), active: 'mine' })).toMatchObject({ document: mine, slot: 'mine' });
    expect(chooseStartDocument({ link: noLink, mine: empty, linked: ok(shared), active: 'mine' })).toMatchObject({ document: shared, slot: 'link' });
    expect(chooseStartDocument({ link: noLink, mine: empty, linked: empty, active: 'link' })).toMatchObject({ document: null, slot: 'mine' });
  });

  it('reports damaged slots and unavailable storage', () => {
    const error = { reason: 'badFile' as const, path: '', params: {}, message: '' };
    const start = chooseStartDocument({ link: noLink, mine: { kind: 'damaged', error }, linked: { kind: 'unavailable' }, active: 'mine' });
    expect(start.problems).toEqual([{ kind: 'savedDamaged', slot: 'mine', error }]);
    expect(chooseStartDocument({ link: noLink, mine: { kind: 'unavailable' }, linked: { kind: 'unavailable' }, active: 'mine' }).problems)
      .toEqual([{ kind: 'storageUnavailable' }]);
  });

  it('reads the address and the storage (readStartDocument)', () => {
    const memory = new MemoryStorage();
    const slots = new SlotStorage(() => memory);
    slots.write('mine', mine);
    expect(readStartDocument('', slots, noTab)).toMatchObject({ document: mine, slot: 'mine' });
    expect(readStartDocument(withDocumentHash('#embed=1&x', encodeToHash(shared)), slots, noTab)).toMatchObject({ document: shared, slot: 'link', openedLink: true });
    expect(readStartDocument('#d=AAAA', slots, noTab)).toMatchObject({ document: mine, problems: [{ kind: 'linkRefused' }] });
  });
});

/** One browser: its localStorage, one tab's sessionStorage and the address in that tab. */
class Visits {
  readonly local = new MemoryStorage();
  private readonly session = new MemoryStorage();
  readonly slots = new SlotStorage(() => this.local);
  readonly tab = new TabMemory(() => this.session);
  private address = '';

  /** A new load of `hash` in this tab, or a reload of its address; writes what the session writes at its start. */
  open(hash: string | 'reload'): StartDocument {
    const start = readStartDocument(hash === 'reload' ? this.address : hash, this.slots, this.tab, hash === 'reload');
    const shown = start.document ?? toSavedDocument(defaultDocument());
    this.address = encodeToHash(shown);
    recordStart(this.slots, this.tab, start);
    if (start.openedLink) new Autosave(this.slots, this.tab, () => ({ slot: start.slot, document: shown }), () => {}).saveNow();
    return start;
  }

  /** "Back to my work". */
  back(): void {
    const read = this.slots.read('mine');
    if (read.kind !== 'ok') throw new Error('no work of one\'s own');
    new Autosave(this.slots, this.tab, () => ({ slot: 'mine', document: read.document }), () => {}).saveNow();
    this.address = encodeToHash(read.document);
  }
}

describe('starts in a row: what opens next is what was shown', () => {
  const good = encodeToHash(shared);
  const bad = good.slice(0, 3 + 4 * Math.floor((good.length - 3) / 8));
  const own = encodeToHash(mine);
  const steps = { good, bad, own, plain: '' } as const;
  /** An action, then the document shown and its slot. */
  type Step = readonly [keyof typeof steps | 'back', SavedDocument, Slot];

  /** Takes `sequence` in one browser tab; after each step (and a reload of it) the shown document is the expected one. */
  function expectVisits(visits: Visits, sequence: readonly Step[]): void {
    const taken: string[] = [];
    for (const [action, document, slot] of sequence) {
      taken.push(action);
      if (action === 'back') {
        visits.back();
        continue;
      }
      for (const open of [steps[action], 'reload']) {
        expect(visits.open(open), `${taken.join(' → ')}${open === 'reload' ? ' → reload' : ''}`).toMatchObject({ document, slot });
      }
    }
  }

  const withOwnWork = (): Visits => {
    const visits = new Visits();
    visits.slots.write('mine', mine);
    return visits;
  };

  it('good link → bad link → plain visit: the own work, shown after the bad link', () => {
    expectVisits(withOwnWork(), [['good', shared, 'link'], ['bad', mine, 'mine'], ['plain', mine, 'mine']]);
  });

  it('a link to the own work after a shared one, then a plain visit: the own work', () => {
    expectVisits(withOwnWork(), [['good', shared, 'link'], ['own', mine, 'mine'], ['plain', mine, 'mine']]);
  });

  it('the other orders, with a reload after each step', () => {
    expectVisits(withOwnWork(), [['bad', mine, 'mine'], ['plain', mine, 'mine']]);
    expectVisits(withOwnWork(), [['good', shared, 'link'], ['plain', shared, 'link'], ['bad', mine, 'mine'], ['plain', mine, 'mine']]);
    expectVisits(withOwnWork(), [['bad', mine, 'mine'], ['good', shared, 'link'], ['plain', shared, 'link']]);
    expectVisits(withOwnWork(), [['good', shared, 'link'], ['bad', mine, 'mine'], ['good', shared, 'link'], ['plain', shared, 'link']]);
    expectVisits(withOwnWork(), [['good', shared, 'link'], ['back', mine, 'mine'], ['plain', mine, 'mine'], ['bad', mine, 'mine'], ['plain', mine, 'mine']]);
  });

  it('without work of one\'s own: a first link becomes it, and a bad link then shows it', () => {
    expectVisits(new Visits(), [['good', shared, 'mine'], ['bad', shared, 'mine'], ['plain', shared, 'mine']]);
  });

  it('a bad link with nothing saved shows the default scene, and a reload of it is no shared document', () => {
    const visits = new Visits();
    expect(visits.open(bad)).toMatchObject({ document: null, slot: 'mine', openedLink: false });
    expect(visits.open('reload')).toMatchObject({ slot: 'mine', openedLink: false });
  });

  it('a reload after a bad link works on in the slot the bad link showed, not in the one this tab used before', () => {
    // This tab worked on a shared copy; then both slots came to hold what this version cannot read (a newer format).
    const visits = new Visits();
    visits.tab.write({ slot: 'link', saved: true });
    for (const slot of ['mine', 'link'] as const) visits.local.setItem(slotKey(slot), JSON.stringify({ ...mine, v: 9 }));
    expect(visits.open(bad)).toMatchObject({ document: null, slot: 'mine' });
    const reload = visits.open('reload');
    expect(reload.slot).toBe('mine');
    expect(reload.document).toEqual(toSavedDocument(defaultDocument()));
  });
});

describe('withDocumentHash', () => {
  it('replaces the document parameter and keeps the others', () => {
    expect(withDocumentHash('', '#d=abc')).toBe('d=abc');
    expect(withDocumentHash('#d=old&x=1&y', '#d=new')).toBe('d=new&x=1&y');
    expect(withDocumentHash('#x=1&d=old', '#d=new')).toBe('d=new&x=1');
  });
});
