import { decodeHash, type LinkResult } from './DocumentCodec';
import type { DocumentError, Note } from './documentReasons';
import type { SavedDocument } from './savedDocument';
import { workKey } from './documentIo';
import type { Slot, SlotRead, SlotStorage } from './SlotStorage';
import { isReturningLoad, type TabMemory, type TabRecord } from './TabMemory';

/** What the app finds when it starts: the link in its address and the two autosaved slots. */
export interface StartInput {
  readonly link: LinkResult;
  readonly mine: SlotRead;
  readonly linked: SlotRead;
  readonly active: Slot;
  /** What this tab worked on before a reload (or going back to it), else null. */
  readonly tab: TabRecord | null;
}

/** Something to tell the user about the start. */
export type StartProblem =
  | { readonly kind: 'linkRefused'; readonly error: DocumentError }
  | { readonly kind: 'savedDamaged'; readonly slot: Slot; readonly error: DocumentError }
  | { readonly kind: 'storageUnavailable' };

/** The document to start with, and where it is autosaved. */
export interface StartDocument {
  /** null: the default document. */
  readonly document: SavedDocument | null;
  readonly slot: Slot;
  /** True when the document came from a link not seen before (the app says so and offers the way back). */
  readonly openedLink: boolean;
  readonly notes: readonly Note[];
  readonly problems: readonly StartProblem[];
}

/** The document of a slot read, or null. */
function documentOf(read: SlotRead): SavedDocument | null {
  return read.kind === 'ok' ? read.document : null;
}

/**
 * Decides the start: a link opens in the slot that already holds its work, else in 'link' (or in
 * 'mine' when the user has no work of their own yet), so it never overwrites the user's work. After
 * a reload the address is the tab's own, maybe a moment older than its autosaved copy: that copy is
 * taken when it was written. Without a usable link the app resumes the slot shown last (recordStart);
 * after a refused link it prefers the user's own work, so they never face an empty scene because of a bad link.
 */
export function chooseStartDocument(input: StartInput): StartDocument {
  const problems: StartProblem[] = slotProblems(input);
  const docs: Record<Slot, SavedDocument | null> = { mine: documentOf(input.mine), link: documentOf(input.linked) };
  const { link } = input;
  if (link.ok) {
    const key = workKey(link.document);
    const same = (['mine', 'link'] as const).find((slot) => docs[slot] !== null && workKey(docs[slot]) === key);
    const { tab } = input;
    // A reload of the tab's own address: its autosaved copy, once written, is newer, the camera too (a move of the
    // view alone leaves the work the same, and the address may not have followed it yet).
    if (tab && (same === undefined || same === tab.slot)) {
      const stored = tab.saved ? docs[tab.slot] : null;
      return stored ? { document: stored, slot: tab.slot, openedLink: false, notes: [], problems } : { document: link.document, slot: tab.slot, openedLink: false, notes: link.notes, problems };
    }
    const slot = same ?? (docs.mine ? 'link' : 'mine');
    return { document: link.document, slot, openedLink: same === undefined, notes: link.notes, problems };
  }
  if (!link.empty) problems.unshift({ kind: 'linkRefused', error: link.error });
  const first: Slot = link.empty ? input.active : 'mine';
  const slot = docs[first] ? first : docs.mine ? 'mine' : docs.link ? 'link' : 'mine';
  const read = slot === 'mine' ? input.mine : input.linked;
  return { document: docs[slot], slot, openedLink: false, notes: read.kind === 'ok' ? read.notes : [], problems };
}

function slotProblems(input: StartInput): StartProblem[] {
  const problems: StartProblem[] = [];
  if (input.mine.kind === 'unavailable') problems.push({ kind: 'storageUnavailable' });
  if (input.mine.kind === 'damaged') problems.push({ kind: 'savedDamaged', slot: 'mine', error: input.mine.error });
  if (input.linked.kind === 'damaged') problems.push({ kind: 'savedDamaged', slot: 'link', error: input.linked.error });
  return problems;
}

/** The start, read from the page's address `hash`, the autosave slots and (after a reload) this tab's memory. */
export function readStartDocument(hash: string, storage: SlotStorage, tab: TabMemory, returning = isReturningLoad()): StartDocument {
  return chooseStartDocument({
    link: decodeHash(hash), mine: storage.read('mine'), linked: storage.read('link'), active: storage.active,
    tab: returning ? tab.read() : null,
  });
}

/**
 * Notes the start in storage, before any edit: the next visit without a link resumes the slot shown
 * (after a refused link, the user's own work, not the shared copy shown before it), and a reload of
 * this tab takes its address, just written with the shown document.
 */
export function recordStart(storage: SlotStorage, tab: TabMemory, start: StartDocument): void {
  storage.setActive(start.slot);
  tab.write({ slot: start.slot, saved: false });
}
