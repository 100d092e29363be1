import type { Object3D } from 'three';
import type { StartDocument } from '../../state/persistence/startDocument';
import type { Actions } from '../editor/ActionRegistry';
import type { DocumentActionId } from '../editor/actionTable';
import { documentActions } from './documentActions';
import { DocumentFilePicker } from './DocumentFileIo';
import { DocumentSession, type SessionDeps, type SessionView } from './DocumentSession';
import { DocumentDialogs } from './DocumentDialogs';
import { GltfTools } from '../export/GltfTools';
import type { PoseSource } from '../../interchange/timedSamplers';
import { SlotBanner } from './SlotBanner';
import { errorDetail } from '../../core/errorDetail';

export interface DocumentUiParts extends SessionDeps {
  readonly app: HTMLElement;
  readonly overlay: HTMLElement;
  readonly start: StartDocument;
  /** The model shown now (for the glTF export). */
  readonly currentModel: () => Object3D;
  /** The document's poses from the core, as shown (for the glTF export). */
  readonly pose: PoseSource;
}

/** The editor's document features, wired: undo/redo, save/open a file, share, embed, autosave, the way back. */
export class DocumentUi {
  readonly session: DocumentSession;
  /** For the toolbar and the keys (web/ui/editor/ActionRegistry.ts). */
  readonly actions: Actions<DocumentActionId>;
  private readonly dialogs: DocumentDialogs;
  private readonly gltf: GltfTools;

  constructor(p: DocumentUiParts) {
    this.session = new DocumentSession(p, p.start);
    this.dialogs = new DocumentDialogs(p.app, p.localizer, (error) =>
      p.toast.show(p.localizer.t('dialog.loadFailed', { detail: errorDetail(error) }), 'error'));
    const files = new DocumentFilePicker(p.app, (file) => void this.session.openFile(file));
    this.gltf = new GltfTools({ parent: p.app, localizer: p.localizer, toast: p.toast, track: () => p.store.document.track, model: p.currentModel,
      pose: p.pose,
      replaceTrack: (track) => {
        if (!p.store.apply({ type: 'replaceDocument', document: { ...p.store.document, track } })) return false;
        p.playback.seek(p.startTime());
        return true;
      },
    });
    this.actions = documentActions({ history: p.history, session: this.session, files, dialogs: this.dialogs, gltf: this.gltf });
    const banner = new SlotBanner(p.overlay, p.localizer, () => this.session.backToMine());
    const showBanner = () => banner.setShown(this.session.canGoBack);
    this.session.onSlotChanged(showBanner);
    showBanner();
  }

  /** The 3D view has come (DocumentSession.attach). */
  attach(view: SessionView): void {
    this.session.attach(view);
  }

  /** True while the share or the embed dialog is open (the app's keys wait). */
  get dialogOpen(): boolean {
    return this.dialogs.isOpen || this.gltf.dialogOpen;
  }
}
