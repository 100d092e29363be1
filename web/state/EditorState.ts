import { Emitter } from './Emitter';

export type GizmoMode = 'translate' | 'rotate';
export type GizmoSpace = 'local' | 'world';

/** What the editor is doing, beside the document (not saved, not undone). */
export interface EditorFields {
  /** Index of the selected key, or null. */
  readonly selected: number | null;
  readonly gizmoMode: GizmoMode;
  readonly gizmoSpace: GizmoSpace;
  readonly snap: boolean;
}

export const DEFAULT_EDITOR_FIELDS: EditorFields = { selected: null, gizmoMode: 'translate', gizmoSpace: 'world', snap: false };

/** The editor's session state, with change notification. */
export class EditorState {
  private fields: EditorFields = DEFAULT_EDITOR_FIELDS;
  private readonly changes = new Emitter<EditorFields>();

  get value(): EditorFields {
    return this.fields;
  }

  get selected(): number | null {
    return this.fields.selected;
  }

  set(patch: Partial<EditorFields>): void {
    const next = { ...this.fields, ...patch };
    const changed = (Object.keys(next) as (keyof EditorFields)[]).some((k) => next[k] !== this.fields[k]);
    if (!changed) return;
    this.fields = next;
    this.changes.emit(next);
  }

  subscribe(listener: (fields: EditorFields) => void): () => void {
    return this.changes.on(listener);
  }
}
