import type { ActionRegistry } from './ActionRegistry';
import { ACTION_IDS, BINDINGS, shortcutText } from './actionTable';
import { button, element } from '../dom';
import type { Localizer, StringId } from '../strings';

const MOUSE_ACTIONS: readonly StringId[] = [
  'mouse.clickGround', 'mouse.clickKey', 'mouse.dragGizmo', 'mouse.orbit', 'mouse.scrub', 'mouse.retime', 'mouse.drop',
];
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
  return ACTION_IDS.filter((id) => BINDINGS[id].length > 0).map((id) => {
    const action = registry.get(id);
    return [shortcutText(id), (action.description ?? action.label)(l)];
  });
}

/** The overlay that lists every mouse and keyboard action (from the action table itself). */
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

    const keyRows = helpKeyRows(this.registry, this.localizer);
    const half = Math.ceil(keyRows.length / 2);
    const keyboard = element('section', 'help-section help-wide');
    const keyColumns = element('div', 'help-columns');
    keyColumns.append(this.list(keyRows.slice(0, half)), this.list(keyRows.slice(half)));
    keyboard.append(element('h3', '', t('help.keyboard')), keyColumns);
    const lower = element('div', 'help-columns');
    lower.append(
      this.section(t('help.mouse'), MOUSE_ACTIONS.map((id) => t(id))),
      this.legend(t('help.legend')),
    );
    this.panel.replaceChildren(header, element('p', 'help-intro', t('help.intro')), keyboard, lower);
    this.rendered = true;
  }

  /** A titled list of plain sentences. */
  private section(heading: string, lines: string[]): HTMLElement {
    const section = element('section', 'help-section');
    const list = element('dl', 'help-list plain');
    for (const line of lines) list.append(element('dd', '', line));
    section.append(element('h3', '', heading), list);
    return section;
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
  private list(rows: [string, string][]): HTMLElement {
    const list = element('dl', 'help-list');
    for (const [keys, text] of rows) {
      const dt = element('dt');
      for (const k of keys.split(' / ')) dt.append(element('kbd', '', k));
      list.append(dt, element('dd', '', text));
    }
    return list;
  }
}
