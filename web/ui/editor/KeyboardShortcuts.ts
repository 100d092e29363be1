import type { ActionRegistry, FieldsKeep } from './ActionRegistry';

/** What kind of field a key was typed into: text of any kind, a drop-down, or a slider / check box / radio / button input. */
export type FieldKind = 'text' | 'select' | 'control';

/** What has the keyboard besides the editor: the help lets its own keys through, a dialog none. */
export type Modal = 'help' | 'dialog' | null;

export function fieldKind(target: EventTarget | null): FieldKind | null {
  if (!(target instanceof HTMLElement)) return null;
  if (target.isContentEditable || target instanceof HTMLTextAreaElement) return 'text';
  if (target instanceof HTMLSelectElement) return 'select';
  if (target instanceof HTMLInputElement) return ['checkbox', 'radio', 'button', 'range'].includes(target.type) ? 'control' : 'text';
  return null;
}

/** True when a field of kind `field` keeps the key `key` (an action's, keeping `keeps`) for itself. */
export function fieldKeeps(field: FieldKind | null, keeps: FieldsKeep, key: string): boolean {
  if (field === null || keeps === 'none') return false;
  if (field === 'text') return true;
  if (keeps === 'text') return false;
  return field === 'select' ? key !== 'Escape' : key.startsWith('Arrow');
}

/** The one keydown listener: runs the registered action of each key, unless a field or a modal has it. */
export class KeyboardShortcuts {
  private readonly onKeyDown = (e: KeyboardEvent): void => {
    if (e.defaultPrevented || e.isComposing) return;
    const action = this.registry.keyTest(e);
    if (!action || fieldKeeps(fieldKind(e.target), action.fieldsKeep ?? 'all', e.key)) return;
    const modal = this.modal();
    if (modal === 'dialog' || (modal === 'help' && !action.inHelp)) return;
    e.preventDefault(); // also keeps the browser's own Save and Open dialogs (of the page, not the document) away
    action.perform();
  };

  constructor(
    private readonly registry: ActionRegistry,
    private readonly modal: () => Modal,
    private readonly target: Window = window,
  ) {
    target.addEventListener('keydown', this.onKeyDown);
  }

  dispose(): void {
    this.target.removeEventListener('keydown', this.onKeyDown);
  }
}
