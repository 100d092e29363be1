import type { Track } from '../core/types';
import type { EditorFields } from '../state/EditorState';
import { KeyGizmo, type GizmoHandlers } from './KeyGizmo';
import { KeyPicker, type PickHandlers } from './KeyPicker';
import type { StudioScene } from './StudioScene';

export type KeyToolHandlers = GizmoHandlers & PickHandlers;

/**
 * The editor's hands on the scene: the gizmo on the selected key and the picker for clicks. Composed onto
 * a StudioScene by the editor only, so the embedded player never loads three's TransformControls.
 */
export class KeyTools {
  readonly gizmo: KeyGizmo;
  readonly picker: KeyPicker;

  constructor(private readonly scene: StudioScene, handlers: KeyToolHandlers) {
    const stage = scene.stage;
    // The gizmo listens to the canvas before the picker, so the picker can tell a gizmo press.
    this.gizmo = new KeyGizmo(stage, handlers);
    this.picker = new KeyPicker(stage, scene.markers, () => this.gizmo.busy, () => scene.modelRestingHeight, handlers);
    this.gizmo.controls.addEventListener('change', () => stage.invalidate());
  }

  /** Puts the gizmo on the selected key of `track` in the editor's mode, space and snap. */
  show(track: Track, editor: EditorFields): void {
    const selected = editor.selected !== null && editor.selected < track.keys.length ? editor.selected : null;
    this.gizmo.setMode(editor.gizmoMode);
    this.gizmo.setSpace(editor.gizmoSpace);
    this.gizmo.setSnap(editor.snap);
    this.gizmo.attach(selected, selected !== null ? track.keys[selected] : null);
    this.picker.setKeys(track.keys);
    this.scene.stage.invalidate();
  }
}
