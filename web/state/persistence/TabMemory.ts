import type { Slot } from './SlotStorage';

/**
 * What this browser tab worked on, in sessionStorage (it survives a reload, and only this tab sees it).
 * A reload loads the address as it was when the reload began, which may lag the last edit by the
 * address bar's delay: the start then knows the address is the tab's own, and which copy is newer.
 */
export interface TabRecord {
  readonly slot: Slot;
  /** Whether the last autosave of that slot was written (then the stored copy is the newest); false before the first, when the address is. */
  readonly saved: boolean;
}

const KEY = 'keyframe-studio:tab';

/** The page's sessionStorage, or null where the browser refuses it. */
function sessionStore(): Storage | null {
  try {
    return window.sessionStorage;
  } catch {
    return null;
  }
}

/** True when this page was loaded by a reload or by going back or forward to it (its address is the tab's own). */
export function isReturningLoad(): boolean {
  const entry = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming | undefined;
  return entry?.type === 'reload' || entry?.type === 'back_forward';
}

export class TabMemory {
  constructor(private readonly storage: () => Storage | null = sessionStore) {}

  read(): TabRecord | null {
    try {
      const record = JSON.parse(this.storage()?.getItem(KEY) ?? 'null') as Partial<TabRecord> | null;
      return record && (record.slot === 'mine' || record.slot === 'link') ? { slot: record.slot, saved: record.saved === true } : null;
    } catch {
      return null;
    }
  }

  write(record: TabRecord): void {
    try {
      this.storage()?.setItem(KEY, JSON.stringify(record));
    } catch {
      // Without session storage a reload right after an edit may show the address's copy: nothing is lost.
    }
  }
}
