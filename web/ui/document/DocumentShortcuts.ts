import type { DocumentToolActions } from './DocumentTools';

/** True for a key typed into a text field (its own Ctrl+Z undoes the typing). */
function inTextField(e: KeyboardEvent): boolean {
  const el = e.target;
  if (!(el instanceof HTMLElement)) return false;
  if (el.isContentEditable || el instanceof HTMLTextAreaElement) return true;
  return el instanceof HTMLInputElement && !['checkbox', 'radio', 'button', 'range'].includes(el.type);
}

/** The document action of a keydown with Ctrl (⌘ on a Mac), or null. */
export function documentShortcut(e: KeyboardEvent): keyof DocumentToolActions | null {
  if (!(e.ctrlKey || e.metaKey) || e.altKey) return null;
  const key = e.key.toLowerCase();
  if (key === 'z') return e.shiftKey ? 'redo' : 'undo';
  if (key === 'y' && !e.shiftKey) return 'redo';
  if (key === 's' && !e.shiftKey) return 'save';
  if (key === 'o' && !e.shiftKey) return 'open';
  return null;
}

/** Ctrl+Z, Ctrl+Shift+Z / Ctrl+Y, Ctrl+S and Ctrl+O on the window (not while a modal is open). */
export class DocumentShortcuts {
  private readonly onKeyDown = (e: KeyboardEvent): void => {
    if (e.defaultPrevented || e.isComposing || this.blocked()) return;
    const action = documentShortcut(e);
    if (!action || ((action === 'undo' || action === 'redo') && inTextField(e))) return;
    e.preventDefault(); // the browser's own Save and Open dialogs would be of the page, not the document
    this.actions[action]();
  };

  constructor(private readonly actions: DocumentToolActions, private readonly blocked: () => boolean = () => false) {
    window.addEventListener('keydown', this.onKeyDown);
  }

  dispose(): void {
    window.removeEventListener('keydown', this.onKeyDown);
  }
}
