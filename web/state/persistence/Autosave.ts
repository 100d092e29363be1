import { Debounced } from './Debounced';
import type { SavedDocument } from './savedDocument';
import type { Slot, SlotStorage, StorageProblem } from './SlotStorage';
import type { TabMemory } from './TabMemory';

/** How long autosave waits after the last change (a drag or a burst of keys is one write). */
export const AUTOSAVE_DELAY_MS = 400;

/**
 * Writes the current document to its slot a little after every change. A refused write is
 * reported once per kind of problem (until a write succeeds again), never thrown.
 */
export class Autosave {
  private readonly writer = new Debounced(() => this.write(), AUTOSAVE_DELAY_MS);
  private reported: StorageProblem | null = null;

  constructor(
    private readonly storage: SlotStorage,
    /** What this tab worked on, for a reload. */
    private readonly tab: TabMemory,
    private readonly current: () => { readonly slot: Slot; readonly document: SavedDocument },
    private readonly onProblem: (problem: StorageProblem) => void,
  ) {}

  schedule(): void {
    this.writer.schedule();
  }

  /** Writes a pending change now (before the page goes away, or before switching slots). */
  flush(): void {
    this.writer.flush();
  }

  /** Writes now. */
  saveNow(): void {
    this.writer.cancel();
    this.write();
  }

  /** The problem of the last write, or null when it was written. */
  get problem(): StorageProblem | null {
    return this.reported;
  }

  /** Notes that the user was already told about `problem` (at the start). */
  markReported(problem: StorageProblem): void {
    this.reported = problem;
  }

  private write(): void {
    const { slot, document } = this.current();
    const problem = this.storage.write(slot, document) ?? this.storage.setActive(slot);
    // A reload right after this loads the address as it was: the tab then knows this copy is newer.
    this.tab.write({ slot, saved: problem === null });
    if (problem && problem !== this.reported) this.onProblem(problem);
    this.reported = problem;
  }
}
