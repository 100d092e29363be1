import type { DocumentStore } from './DocumentStore';
import type { EditorState } from '../EditorState';
import { placeKeyAhead, placeKeyAt, placeKeyNearby, type KeyPlacement } from './keyPlacement';
import { TIME_STEP } from './StudioDocument';

/** Key edits that also move the selection (the new key becomes selected, a deleted one lets go). */
export class KeyCommands {
  constructor(private readonly store: DocumentStore, private readonly editor: EditorState) {}

  private get keys() {
    return this.store.document.track.keys;
  }

  /** A key at a clicked ground point, resting `height` above it. */
  addAt(x: number, z: number, height: number): boolean {
    return this.add(placeKeyAt(this.keys, this.editor.selected, x, z, height));
  }

  /** A key next to the selected (or last) key. */
  addNearby(): boolean {
    return this.add(placeKeyNearby(this.keys, this.editor.selected));
  }

  duplicateSelected(): boolean {
    const i = this.editor.selected;
    return i !== null && this.add(placeKeyAhead(this.keys, i));
  }

  deleteSelected(): boolean {
    const i = this.editor.selected;
    if (i === null || !this.store.apply({ type: 'deleteKey', index: i })) return false;
    this.editor.set({ selected: null });
    return true;
  }

  /** Every key at the lecture's sample program's times, t = 1, 2, …, n, as one edit. */
  retimeToLecture(): boolean {
    return this.store.apply({ type: 'setKeyTimes', times: this.keys.map((_, i) => (i + 1) * TIME_STEP) });
  }

  select(index: number | null): void {
    this.editor.set({ selected: index !== null && index >= 0 && index < this.keys.length ? index : null });
  }

  /** Selects the key `delta` away from the selected one (from either end when none is). */
  selectRelative(delta: number): void {
    const n = this.keys.length;
    const i = this.editor.selected;
    const next = i === null ? (delta > 0 ? 0 : n - 1) : Math.min(n - 1, Math.max(0, i + delta));
    this.select(next);
  }

  /** Drops a selection that no longer names a key (after an edit from anywhere). */
  keepSelectionValid(): void {
    const i = this.editor.selected;
    if (i !== null && i >= this.keys.length) this.editor.set({ selected: null });
  }

  private add(p: KeyPlacement): boolean {
    if (!this.store.apply({ type: 'addKey', position: p.position, rotation: p.rotation, after: p.after })) return false;
    this.editor.set({ selected: p.after + 1 });
    return true;
  }
}
