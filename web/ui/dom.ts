import { icon, type IconName } from './icons';
import type { Localizer } from './strings';

/** Creates an element with a class and optional text (text only ever goes in through textContent). */
export function element<K extends keyof HTMLElementTagNameMap>(tag: K, className = '', text = ''): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  if (className) el.className = className;
  if (text) el.textContent = text;
  return el;
}

/** A button that does not take the keyboard focus when clicked (so Space keeps meaning play/pause). */
export function button(className: string, onClick: () => void): HTMLButtonElement {
  const b = element('button', className);
  b.type = 'button';
  b.addEventListener('mousedown', (e) => e.preventDefault());
  b.addEventListener('click', onClick);
  return b;
}

/** A button made of an icon and a label, relabelled through `setLabel`. */
export function iconButton(className: string, iconName: IconName, onClick: () => void): { button: HTMLButtonElement; setLabel(label: string, tooltip: string): void } {
  const b = button(className, onClick);
  const labelEl = element('span', 'label');
  b.append(icon(iconName), labelEl);
  return {
    button: b,
    setLabel(label: string, tooltip: string) {
      labelEl.textContent = label;
      b.title = tooltip;
      b.setAttribute('aria-label', tooltip);
    },
  };
}

/** Formats seconds for display: two decimals. */
export function formatSeconds(t: number): string {
  return t.toFixed(2);
}

/** A time as the UI shows it, number and unit: "1.00 秒", "1.00 s". */
export function timeText(l: Localizer, t: number): string {
  return l.t('timeline.time', { t: formatSeconds(t) });
}

/** A key's label in the 3D view: its number and time. */
export function keyLabelText(l: Localizer, index: number, time: number): string {
  return l.t('key.label', { n: index + 1, time: timeText(l, time) });
}

/**
 * Follows one pointer from its pointerdown on `target` (captured, so it keeps coming outside it):
 * `onMove` on each move, `onEnd` once on release or cancel.
 */
export function followPointer(target: HTMLElement, down: PointerEvent, onMove: (e: PointerEvent) => void, onEnd: (e: PointerEvent) => void): void {
  target.setPointerCapture(down.pointerId);
  const move = (e: PointerEvent): void => {
    if (e.pointerId === down.pointerId) onMove(e);
  };
  const end = (e: PointerEvent): void => {
    if (e.pointerId !== down.pointerId) return;
    target.removeEventListener('pointermove', move);
    target.removeEventListener('pointerup', end);
    target.removeEventListener('pointercancel', end);
    onEnd(e);
  };
  target.addEventListener('pointermove', move);
  target.addEventListener('pointerup', end);
  target.addEventListener('pointercancel', end);
}
