import type { ActionRegistry } from './ActionRegistry';
import { ACTION_IDS, BINDINGS, shortcutText, type ActionId } from './actionTable';
import type { Localizer, StringId } from '../strings';

/** A pointer or touch gesture and what it does, as two string ids (or, for a menu path, its words). */
type Gesture = readonly [what: StringId | ((l: Localizer) => string), does: StringId];

/** One task of the help: its gestures (mouse and touch) first, then the keys of its actions. */
interface HelpTask {
  readonly title: StringId;
  readonly gestures: readonly Gesture[];
  /** Action ids, or prefixes ending in ':' (every method of a kind). */
  readonly actions: readonly string[];
}

const menuPath = (...ids: StringId[]) => (l: Localizer) => ids.map((id) => l.t(id)).join(' → ');

/** The help in the order a newcomer works: add keys, move and rotate them, choose the methods, play, look, share. */
const TASKS: readonly HelpTask[] = [
  {
    title: 'help.task.keys',
    gestures: [['gesture.ground', 'gesture.ground.does'], ['gesture.key', 'gesture.key.does']],
    actions: ['addKey', 'duplicateKey', 'deleteKey', 'previousKey', 'nextKey', 'escape'],
  },
  {
    title: 'help.task.move',
    gestures: [['gesture.gizmo', 'gesture.gizmo.does'], ['gesture.retime', 'gesture.retime.does']],
    actions: ['translate', 'rotate', 'toggleSpace', 'toggleSnap'],
  },
  {
    title: 'help.task.methods',
    gestures: [[menuPath('menu.title', 'menu.interpolation'), 'gesture.methods.does']],
    actions: ['position:', 'toggleTangents', 'orientation:', 'cycleEulerOrder', 'cycleTiming', 'cycleEase'],
  },
  {
    title: 'help.task.play',
    gestures: [['gesture.play', 'gesture.play.does'], ['gesture.scrub', 'gesture.scrub.does']],
    actions: ['playPause', 'toStart', 'toEnd', 'stepBack', 'stepForward'],
  },
  {
    title: 'help.task.view',
    gestures: [
      ['gesture.orbit', 'gesture.orbit.does'], ['gesture.pan', 'gesture.pan.does'], ['gesture.zoom', 'gesture.zoom.does'],
      [menuPath('menu.title', 'menu.teaching'), 'gesture.teaching.does'],
    ],
    actions: ['frameAll', 'toggleTrajectory', 'toggleKeys', 'toggleLabels', 'toggleCompare', 'togglePlots', 'toggleConstruction'],
  },
  {
    title: 'help.task.share',
    gestures: [['gesture.share', 'gesture.share.does'], ['gesture.drop', 'gesture.drop.does']],
    actions: ['undo', 'redo', 'save', 'open', 'share', 'embed', 'loadModel'],
  },
];

/** A section as the help shows it: its title, its gestures and its key rows (keys, what they do). */
export interface HelpSection {
  readonly title: string;
  readonly gestures: readonly (readonly [string, string])[];
  readonly keys: readonly (readonly [string, string])[];
}

/** Every action that has keys, in the table's order. */
export function keyedActions(): ActionId[] {
  return ACTION_IDS.filter((id) => BINDINGS[id].length > 0);
}

/** The help's key rows, [keys, what they do], one per action with keys, in the table's order. */
export function helpKeyRows(registry: ActionRegistry, l: Localizer): [string, string][] {
  return keyedActions().map((id) => helpKeyRow(registry, l, id));
}

/** One key row: the keys, and what the action does. */
export function helpKeyRow(registry: ActionRegistry, l: Localizer, id: ActionId): [string, string] {
  const action = registry.get(id);
  return [shortcutText(id), (action.description ?? action.label)(l)];
}

function inTask(task: HelpTask, id: ActionId): boolean {
  return task.actions.some((a) => (a.endsWith(':') ? id.startsWith(a) : id === a));
}

/** The help's sections: the tasks, then every other action with keys under "More keys"; each keyed action once, in the table's order. */
export function helpSections(registry: ActionRegistry, l: Localizer): HelpSection[] {
  const keyed = keyedActions();
  const row = (id: ActionId) => helpKeyRow(registry, l, id);
  const text = (what: Gesture[0]) => (typeof what === 'string' ? l.t(what) : what(l));
  const sections: HelpSection[] = TASKS.map((task) => ({
    title: l.t(task.title),
    gestures: task.gestures.map(([what, does]) => [text(what), l.t(does)] as const),
    keys: keyed.filter((id) => inTask(task, id)).map(row),
  }));
  const rest = keyed.filter((id) => !TASKS.some((task) => inTask(task, id)));
  if (rest.length) sections.push({ title: l.t('help.task.more'), gestures: [], keys: rest.map(row) });
  return sections;
}
