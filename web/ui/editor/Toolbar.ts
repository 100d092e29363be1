import type { ActionRegistry } from './ActionRegistry';
import { shortcutText, type ActionId } from './actionTable';
import { element, iconButton } from '../dom';
import type { IconName } from '../icons';
import type { Localizer } from '../strings';

/** A group of buttons; `iconOnly` ones show their label only as a tooltip. */
interface ToolGroup {
  readonly className: string;
  readonly ids: readonly ActionId[];
  readonly iconOnly?: readonly ActionId[];
}

/** The toolbar's groups, left to right. The document tools come last (on a wrapped second row, clear of the method badge). */
export const TOOLBAR: readonly ToolGroup[] = [
  { className: 'tool-group', ids: ['addKey', 'duplicateKey', 'deleteKey'] },
  { className: 'tool-group', ids: ['translate', 'rotate', 'toggleSpace', 'toggleSnap'] },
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

/** The tool buttons at the top left, each the twin of a keyboard shortcut (same action). */
export class Toolbar {
  readonly root = element('div', 'toolbar');
  private readonly title = element('div', 'app-title');
  private readonly subtitle = element('div', 'app-subtitle');
  private readonly buttons: { id: ActionId; view: ReturnType<typeof iconButton> }[] = [];

  constructor(parent: HTMLElement, private readonly localizer: Localizer, private readonly registry: ActionRegistry) {
    const brand = element('div', 'brand');
    brand.append(this.title, this.subtitle);
    this.root.append(brand);
    for (const group of TOOLBAR) {
      const g = element('div', group.className);
      for (const spec of toolButtons(registry, group)) {
        const view = iconButton(spec.className, spec.icon, () => registry.perform(spec.id));
        this.buttons.push({ id: spec.id, view });
        g.append(view.button);
      }
      this.root.append(g);
    }
    parent.append(this.root);
    localizer.bind(() => this.refresh());
  }

  /** Shows each action's state: pressed, greyed out, and its label (a toggle names its state). */
  refresh(): void {
    const t = this.localizer.t.bind(this.localizer);
    this.title.textContent = t('app.title');
    this.subtitle.textContent = t('app.subtitle');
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
    }
  }
}
