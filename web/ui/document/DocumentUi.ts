import type { Object3D } from 'three';
import type { Stage } from '../../scene/Stage';
import type { DocumentStore } from '../../state/document/DocumentStore';
import type { Playback } from '../../state/Playback';
import type { SlotStorage } from '../../state/persistence/SlotStorage';
import type { StartDocument } from '../../state/persistence/startDocument';
import type { TabMemory } from '../../state/persistence/TabMemory';
import type { UndoHistory } from '../../state/document/UndoHistory';
import { createBuiltinModel } from '../../scene/builtinModels';
import { DocumentFilePicker } from './DocumentFileIo';
import { DocumentSession } from './DocumentSession';
import { DocumentShortcuts } from './DocumentShortcuts';
import { DocumentTools, type DocumentToolActions } from './DocumentTools';
import { EmbedDialog } from './EmbedDialog';
import { ShareDialog } from './ShareDialog';
import { SlotBanner } from './SlotBanner';
import type { Localizer } from '../strings';
import type { Toast } from '../Toast';

export interface DocumentUiParts {
  readonly app: HTMLElement;
  readonly overlay: HTMLElement;
  /** The toolbar's root: the document tools are its last group (on a wrapped second row, clear of the method badge). */
  readonly toolbar: HTMLElement;
  readonly store: DocumentStore;
  readonly history: UndoHistory;
  readonly playback: Playback;
  readonly stage: Stage;
  readonly toast: Toast;
  readonly localizer: Localizer;
  readonly storage: SlotStorage;
  readonly tab: TabMemory;
  readonly start: StartDocument;
  /** Shows a model (already fitted) in the scene. */
  readonly showModel: (model: Object3D) => void;
  readonly startTime: () => number;
  /** True while another modal (the help) has the keyboard. */
  readonly modal: () => boolean;
}

/** The editor's document features, wired: undo/redo, save/open a file, share, embed, autosave, the way back. */
export class DocumentUi {
  readonly session: DocumentSession;
  readonly actions: DocumentToolActions;

  constructor(p: DocumentUiParts) {
    this.session = new DocumentSession({
      store: p.store, history: p.history, playback: p.playback, stage: p.stage, toast: p.toast,
      localizer: p.localizer, storage: p.storage, tab: p.tab, startTime: p.startTime,
      showBuiltinModel: (name) => {
        const model = createBuiltinModel(name);
        if (model) p.showModel(model);
        return model !== null;
      },
    }, p.start);
    const share = new ShareDialog(p.app, p.localizer);
    const embed = new EmbedDialog(p.app, p.localizer);
    const files = new DocumentFilePicker(p.app, (file) => void this.session.openFile(file));
    this.actions = {
      undo: () => p.history.undo(),
      redo: () => p.history.redo(),
      save: () => this.session.saveFile(),
      open: () => files.open(),
      share: () => void share.open({ url: this.session.shareUrl(), modelLeftOut: this.session.modelLeftOut }),
      embed: () => embed.open((menu) => this.session.embedUrl(menu)),
    };
    const tools = new DocumentTools(p.localizer, this.actions);
    p.toolbar.append(tools.root);
    const showHistory = () => tools.setHistory(p.history.canUndo, p.history.canRedo);
    p.history.subscribe(showHistory);
    showHistory();
    new DocumentShortcuts(this.actions, () => p.modal() || share.isOpen || embed.isOpen);
    const banner = new SlotBanner(p.overlay, p.localizer, () => this.session.backToMine());
    const showBanner = () => banner.setShown(this.session.canGoBack);
    this.session.onSlotChanged(showBanner);
    showBanner();
  }
}
