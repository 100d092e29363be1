import type { Object3D } from 'three';
import type { StartDocument } from '../../state/persistence/startDocument';
import { createBuiltinModel } from '../../scene/builtinModels';
import type { Actions } from '../editor/ActionRegistry';
import type { DocumentActionId } from '../editor/actionTable';
import { documentActions } from './documentActions';
import { DocumentFilePicker } from './DocumentFileIo';
import { DocumentSession, type SessionDeps } from './DocumentSession';
import { EmbedDialog } from './EmbedDialog';
import { GltfTools } from '../export/GltfTools';
import { ShareDialog } from './ShareDialog';
import { SlotBanner } from './SlotBanner';

export interface DocumentUiParts extends Omit<SessionDeps, 'showBuiltinModel'> {
  readonly app: HTMLElement;
  readonly overlay: HTMLElement;
  readonly start: StartDocument;
  /** Shows a model (already fitted) in the scene. */
  readonly showModel: (model: Object3D) => void;
  /** The model shown now (for the glTF export). */
  readonly currentModel: () => Object3D;
}

/** The editor's document features, wired: undo/redo, save/open a file, share, embed, autosave, the way back. */
export class DocumentUi {
  readonly session: DocumentSession;
  /** For the toolbar and the keys (web/ui/editor/ActionRegistry.ts). */
  readonly actions: Actions<DocumentActionId>;
  private readonly share: ShareDialog;
  private readonly embed: EmbedDialog;
  private readonly gltf: GltfTools;

  constructor(p: DocumentUiParts) {
    this.session = new DocumentSession({
      ...p,
      showBuiltinModel: (name) => {
        const model = createBuiltinModel(name);
        if (model) p.showModel(model);
        return model !== null;
      },
    }, p.start);
    this.share = new ShareDialog(p.app, p.localizer);
    this.embed = new EmbedDialog(p.app, p.localizer);
    const files = new DocumentFilePicker(p.app, (file) => void this.session.openFile(file));
    this.gltf = new GltfTools({ parent: p.app, localizer: p.localizer, toast: p.toast, track: () => p.store.document.track, model: p.currentModel,
      replaceTrack: (track) => {
        if (!p.store.apply({ type: 'replaceDocument', document: { ...p.store.document, track } })) return false;
        p.playback.seek(p.startTime());
        return true;
      },
    });
    this.actions = documentActions({ history: p.history, session: this.session, files, share: this.share, embed: this.embed, gltf: this.gltf });
    const banner = new SlotBanner(p.overlay, p.localizer, () => this.session.backToMine());
    const showBanner = () => banner.setShown(this.session.canGoBack);
    this.session.onSlotChanged(showBanner);
    showBanner();
  }

  /** True while the share or the embed dialog is open (the app's keys wait). */
  get dialogOpen(): boolean {
    return this.share.isOpen || this.embed.isOpen || this.gltf.dialogOpen;
  }
}
