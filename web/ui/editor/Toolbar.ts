import type { ActionRegistry } from './ActionRegistry';
import { shortcutText, type ActionId } from './actionTable';
import { element, iconButton } from '../dom';
import type { IconName } from '../icons';
import './toolbarIcons';
import type { Localizer } from '../strings';
import { PopupMenu } from './PopupMenu';

/** A group of buttons; `iconOnly` ones show their label only as a tooltip. */
interface ToolGroup {
  readonly className: string;
  readonly ids: readonly ActionId[];
  readonly iconOnly?: readonly ActionId[];
}

/**
 * The toolbar's groups, left to right, in one row. When they do not fit, buttons move from the right end into
 * the ⋯ menu: the document tools first, the key tools last.
 */
export const TOOLBAR: readonly ToolGroup[] = [
  { className: 'tool-group', ids: ['addKey', 'duplicateKey', 'deleteKey'] },
  { className: 'tool-group', ids: ['translate', 'rotate', 'toggleSpace', 'toggleSnap'] },
  { className: 'tool-group', ids: ['examples', 'frameAll', 'present'] },
  { className: 'tool-group', ids: ['loadModel', 'help'] },
  { className: 'tool-group document-tools', ids: ['undo', 'redo', 'save', 'open', 'share', 'embed'], iconOnly: ['undo', 'redo', 'save', 'open'] },
];

/** One button as the toolbar draws it. */
export interface ToolButtonSpec {
  readonly id: ActionId;
  readonly className: string;
  readonly icon: IconName;
}

/** The buttons of a group, from the registry's actions (each must have an icon). */
export function toolButtons(registry: ActionRegistry, group: ToolGroup): ToolButtonSpec[] {
  return group.ids.map((id) => {
    const icon = registry.get(id).icon;
    if (!icon) throw new Error(`action ${id} has no icon for the toolbar`);
    return { id, icon, className: `tool tool-${id}${group.iconOnly?.includes(id) ? ' icon-only' : ''}` };
  });
}

/** A button's words: its label, and the label with its keys for the tooltip and the accessible name. */
export function toolWords(registry: ActionRegistry, id: ActionId, l: Localizer): { label: string; tooltip: string } {
  const label = registry.get(id).label(l);
  const keys = shortcutText(id);
  return { label, tooltip: keys ? l.t('tool.shortcut', { label, keys }) : label };
}

/** The tool buttons along the top, each the twin of a keyboard shortcut (same action); what does not fit is under ⋯. */
export class Toolbar {
  readonly root = element('div', 'toolbar');
  private readonly title = element('div', 'app-title');
  private readonly subtitle = element('div', 'app-subtitle');
  private readonly buttons: { id: ActionId; view: ReturnType<typeof iconButton>; group: HTMLElement }[] = [];
  private readonly groups: HTMLElement[] = [];
  private readonly moreGroup = element('div', 'tool-group tool-more-group');
  private readonly moreButton: ReturnType<typeof iconButton>;
  private readonly more: PopupMenu;
  /** The labels the row was last fitted with (a new word may not fit). */
  private fittedWords = '';

  constructor(parent: HTMLElement, private readonly localizer: Localizer, private readonly registry: ActionRegistry) {
    const brand = element('div', 'brand');
    brand.append(this.title, this.subtitle);
    this.root.append(brand);
    for (const group of TOOLBAR) {
      const g = element('div', group.className);
      for (const spec of toolButtons(registry, group)) {
        const view = iconButton(spec.className, spec.icon, () => registry.perform(spec.id));
        this.buttons.push({ id: spec.id, view, group: g });
        g.append(view.button);
      }
      this.groups.push(g);
      this.root.append(g);
    }
    this.more = new PopupMenu(parent, 'tool-more-menu');
    this.moreButton = iconButton('tool tool-more icon-only', 'more', () => this.more.toggle(this.moreButton.button));
    this.moreButton.button.setAttribute('aria-haspopup', 'menu');
    this.moreGroup.append(this.moreButton.button);
    this.root.append(this.moreGroup);
    parent.append(this.root);
    new ResizeObserver(() => this.fit()).observe(this.root);
    localizer.bind(() => this.refresh());
  }

  /** The button of `id` (wherever it is now: in the row or under ⋯). */
  button(id: ActionId): HTMLButtonElement {
    return this.buttons.find((b) => b.id === id)!.view.button;
  }

  /** Where a list opened by `id`'s button hangs: that button, or ⋯ while the button is under it. */
  anchorFor(id: ActionId): HTMLElement {
    const b = this.button(id);
    return this.more.root.contains(b) ? this.moreButton.button : b;
  }

  /** Shows each action's state: pressed, greyed out, and its label (a toggle names its state). */
  refresh(): void {
    const t = this.localizer.t.bind(this.localizer);
    this.title.textContent = t('app.title');
    this.subtitle.textContent = t('app.subtitle');
    const more = t('tool.more');
    this.moreButton.setLabel(more, more);
    let words = more;
    for (const { id, view } of this.buttons) {
      const action = this.registry.get(id);
      const b = view.button;
      if (action.active) {
        const active = action.active();
        b.classList.toggle('active', active);
        b.setAttribute('aria-pressed', String(active));
      }
      b.disabled = action.enabled ? !action.enabled() : false;
      const { label, tooltip } = toolWords(this.registry, id, this.localizer);
      view.setLabel(label, tooltip);
      words += `|${label}`;
    }
    if (words === this.fittedWords) return;
    this.fittedWords = words;
    this.fit();
  }

  /**
   * Keeps the row to one line: every button back in its group with its label; if that is too long, icons only
   * (the label stays the tooltip and the name); then buttons from the right end under ⋯ until it fits.
   */
  private fit(): void {
    const open = this.more.isOpen;
    this.more.close();
    for (const { view, group } of this.buttons) group.append(view.button);
    for (const g of this.groups) g.hidden = false;
    this.moreGroup.hidden = true;
    this.root.classList.remove('tight', 'compact');
    const moved: HTMLElement[] = [];
    if (this.overflows()) this.root.classList.add('compact');
    if (this.overflows()) {
      this.moreGroup.hidden = false;
      for (let i = this.buttons.length - 1; i >= 0 && this.overflows(); i--) {
        const { view, group } = this.buttons[i];
        moved.unshift(view.button);
        view.button.remove();
        group.hidden = group.childElementCount === 0;
      }
    }
    this.root.classList.toggle('tight', this.overflows());
    this.more.setItems(moved);
    if (open && moved.length > 0) this.more.open(this.moreButton.button);
  }

  private overflows(): boolean {
    return this.root.scrollWidth > this.root.clientWidth + 1;
  }
}
