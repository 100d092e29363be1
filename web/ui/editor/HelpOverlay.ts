import type { ActionRegistry } from './ActionRegistry';
import { button, element } from '../dom';
import type { Localizer, StringId } from '../strings';
import { helpKeyRow, helpSections, keyedActions } from './helpTasks';

/** Each legend line with the swatch drawn before it (CSS shapes matching the scene's markers). */
const LEGEND: readonly { swatch: string; id: StringId }[] = [
  { swatch: 'curve', id: 'legend.curve' },
  { swatch: 'through', id: 'legend.through' },
  { swatch: 'control', id: 'legend.control' },
  { swatch: 'polygon', id: 'legend.polygon' },
  { swatch: 'triad', id: 'legend.triads' },
];

/** The help's key rows, [keys, what they do], one per action with keys, in the table's order. */
export function helpKeyRows(registry: ActionRegistry, l: Localizer): [string, string][] {
  return keyedActions().map((id) => helpKeyRow(registry, l, id));
}

/** The overlay that shows how to work, task by task: mouse and touch first, then the keys (from the action table itself). */
export class HelpOverlay {
  private readonly root = element('div', 'help-overlay');
  private readonly panel = element('div', 'help-panel');
  /** Filled at the first opening (the registry is complete by then), and again on each language change after it. */
  private rendered = false;

  constructor(parent: HTMLElement, private readonly localizer: Localizer, private readonly registry: ActionRegistry) {
    this.root.hidden = true;
    this.root.setAttribute('role', 'dialog');
    this.root.setAttribute('aria-modal', 'true');
    this.root.addEventListener('click', (e) => e.target === this.root && this.close());
    this.root.append(this.panel);
    parent.append(this.root);
    localizer.bind(() => {
      this.root.setAttribute('aria-label', localizer.t('help.title'));
      if (this.rendered) this.render();
    });
  }

  get isOpen(): boolean {
    return !this.root.hidden;
  }

  toggle(): void {
    if (this.isOpen) this.close();
    else this.open();
  }

  open(): void {
    if (!this.rendered) this.render();
    this.root.hidden = false;
  }

  close(): void {
    this.root.hidden = true;
  }

  private render(): void {
    const t = this.localizer.t.bind(this.localizer);
    const header = element('div', 'help-header');
    const title = element('h2', '', t('help.title'));
    const close = button('help-close', () => this.close());
    close.textContent = t('help.close');
    header.append(title, close);

    const tasks = element('div', 'help-tasks');
    for (const { title: heading, gestures, keys } of helpSections(this.registry, this.localizer)) {
      const section = element('section', 'help-section');
      section.append(element('h3', '', heading));
      if (gestures.length) section.append(this.gestures(gestures));
      if (keys.length) section.append(this.list(keys));
      tasks.append(section);
    }
    tasks.append(this.legend(t('help.legend')));
    this.panel.replaceChildren(header, element('p', 'help-intro', t('help.intro')), tasks);
    this.rendered = true;
  }

  /** Mouse and touch: the gesture, then what it does. */
  private gestures(rows: readonly (readonly [string, string])[]): HTMLElement {
    const list = element('dl', 'help-list help-gestures');
    list.setAttribute('aria-label', this.localizer.t('help.pointer'));
    for (const [what, does] of rows) list.append(element('dt', '', what), element('dd', '', does));
    return list;
  }

  private legend(heading: string): HTMLElement {
    const section = element('section', 'help-section');
    const list = element('dl', 'help-list');
    for (const { swatch, id } of LEGEND) {
      const dt = element('dt');
      dt.append(element('span', `legend-swatch ${swatch}`));
      list.append(dt, element('dd', '', this.localizer.t(id)));
    }
    section.append(element('h3', '', heading), list);
    return section;
  }

  /** Keys and what they do. */
  private list(rows: readonly (readonly [string, string])[]): HTMLElement {
    const list = element('dl', 'help-list');
    list.setAttribute('aria-label', this.localizer.t('help.keyboard'));
    for (const [keys, text] of rows) {
      const dt = element('dt');
      for (const k of keys.split(' / ')) dt.append(element('kbd', '', k));
      list.append(dt, element('dd', '', text));
    }
    return list;
  }
}
