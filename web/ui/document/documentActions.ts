import type { UndoHistory } from '../../state/document/UndoHistory';
import type { Action, Actions } from '../editor/ActionRegistry';
import type { DocumentActionId } from '../editor/actionTable';
import type { IconName } from '../icons';
import type { Localizer, StringId } from '../strings';
import type { DocumentSession } from './DocumentSession';
import type { EmbedDialog } from './EmbedDialog';
import type { ShareDialog } from './ShareDialog';

export interface DocumentActionDeps {
  readonly history: UndoHistory;
  readonly session: DocumentSession;
  /** The .json file picker. */
  readonly files: { open(): void };
  readonly share: ShareDialog;
  readonly embed: EmbedDialog;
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
    share: tool('share', 'tool.share', () => void d.share.open({ url: session.shareUrl(), modelLeftOut: session.modelLeftOut })),
    embed: tool('embed', 'tool.embed', () => d.embed.open((query) => session.embedUrl(query))),
    exportGltf: { perform: () => void d.gltf.openExport(), label: (l) => l.t('tool.exportGltf'), menuLabel: 'menu.exportGltf' },
    openGltfMotion: { perform: () => d.gltf.openMotion(), label: (l) => l.t('menu.openGltfMotion'), menuLabel: 'menu.openGltfMotion' },
  };
}
