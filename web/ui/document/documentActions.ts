import type { UndoHistory } from '../../state/document/UndoHistory';
import type { Action, Actions } from '../editor/ActionRegistry';
import type { DocumentActionId } from '../editor/actionTable';
import type { IconName } from '../icons';
import type { Localizer, StringId } from '../strings';
import type { DocumentSession } from './DocumentSession';
import type { DocumentDialogs } from './DocumentDialogs';

export interface DocumentActionDeps {
  readonly history: UndoHistory;
  readonly session: DocumentSession;
  /** The .json file picker. */
  readonly files: { open(): void };
  /** The share and embed dialogs (their code loads on first use). */
  readonly dialogs: DocumentDialogs;
  /** The glTF export (its dialog loads on first use). */
  readonly gltf: { openExport(): Promise<void>; openMotion(): void };
}

function tool(icon: IconName, label: StringId, perform: () => void): Action {
  return { perform, icon, label: (l: Localizer) => l.t(label) };
}

/** What the document tools do: undo, redo, save and open a file, share a link, embed (their keys: actionTable.ts). */
export function documentActions(d: DocumentActionDeps): Actions<DocumentActionId> {
  const { history, session } = d;
  return {
    undo: { ...tool('undo', 'tool.undo', () => history.undo()), enabled: () => history.canUndo, fieldsKeep: 'text' },
    redo: { ...tool('redo', 'tool.redo', () => history.redo()), enabled: () => history.canRedo, fieldsKeep: 'text' },
    save: { ...tool('save', 'tool.save', () => session.saveFile()), fieldsKeep: 'none' },
    open: { ...tool('open', 'tool.open', () => d.files.open()), fieldsKeep: 'none' },
    share: tool('share', 'tool.share', () => void d.dialogs.share(() => ({ url: session.shareUrl(), modelLeftOut: session.modelLeftOut }))),
    embed: tool('embed', 'tool.embed', () => void d.dialogs.embed((query) => session.embedUrl(query))),
    exportGltf: { perform: () => void d.gltf.openExport(), label: (l) => l.t('tool.exportGltf'), menuLabel: 'menu.exportGltf' },
    openGltfMotion: { perform: () => d.gltf.openMotion(), label: (l) => l.t('menu.openGltfMotion'), menuLabel: 'menu.openGltfMotion' },
  };
}
