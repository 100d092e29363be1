import { element } from '../dom';

/** One line of a panel that is rewritten every frame: a name, a value and an optional weight (text only). */
export interface PanelLine {
  readonly root: HTMLElement;
  readonly name: HTMLElement;
  readonly value: HTMLElement;
  readonly weight: HTMLElement;
}

/** `count` lines appended to `parent`, hidden until written. */
export function panelLines(parent: HTMLElement, count: number): PanelLine[] {
  return Array.from({ length: count }, () => {
    const root = element('div', 'insp-line');
    const line = { root, name: element('span', 'insp-name'), value: element('span', 'insp-value'), weight: element('span', 'insp-weight') };
    // The numbers stay together; they go under the name when both do not fit on one line.
    const numbers = element('span', 'insp-numbers');
    numbers.append(line.value, line.weight);
    root.append(line.name, numbers);
    root.hidden = true;
    parent.append(root);
    return line;
  });
}

/** Writes a line (an empty name hides it); text is set only where it changed, so a still frame costs no layout. */
export function writeLine(line: PanelLine, name: string, value = '', weight = ''): void {
  line.root.hidden = name === '';
  setText(line.name, name);
  setText(line.value, value);
  setText(line.weight, weight);
}

/** Sets an element's text if it differs. */
export function setText(el: HTMLElement, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

/** (x, y, z) or (x, y, z, w) with `digits` decimals. */
export function formatVector(v: ArrayLike<number>, digits: number, from = 0, count = v.length - from): string {
  let text = '(';
  for (let k = 0; k < count; k++) text += `${k ? ', ' : ''}${fixed(v[from + k], digits)}`;
  return `${text})`;
}

/** x with `digits` decimals, without a minus sign on a rounded zero. */
export function fixed(x: number, digits: number): string {
  const text = x.toFixed(digits);
  return Number(text) === 0 ? (0).toFixed(digits) : text;
}
