import { LazyChunk } from '../core/LazyChunk';
import type { Track } from '../core/types';
import type { EditorFields } from '../state/EditorState';
import type { GizmoHandlers, KeyGizmo } from './KeyGizmo';
import { KeyPicker, type PickHandlers } from './KeyPicker';
import type { StudioScene } from './StudioScene';

export type KeyToolHandlers = GizmoHandlers & PickHandlers;

/**
 * The editor's hands on the scene: the gizmo on the selected key and the picker for clicks. Composed onto
 * a StudioScene by the editor only, so the embedded player never loads three's TransformControls; the
 * editor fetches the gizmo's code after its first frame (or at the first selection, if that comes first).
 */
export class KeyTools {
  readonly picker: KeyPicker;
  private readonly gizmo: LazyChunk<KeyGizmo>;
  private shown: { track: Track; editor: EditorFields } | null = null;

  constructor(
    private readonly scene: StudioScene,
    handlers: KeyToolHandlers,
    /** The gizmo's code could not be fetched (offline before it was cached); the next selection tries again. */
    onLoadFailed: (error: unknown) => void,
  ) {
    this.picker = new KeyPicker(scene.stage, scene.markers, () => this.gizmo.loaded?.busy ?? false, () => scene.modelRestingHeight, handlers);
    this.gizmo = new LazyChunk(() => import('./KeyGizmo').then(({ KeyGizmo }) => {
      const gizmo = new KeyGizmo(scene.stage, handlers);
      gizmo.controls.addEventListener('change', () => scene.stage.invalidate());
      return gizmo;
    }), onLoadFailed);
  }

  /** Fetches and builds the gizmo (once); resolves when it stands on the shown selection, or after a refusal. */
  async load(): Promise<void> {
    if ((await this.gizmo.load()) && this.shown) this.show(this.shown.track, this.shown.editor);
  }

  /** Puts the gizmo on the selected key of `track` in the editor's mode, space and snap. */
  show(track: Track, editor: EditorFields): void {
    this.shown = { track, editor };
    const selected = editor.selected !== null && editor.selected < track.keys.length ? editor.selected : null;
    this.picker.setKeys(track.keys);
    const gizmo = this.gizmo.loaded;
    if (!gizmo) {
      if (selected !== null) void this.load();
      return;
    }
    gizmo.setMode(editor.gizmoMode);
    gizmo.setSpace(editor.gizmoSpace);
    gizmo.setSnap(editor.snap);
    gizmo.attach(selected, selected !== null ? track.keys[selected] : null);
    this.scene.stage.invalidate();
  }

  /** The translate arrow head of `axis` on screen, or null (no selection, rotating, or the gizmo not loaded yet). */
  translateHandleScreenPosition(axis: 'X' | 'Y' | 'Z'): { x: number; y: number } | null {
    return this.gizmo.loaded?.translateHandleScreenPosition(axis) ?? null;
  }
}
