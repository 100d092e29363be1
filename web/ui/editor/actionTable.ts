import { ORIENTATION_METHODS, POSITION_METHODS, type OrientationMethod, type PositionMethod } from '../../core/types';

/** What the document tools do: undo, redo, save and open a file, share a link, embed. */
export type DocumentActionId = 'undo' | 'redo' | 'save' | 'open' | 'share' | 'embed' | 'exportGltf' | 'openGltfMotion';

/** What the editor itself does. */
export type EditorActionId =
  | `position:${PositionMethod}`
  | `orientation:${OrientationMethod}`
  | 'toggleTangents' | 'cycleEulerOrder' | 'cycleTiming' | 'cycleEase'
  | 'playPause' | 'toStart' | 'toEnd' | 'stepBack' | 'stepForward'
  | 'addKey' | 'duplicateKey' | 'deleteKey' | 'previousKey' | 'nextKey' | 'escape'
  | 'translate' | 'rotate' | 'toggleSpace' | 'toggleSnap'
  | 'toggleTrajectory' | 'toggleKeys' | 'toggleLabels'
  | 'toggleCompare' | 'togglePlots' | 'toggleConstruction'
  | 'toggleInspector' | 'toggleHomework'
  | 'lectureTimes' | 'toggleKeyFields' | 'exportCpp' | 'exportVideo'
  | 'frameAll' | 'examples' | 'nextExample' | 'previousExample' | 'present'
  | 'loadModel' | 'defaultModel' | 'help';

/** Everything a key, a toolbar button, a menu entry or a help row can trigger. */
export type ActionId = EditorActionId | DocumentActionId;

/** One key that runs an action. */
export interface KeyBinding {
  /** `KeyboardEvent.key`, compared without case ('d' is d and D). */
  readonly key?: string;
  /** `KeyboardEvent.code` instead: the physical key, whatever the layout (digits on a JIS keyboard). */
  readonly code?: readonly string[];
  /** 'ctrl': with Ctrl, or ⌘ on a Mac. Absent: without Ctrl and ⌘. Never with Alt. */
  readonly mod?: 'ctrl';
  /** Whether Shift must be down (true) or up (false); absent: either. */
  readonly shift?: boolean;
  /** The key as the help and the tooltips show it. */
  readonly shown: string;
}

/** One entry `prefix:value` per value (the method keys and their actions). */
export function perValue<P extends string, V extends string, T>(prefix: P, values: readonly V[], make: (value: V, index: number) => T): Record<`${P}:${V}`, T> {
  const out = {} as Record<`${P}:${V}`, T>;
  values.forEach((value, i) => (out[`${prefix}:${value}`] = make(value, i)));
  return out;
}

const key = (k: string, shown = k): KeyBinding => ({ key: k, shown });
const letter = (ch: string): KeyBinding => key(ch, ch.toUpperCase());
const digit = (n: number): KeyBinding => ({ code: [`Digit${n}`, `Numpad${n}`], shift: false, shown: String(n) });
const shiftDigit = (n: number): KeyBinding => ({ code: [`Digit${n}`, `Numpad${n}`], shift: true, shown: `Shift+${n}` });
const ctrl = (ch: string, shift?: boolean): KeyBinding => ({ key: ch, mod: 'ctrl', shift, shown: `Ctrl+${shift ? 'Shift+' : ''}${ch.toUpperCase()}` });

/**
 * Every action with its keys, in the help's order: the one table of ids and keys. As in the lecture's
 * demo the number keys switch methods: 1–5 the position method (linear, Hermite, Bézier, B-spline,
 * interpolating B-spline), 6 the Hermite tangents, 7–9 the orientation method (none, Euler, slerp),
 * 0 the Euler order. Squad, beyond the lecture, is Shift+9, beside slerp.
 */
export const BINDINGS = {
  ...perValue('position', POSITION_METHODS, (_, i) => [digit(i + 1)]),
  toggleTangents: [digit(6)],
  ...perValue('orientation', ORIENTATION_METHODS, (method, i) => [method === 'squad' ? shiftDigit(9) : digit(i + 7)]),
  cycleEulerOrder: [digit(0)],
  cycleTiming: [{ key: 'a', shift: false, shown: 'A' }],
  cycleEase: [{ key: 'a', shift: true, shown: 'Shift+A' }],
  playPause: [{ code: ['Space'], shown: 'Space' }],
  toStart: [key('Home')],
  toEnd: [key('End')],
  stepBack: [key('ArrowLeft', '←')],
  stepForward: [key('ArrowRight', '→')],
  addKey: [letter('i')],
  duplicateKey: [letter('d'), ctrl('d')],
  deleteKey: [key('Delete'), key('Backspace')],
  previousKey: [key('[')],
  nextKey: [key(']')],
  escape: [key('Escape', 'Esc')],
  translate: [letter('w')],
  rotate: [letter('e')],
  toggleSpace: [letter('q')],
  toggleSnap: [letter('s')],
  toggleTrajectory: [letter('t')],
  toggleKeys: [letter('k')],
  toggleLabels: [letter('l')],
  toggleCompare: [letter('c')],
  togglePlots: [letter('p')],
  toggleConstruction: [letter('b')],
  toggleInspector: [letter('u')],
  toggleHomework: [letter('y')],
  lectureTimes: [letter('r')],
  toggleKeyFields: [letter('n')],
  exportCpp: [],
  exportVideo: [letter('m')],
  frameAll: [letter('f')],
  examples: [letter('x')],
  nextExample: [key('PageDown')],
  previousExample: [key('PageUp')],
  present: [letter('g')],
  loadModel: [letter('o')],
  defaultModel: [],
  help: [key('?'), letter('h')],
  undo: [ctrl('z', false)],
  redo: [ctrl('z', true), ctrl('y', false)],
  save: [ctrl('s', false)],
  open: [ctrl('o', false)],
  share: [],
  embed: [],
  exportGltf: [letter('v')],
  openGltfMotion: [],
} satisfies Record<ActionId, readonly KeyBinding[]> as Readonly<Record<ActionId, readonly KeyBinding[]>>;

/** Every action id, in the table's (the help's) order. */
export const ACTION_IDS = Object.keys(BINDINGS) as readonly ActionId[];

/** The parts of a keydown a binding looks at. */
export type KeyPress = Pick<KeyboardEvent, 'key' | 'code' | 'ctrlKey' | 'metaKey' | 'altKey' | 'shiftKey'>;

export function matches(b: KeyBinding, e: KeyPress): boolean {
  if (e.altKey || (e.ctrlKey || e.metaKey) !== (b.mod === 'ctrl')) return false;
  if (b.shift !== undefined && e.shiftKey !== b.shift) return false;
  return b.code ? b.code.includes(e.code) : e.key.toLowerCase() === b.key?.toLowerCase();
}

/** The action whose key was pressed, or null. */
export function actionOfKey(e: KeyPress): ActionId | null {
  return ACTION_IDS.find((id) => BINDINGS[id].some((b) => matches(b, e))) ?? null;
}

/** The keys of `id` for a tooltip or the help, e.g. "D / Ctrl+D"; '' when it has none. */
export function shortcutText(id: ActionId): string {
  return BINDINGS[id].map((b) => b.shown).join(' / ');
}
