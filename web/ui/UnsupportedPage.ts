import { element } from './dom';
import { LANGUAGES, translate, type StringId, type StringParams } from './strings';

/** One reason the app cannot start (a missing capability, a core that failed to load). */
export interface UnsupportedReason {
  readonly id: StringId;
  readonly params?: StringParams;
}

/** A full-page message in both languages, for when the app cannot start at all. */
export function showUnsupportedPage(
  parent: HTMLElement,
  problems: readonly UnsupportedReason[],
  title: StringId = 'unsupported.title',
  hint: StringId = 'unsupported.hint',
): void {
  const page = element('div', 'unsupported');
  page.setAttribute('role', 'alert');
  for (const language of LANGUAGES) {
    const block = element('section', 'unsupported-block');
    block.lang = language;
    block.append(element('h1', '', translate(language, title)));
    const list = element('ul');
    for (const p of problems) list.append(element('li', '', translate(language, p.id, p.params)));
    block.append(list, element('p', '', translate(language, hint)));
    page.append(block);
  }
  parent.replaceChildren(page);
}
