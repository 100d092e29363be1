import type { Object3D } from 'three';
import type { DocumentModel } from '../../app/DocumentModel';
import { PlayerRuntime } from '../../app/PlayerRuntime';
import type { EditorState } from '../../state/EditorState';
import type { Playback } from '../../state/Playback';
import { createBuiltinModel } from '../../scene/builtinModels';
import { FatPolyline } from '../../scene/FatPolyline';
import type { KeyLabeler } from '../../scene/KeyMarkers';
import { KeyTools, type KeyToolHandlers } from '../../scene/KeyTools';
import type { StudioScene } from '../../scene/StudioScene';
import type { PresentationMode } from './PresentationMode';

export interface EditorSceneParts {
  readonly viewport: HTMLElement;
  readonly store: DocumentModel;
  readonly editor: EditorState;
  readonly playback: Playback;
  readonly labeler: KeyLabeler;
  /** What clicks and gizmo drags in the scene do. */
  readonly handlers: KeyToolHandlers;
  /** The gizmo's code could not be fetched. */
  readonly gizmoLoadFailed: (error: unknown) => void;
  /** The built-in model shown first. */
  readonly model: string;
}

/**
 * The editor's 3D side: the runtime (playhead, scene, frame loop), the key tools and the built-in models. Its own
 * chunk with three.js, the last code of a start to arrive: the editor builds its panels (EditorApp) meanwhile.
 */
export class EditorScene {
  readonly runtime: PlayerRuntime;
  readonly scene: StudioScene;
  readonly tools: KeyTools;

  constructor(p: EditorSceneParts) {
    this.runtime = new PlayerRuntime({ viewport: p.viewport, store: p.store, playback: p.playback, labeler: p.labeler });
    this.scene = this.runtime.scene;
    this.tools = new KeyTools(this.scene, p.handlers, p.gizmoLoadFailed);
    this.scene.setModel(createBuiltinModel(p.model)!);
    // The scene first: the GPU compiles its programs while the rest of the page is wired.
    this.scene.show(p.store.document, p.store.compiled, p.editor.value);
  }

  /** Shows the built-in model `name` (fitted); false when there is none of that name. */
  showBuiltinModel(name: string): boolean {
    const model: Object3D | null = createBuiltinModel(name);
    if (model) this.scene.setModel(model);
    return model !== null;
  }

  /** The stage's colours and the lines' widths follow the theme and presentation mode. */
  followLook(presentation: PresentationMode): void {
    const apply = () => {
      this.scene.stage.setTheme(presentation.theme);
      FatPolyline.setPresenting(presentation.active);
    };
    presentation.onChange(apply);
    apply();
  }
}
