import { button, element } from '../dom';
import { icon, type IconName } from '../icons';
import type { Localizer, StringId } from '../strings';

/** What the document tools do. */
export interface DocumentToolActions {
  undo(): void;
  redo(): void;
  save(): void;
  open(): void;
  share(): void;
  embed(): void;
}

export type DocumentToolId = keyof DocumentToolActions;

interface ToolSpec {
  readonly id: DocumentToolId;
  readonly icon: IconName;
  readonly label: StringId;
  readonly keys?: string;
  /** Shown with its label on a wide screen (the others are icons with a tooltip). */
  readonly labelled?: boolean;
}

const TOOLS: readonly ToolSpec[] = [
  { id: 'undo', icon: 'undo', label: 'tool.undo', keys: 'Ctrl+Z' },
  { id: 'redo', icon: 'redo', label: 'tool.redo', keys: 'Ctrl+Shift+Z / Ctrl+Y' },
  { id: 'save', icon: 'save', label: 'tool.save', keys: 'Ctrl+S' },
  { id: 'open', icon: 'open', label: 'tool.open', keys: 'Ctrl+O' },
  { id: 'share', icon: 'share', label: 'tool.share', labelled: true },
  { id: 'embed', icon: 'embed', label: 'tool.embed', labelled: true },
];

/** The document tools that have keys, as [keys, label] for the help (the keys themselves: DocumentShortcuts). */
export const DOCUMENT_KEY_ROWS: readonly (readonly [string, StringId])[] = TOOLS.flatMap((tool) => (tool.keys ? [[tool.keys, tool.label] as const] : []));

/** The toolbar group for the document: undo, redo, save and open a file, share a link, embed. */
export class DocumentTools {
  readonly root = element('div', 'tool-group document-tools');
  private readonly buttons = new Map<DocumentToolId, { button: HTMLButtonElement; label: HTMLElement; spec: ToolSpec }>();

  constructor(private readonly localizer: Localizer, actions: DocumentToolActions) {
    for (const spec of TOOLS) {
      const b = button(`tool tool-${spec.id}${spec.labelled ? '' : ' icon-only'}`, () => actions[spec.id]());
      const label = element('span', 'label');
      b.append(icon(spec.icon), label);
      this.buttons.set(spec.id, { button: b, label, spec });
      this.root.append(b);
    }
    localizer.bind(() => this.relabel());
  }

  /** Enables undo and redo when there is a step to take. */
  setHistory(canUndo: boolean, canRedo: boolean): void {
    this.buttons.get('undo')!.button.disabled = !canUndo;
    this.buttons.get('redo')!.button.disabled = !canRedo;
  }

  private relabel(): void {
    for (const { button: b, label, spec } of this.buttons.values()) {
      const text = this.localizer.t(spec.label);
      const tooltip = spec.keys ? this.localizer.t('tool.shortcut', { label: text, keys: spec.keys }) : text;
      label.textContent = text;
      b.title = tooltip;
      b.setAttribute('aria-label', tooltip);
    }
  }
}
