import 'virtual:strings/help'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import type { ActionRegistry } from './ActionRegistry';
import { button, element } from '../dom';
import type { Localizer, StringId } from '../strings';
import { helpSections } from './helpTasks';

/** Each legend line with the swatch drawn before it (CSS shapes matching the scene's markers). */
const LEGEND: readonly { swatch: string; id: StringId }[] = [
  { swatch: 'curve', id: 'legend.curve' },
  { swatch: 'through', id: 'legend.through' },
  { swatch: 'control', id: 'legend.control' },
  { swatch: 'polygon', id: 'legend.polygon' },
  { swatch: 'triad', id: 'legend.triads' },
];

/** The help's contents, task by task: mouse and touch first, then the keys (from the action table itself). */
export function renderHelp(panel: HTMLElement, l: Localizer, registry: ActionRegistry, close: () => void): void {
  const header = element('div', 'help-header');
  const closeButton = button('help-close', close);
  closeButton.textContent = l.t('help.close');
  header.append(element('h2', '', l.t('help.title')), closeButton);

  const tasks = element('div', 'help-tasks');
  for (const { title, gestures, keys } of helpSections(registry, l)) {
    const section = element('section', 'help-section');
    section.append(element('h3', '', title));
    if (gestures.length) section.append(gestureList(l, gestures));
    if (keys.length) section.append(keyList(l, keys));
    tasks.append(section);
  }
  tasks.append(legend(l));
  panel.replaceChildren(header, element('p', 'help-intro', l.t('help.intro')), tasks);
}

/** Mouse and touch: the gesture, then what it does. */
function gestureList(l: Localizer, rows: readonly (readonly [string, string])[]): HTMLElement {
  const list = element('dl', 'help-list help-gestures');
  list.setAttribute('aria-label', l.t('help.pointer'));
  for (const [what, does] of rows) list.append(element('dt', '', what), element('dd', '', does));
  return list;
}

/** How to read the trajectory's marks. */
function legend(l: Localizer): HTMLElement {
  const section = element('section', 'help-section');
  const list = element('dl', 'help-list');
  for (const { swatch, id } of LEGEND) {
    const dt = element('dt');
    dt.append(element('span', `legend-swatch ${swatch}`));
    list.append(dt, element('dd', '', l.t(id)));
  }
  section.append(element('h3', '', l.t('help.legend')), list);
  return section;
}

/** Keys and what they do. */
function keyList(l: Localizer, rows: readonly (readonly [string, string])[]): HTMLElement {
  const list = element('dl', 'help-list');
  list.setAttribute('aria-label', l.t('help.keyboard'));
  for (const [keys, text] of rows) {
    const dt = element('dt');
    for (const k of keys.split(' / ')) dt.append(element('kbd', '', k));
    list.append(dt, element('dd', '', text));
  }
  return list;
}
