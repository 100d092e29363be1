import { ORIENTATION_METHODS, POSITION_METHODS } from '../../core/types';
import type { ActionId, ActionTable } from './actions';

/** One keyboard shortcut: the keys as shown in the help, and the test on a keydown. */
export interface KeyBinding {
  readonly action: ActionId;
  readonly keys: readonly string[];
  readonly matches: (e: KeyboardEvent) => boolean;
}

const plain = (e: KeyboardEvent): boolean => !e.ctrlKey && !e.metaKey && !e.altKey;
/** A letter key without Ctrl/Cmd/Alt (either case). */
const letter = (ch: string) => (e: KeyboardEvent) => plain(e) && e.key.toLowerCase() === ch;
/** A physical key by `KeyboardEvent.code`, layout-independent (digits keep working on a JIS keyboard). */
const code = (...codes: string[]) => (e: KeyboardEvent) => plain(e) && !e.shiftKey && codes.includes(e.code);
const key = (...keys: string[]) => (e: KeyboardEvent) => plain(e) && keys.includes(e.key);

function bind(action: ActionId, keys: string[], matches: (e: KeyboardEvent) => boolean): KeyBinding {
  return { action, keys, matches };
}

/**
 * The keyboard map, in help order. As in the lecture's demo the number keys switch methods:
 * 1–5 the position method (linear, Hermite, Bézier, B-spline, interpolating B-spline),
 * 6 the Hermite tangents, 7–9 the orientation method (none, Euler, slerp), 0 the Euler order.
 */
export const KEY_BINDINGS: readonly KeyBinding[] = [
  ...POSITION_METHODS.map((m, i) => bind(`position:${m}`, [String(i + 1)], code(`Digit${i + 1}`, `Numpad${i + 1}`))),
  bind('toggleTangents', ['6'], code('Digit6', 'Numpad6')),
  ...ORIENTATION_METHODS.map((m, i) => bind(`orientation:${m}`, [String(i + 7)], code(`Digit${i + 7}`, `Numpad${i + 7}`))),
  bind('cycleEulerOrder', ['0'], code('Digit0', 'Numpad0')),
  bind('playPause', ['Space'], (e) => plain(e) && e.code === 'Space'),
  bind('toStart', ['Home'], key('Home')),
  bind('toEnd', ['End'], key('End')),
  bind('stepBack', ['←'], key('ArrowLeft')),
  bind('stepForward', ['→'], key('ArrowRight')),
  bind('addKey', ['I'], letter('i')),
  bind('duplicateKey', ['D', 'Ctrl+D'], (e) => e.key.toLowerCase() === 'd' && !e.altKey),
  bind('deleteKey', ['Delete', 'Backspace'], key('Delete', 'Backspace')),
  bind('previousKey', ['['], key('[')),
  bind('nextKey', [']'], key(']')),
  bind('escape', ['Esc'], key('Escape')),
  bind('translate', ['W'], letter('w')),
  bind('rotate', ['E'], letter('e')),
  bind('toggleSpace', ['Q'], letter('q')),
  bind('toggleSnap', ['S'], letter('s')),
  bind('toggleTrajectory', ['T'], letter('t')),
  bind('toggleKeys', ['K'], letter('k')),
  bind('toggleLabels', ['L'], letter('l')),
  bind('toggleCompare', ['C'], letter('c')),
  bind('togglePlots', ['P'], letter('p')),
  bind('toggleConstruction', ['B'], letter('b')),
  bind('frameAll', ['F'], letter('f')),
  bind('loadModel', ['O'], letter('o')),
  bind('help', ['?', 'H'], (e) => plain(e) && (e.key === '?' || e.key.toLowerCase() === 'h')),
];

/** The keys of `action` for a tooltip, e.g. "D / Ctrl+D". */
export function shortcutText(action: ActionId): string {
  return KEY_BINDINGS.filter((b) => b.action === action).flatMap((b) => b.keys).join(' / ');
}

/** What still works while a modal (the help) is open. */
const MODAL_ACTIONS: readonly ActionId[] = ['help', 'escape'];

/** Runs the action of each matching keydown on the window, except while typing in a field. */
export class Shortcuts {
  private readonly onKeyDown = (e: KeyboardEvent): void => {
    if (e.defaultPrevented || e.isComposing || isTyping(e)) return;
    const binding = KEY_BINDINGS.find((b) => b.matches(e));
    if (!binding || (this.modalOpen() && !MODAL_ACTIONS.includes(binding.action))) return;
    e.preventDefault();
    this.actions[binding.action]();
  };

  constructor(
    private readonly actions: ActionTable,
    /** True while a modal is open: then only MODAL_ACTIONS run. */
    private readonly modalOpen: () => boolean = () => false,
    private readonly target: Window = window,
  ) {
    target.addEventListener('keydown', this.onKeyDown);
  }

  dispose(): void {
    this.target.removeEventListener('keydown', this.onKeyDown);
  }
}

/** True when the key belongs to a text field or a focused drop-down (its own arrows and letters). */
function isTyping(e: KeyboardEvent): boolean {
  const el = e.target;
  if (!(el instanceof HTMLElement)) return false;
  if (el.isContentEditable || el instanceof HTMLTextAreaElement) return true;
  if (el instanceof HTMLSelectElement) return e.key !== 'Escape';
  if (el instanceof HTMLInputElement) return !['checkbox', 'radio', 'button', 'range'].includes(el.type) || e.key.startsWith('Arrow');
  return false;
}
