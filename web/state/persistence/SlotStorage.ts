import { parseDocumentText } from './DocumentCodec';
import type { DocumentError, Note } from './documentReasons';
import type { SavedDocument } from './savedDocument';

/**
 * The autosaved documents in localStorage, in two slots: 'mine', the user's own work, and 'link',
 * the document last opened from a shared link (with the user's edits to it). Opening a link writes
 * only 'link', so it never overwrites the user's own work. Every read goes through the validator.
 * A browser may refuse storage (private mode, blocked site data) or run out of it: then every call
 * reports it and nothing throws.
 */

export type Slot = 'mine' | 'link';

/** Why a document could not be written. */
export type StorageProblem = 'unavailable' | 'full';

export type SlotRead =
  | { readonly kind: 'empty' }
  | { readonly kind: 'ok'; readonly document: SavedDocument; readonly notes: readonly Note[] }
  /** The stored text is not a valid document; it was copied to `${key}:damaged` first. */
  | { readonly kind: 'damaged'; readonly error: DocumentError }
  | { readonly kind: 'unavailable' };

export const STORAGE_PREFIX = 'keyframe-studio:';
const ACTIVE_KEY = `${STORAGE_PREFIX}active`;

/** The localStorage key of `slot`. */
export function slotKey(slot: Slot): string {
  return `${STORAGE_PREFIX}${slot}`;
}

/** The page's localStorage, or null where the browser refuses it (reading the property may throw). */
export function browserStorage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

/** 'full' for a quota error (its name differs between browsers), else 'unavailable'. */
export function storageProblem(error: unknown): StorageProblem {
  const quota = error instanceof DOMException && (error.name === 'QuotaExceededError' || error.name === 'NS_ERROR_DOM_QUOTA_REACHED' || error.code === 22);
  return quota ? 'full' : 'unavailable';
}

export class SlotStorage {
  constructor(private readonly storage: () => Storage | null = browserStorage) {}

  /** The document in `slot`, validated. */
  read(slot: Slot): SlotRead {
    const text = this.get(slotKey(slot));
    if (text === undefined) return { kind: 'unavailable' };
    if (text === null) return { kind: 'empty' };
    const result = parseDocumentText(text);
    if (result.ok) return { kind: 'ok', document: result.document, notes: result.notes };
    // Keep the damaged text aside: the next autosave would overwrite it, and it may still be worth something.
    this.set(`${slotKey(slot)}:damaged`, text);
    return { kind: 'damaged', error: result.error };
  }

  /** Stores `doc` (canonical) in `slot`; returns the problem, or null when it was written. */
  write(slot: Slot, doc: SavedDocument): StorageProblem | null {
    return this.set(slotKey(slot), JSON.stringify(doc));
  }

  /** Whether `slot` holds anything (valid or not). */
  has(slot: Slot): boolean {
    const text = this.get(slotKey(slot));
    return text !== null && text !== undefined;
  }

  /** The slot shown or worked in last ('mine' when unknown). */
  get active(): Slot {
    return this.get(ACTIVE_KEY) === 'link' ? 'link' : 'mine';
  }

  setActive(slot: Slot): StorageProblem | null {
    return this.set(ACTIVE_KEY, slot);
  }

  /** The stored text, null when absent, undefined when storage cannot be read. */
  private get(key: string): string | null | undefined {
    try {
      const storage = this.storage();
      return storage ? storage.getItem(key) : undefined;
    } catch {
      return undefined;
    }
  }

  private set(key: string, value: string): StorageProblem | null {
    try {
      const storage = this.storage();
      if (!storage) return 'unavailable';
      storage.setItem(key, value);
      return null;
    } catch (error) {
      return storageProblem(error);
    }
  }
}
