// The one action table: every id has one action, no two keys collide, and the toolbar, the menu and
// the help are made from the registered actions.
import { describe, expect, it } from 'vitest';
import { ActionRegistry, type Action } from '../../web/ui/editor/ActionRegistry';
import { ACTION_IDS, BINDINGS, matches, shortcutText, type ActionId, type KeyPress } from '../../web/ui/editor/actionTable';
import { editorActions, type ActionDeps } from '../../web/ui/editor/EditorActions';
import { documentActions, type DocumentActionDeps } from '../../web/ui/document/documentActions';
import { helpKeyRows } from '../../web/ui/editor/helpTasks';
import { fieldKeeps } from '../../web/ui/editor/KeyboardShortcuts';
import { HOMEWORK_MENU_ACTIONS, MENU_ACTIONS, menuEntryName } from '../../web/ui/editor/Menu';
import { TOOLBAR, toolButtons, toolWords } from '../../web/ui/editor/Toolbar';
import { DEFAULT_EDITOR_FIELDS } from '../../web/state/EditorState';
import { Localizer } from '../../web/ui/strings';

/** The app's registry, with dependencies that record what was performed instead of doing it. */
function appRegistry(): { registry: ActionRegistry; performed: string[] } {
  const performed: string[] = [];
  const record = new Proxy({}, { get: (_, name) => () => performed.push(String(name)) });
  const editorDeps = {
    store: { document: { track: { keys: [{}, {}], eulerOrder: 'XYZ' }, view: {} }, apply: (e: { type: string }) => performed.push(e.type) },
    editor: { value: DEFAULT_EDITOR_FIELDS, selected: null, set: () => performed.push('editor.set') },
    keys: record, playback: record, teaching: record, keyTools: record, homework: record, video: record,
    help: { isOpen: false, toggle: () => performed.push('help.toggle'), close: () => performed.push('help.close') },
    span: () => ({ start: 0, end: 1 }),
    openModelPicker: () => performed.push('openModelPicker'),
    showDefaultModel: () => performed.push('showDefaultModel'),
    frameAll: () => performed.push('frameAll'),
    snapChanged: () => performed.push('snapChanged'),
  } as unknown as ActionDeps;
  const history = { canUndo: false, canRedo: true, undo: () => performed.push('undo'), redo: () => performed.push('redo') };
  const dialogs = { share: (info: () => unknown) => (performed.push('dialogs.share'), info()), embed: () => performed.push('dialogs.embed') };
  const documentDeps = { history, session: record, files: record, dialogs, gltf: record } as unknown as DocumentActionDeps;
  const registry = new ActionRegistry();
  registry.register(editorActions(editorDeps));
  registry.register(documentActions(documentDeps));
  return { registry, performed };
}

const english = new Localizer('en');

/** What a US keyboard types on the table's physical keys, without and with Shift. */
const US_KEYS: Record<string, readonly [string, string]> = {
  Space: [' ', ' '], Digit0: ['0', ')'], Digit1: ['1', '!'], Digit2: ['2', '@'], Digit3: ['3', '#'], Digit4: ['4', '$'],
  Digit5: ['5', '%'], Digit6: ['6', '^'], Digit7: ['7', '&'], Digit8: ['8', '*'], Digit9: ['9', '('],
};

/** Every keydown a binding could care about: each key and each physical key of the table, alone and as a US keyboard types it, with each set of modifiers. */
function keyPresses(): KeyPress[] {
  const bindings = Object.values(BINDINGS).flat();
  const pairs: [string, string][] = [['x', 'KeyX']];
  for (const b of bindings) {
    if (b.key) pairs.push([b.key, ''], [b.key.toUpperCase(), '']);
    for (const code of b.code ?? []) pairs.push(['', code], ...(US_KEYS[code.replace('Numpad', 'Digit')] ?? []).map((key): [string, string] => [key, code]));
  }
  const presses: KeyPress[] = [];
  for (const [key, code] of pairs) for (let m = 0; m < 16; m++) {
    presses.push({ key, code, ctrlKey: (m & 1) > 0, metaKey: (m & 2) > 0, altKey: (m & 4) > 0, shiftKey: (m & 8) > 0 });
  }
  return presses;
}

describe('action table', () => {
  it('has every action id exactly once, each registered by exactly one factory', () => {
    expect(new Set(ACTION_IDS).size).toBe(ACTION_IDS.length);
    const { registry } = appRegistry();
    expect(registry.missing()).toEqual([]);
    const again = new ActionRegistry();
    const { registry: other } = appRegistry();
    again.register({ undo: other.get('undo') });
    expect(() => again.register({ undo: other.get('undo') })).toThrow(/undo is registered twice/);
    expect(() => again.get('redo')).toThrow(/redo is not registered/);
  });

  it('no two bindings match the same key press, and each binding matches one', () => {
    const all = ACTION_IDS.flatMap((id) => BINDINGS[id].map((binding) => ({ id, binding })));
    const matched = new Set<object>();
    for (const press of keyPresses()) {
      const hits = all.filter(({ binding }) => matches(binding, press));
      expect(hits.length, `${JSON.stringify(press)} → ${hits.map((h) => `${h.id} ${h.binding.shown}`).join(', ')}`).toBeLessThanOrEqual(1);
      for (const h of hits) matched.add(h.binding);
    }
    expect(all.filter(({ binding }) => !matched.has(binding)).map((b) => b.binding.shown)).toEqual([]);
  });

  it('reads a key press as the lecture demo and the document tools did', () => {
    const { registry, performed } = appRegistry();
    const press = (key: string, code: string, mods: Partial<KeyPress> = {}): void => {
      registry.keyTest({ key, code, ctrlKey: false, metaKey: false, altKey: false, shiftKey: false, ...mods })?.perform();
    };
    press('1', 'Digit1');
    press('ぬ', 'Digit1'); // a JIS keyboard in kana mode: the physical key counts
    press('!', 'Digit1', { shiftKey: true }); // not a method key
    press('z', 'KeyZ', { ctrlKey: true });
    press('Z', 'KeyZ', { metaKey: true, shiftKey: true });
    press('z', 'KeyZ', { ctrlKey: true, altKey: true }); // nothing
    press('D', 'KeyD', { shiftKey: true });
    press('d', 'KeyD', { ctrlKey: true });
    press('?', 'Slash', { shiftKey: true });
    expect(performed).toEqual(['setPositionMethod', 'setPositionMethod', 'undo', 'redo', 'duplicateSelected', 'duplicateSelected', 'help.toggle']);
  });

  it('leaves keys to the focused field as both old listeners did', () => {
    // Plain keys (and Ctrl+D): kept by text fields, by a drop-down except Esc, by a slider its arrows.
    expect(fieldKeeps('text', 'all', 'Delete')).toBe(true);
    expect(fieldKeeps('select', 'all', 'w')).toBe(true);
    expect(fieldKeeps('select', 'all', 'Escape')).toBe(false);
    expect(fieldKeeps('control', 'all', 'ArrowLeft')).toBe(true);
    expect(fieldKeeps('control', 'all', 'Home')).toBe(false);
    expect(fieldKeeps(null, 'all', 'w')).toBe(false);
    // Undo and redo: kept by text fields only.
    expect(fieldKeeps('text', 'text', 'z')).toBe(true);
    expect(fieldKeeps('select', 'text', 'z')).toBe(false);
    expect(fieldKeeps('control', 'text', 'z')).toBe(false);
    // Save and open: never kept.
    expect(fieldKeeps('text', 'none', 's')).toBe(false);
    const { registry } = appRegistry();
    expect(ACTION_IDS.filter((id) => (registry.get(id).fieldsKeep ?? 'all') !== 'all')).toEqual(['undo', 'redo', 'save', 'open']);
    expect(ACTION_IDS.filter((id) => registry.get(id).inHelp)).toEqual(['escape', 'help']);
  });
});

describe('views made from the registry', () => {
  it('the help lists every action with keys, in the table order, with its description', () => {
    const { registry } = appRegistry();
    const rows = helpKeyRows(registry, english);
    expect(rows.map(([keys]) => keys)).toEqual(ACTION_IDS.filter((id) => BINDINGS[id].length > 0).map(shortcutText));
    const described = (id: ActionId, a: Action = registry.get(id)) => (a.description ?? a.label)(english);
    expect(rows.map(([, text]) => text)).toEqual(ACTION_IDS.filter((id) => BINDINGS[id].length > 0).map((id) => described(id)));
    // The rows the help showed before the table was one: the editor's keys, then the document's.
    expect(rows).toEqual([
      ['1', 'Position: Linear'], ['2', 'Position: Hermite'], ['3', 'Position: Bézier'], ['4', 'Position: B-spline'],
      ['5', 'Position: Interpolating B-spline'], ['6', 'Cycle Hermite tangents: Catmull-Rom → key front (+Z) → method 1 (next key difference) → method 2 (key direction) → no overshoot → TCB'],
      ['7', 'Orientation: None'], ['8', 'Orientation: Euler angles'], ['9', 'Orientation: Quaternion slerp'], ['Shift+9', 'Orientation: Quaternion squad'], ['0', 'Next Euler order'],
      ['A', 'Timing: keys at their times ↔ constant speed'], ['Shift+A', 'Cycle ease in / ease out: none → sine → constant acceleration'],
      ['Space', 'Play / pause'], ['Home', 'Jump to start'], ['End', 'Jump to end'], ['←', 'Step back 0.1 s'], ['→', 'Step forward 0.1 s'],
      ['I', 'Add a key (after the selected key, else at the end)'], ['D / Ctrl+D', 'Duplicate the selected key'],
      ['Delete / Backspace', 'Delete the selected key'], ['[', 'Select the previous key'], [']', 'Select the next key'],
      ['Esc', 'Deselect / close the help'], ['W', 'Gizmo: move'], ['E', 'Gizmo: rotate'], ['Q', 'Gizmo: local ↔ world axes'],
      ['S', 'Snapping on/off (0.25 / 15° / 0.1 s)'], ['T', 'Show/hide the trajectory'], ['K', 'Show/hide the keys'], ['L', 'Show/hide the labels'],
      ['C', 'Compare every method side by side (paths, ghosts, legend)'], ['P', 'Motion plots (position, speed, acceleration, angular speed)'],
      ['B', 'How the curve is built (control points, de Casteljau, basis, formula)'],
      ['U', 'See what UpdateModelMat computes (segment, s, weights, q, mat[16])'], ['Y', 'Check your report: open your program’s output and compare it with the right motion'],
      ['R', 'Keys at t = 1, 2, …, n s (as in the sample program)'], ['N', 'Number fields for the selected key (time, position, rotation)'],
      ['M', 'Export a video or GIF (for slides)'],
      ['F', 'Frame all keys'], ['X', 'Open the list of examples'], ['PageDown', 'Next example (a presenter’s clicker)'],
      ['PageUp', 'Previous example'], ['G', 'Presentation mode on/off (large text, thick lines)'], ['O', 'Load a model (OBJ or glTF)'],
      ['? / H', 'Show/hide this help'], ['Ctrl+Z', 'Undo'], ['Ctrl+Shift+Z / Ctrl+Y', 'Redo'], ['Ctrl+S', 'Save to a file (.json)'], ['Ctrl+O', 'Open a file (.json)'],
      ['V', 'Export glTF'],
    ]);
  });

  it('the toolbar has a button per laid-out action, with its icon, label and keys', () => {
    const { registry, performed } = appRegistry();
    const buttons = TOOLBAR.flatMap((group) => toolButtons(registry, group));
    expect(buttons.map((b) => b.className)).toEqual([
      'tool tool-addKey', 'tool tool-duplicateKey', 'tool tool-deleteKey',
      'tool tool-translate', 'tool tool-rotate', 'tool tool-toggleSpace', 'tool tool-toggleSnap',
      'tool tool-examples', 'tool tool-frameAll', 'tool tool-present',
      'tool tool-loadModel', 'tool tool-help',
      'tool tool-undo icon-only', 'tool tool-redo icon-only', 'tool tool-save icon-only', 'tool tool-open icon-only', 'tool tool-share', 'tool tool-embed',
    ]);
    for (const b of buttons) expect(b.icon, b.id).toBe(registry.get(b.id).icon);
    expect(toolWords(registry, 'addKey', english)).toEqual({ label: 'Add key', tooltip: 'Add key (I)' });
    expect(toolWords(registry, 'toggleSpace', english)).toEqual({ label: 'World space', tooltip: 'World space (Q)' });
    expect(toolWords(registry, 'redo', english)).toEqual({ label: 'Redo', tooltip: 'Redo (Ctrl+Shift+Z / Ctrl+Y)' });
    expect(toolWords(registry, 'share', english)).toEqual({ label: 'Share', tooltip: 'Share' });
    expect(['undo', 'redo', 'duplicateKey', 'deleteKey'].map((id) => registry.get(id as ActionId).enabled?.())).toEqual([false, true, false, false]);
    registry.perform('share');
    expect(performed).toEqual(['dialogs.share', 'shareUrl']);
  });

  it('the menu lists its actions by their menu labels and performs them', () => {
    const { registry, performed } = appRegistry();
    expect(MENU_ACTIONS.map((id) => menuEntryName(registry, id, english))).toEqual(['Load a model (OBJ / glTF)…', 'Back to the airplane', 'Export glTF (.glb / .gltf)…', 'Open motion from glTF…', 'Export video (MP4 / WebM) or GIF…']);
    for (const id of MENU_ACTIONS) registry.perform(id);
    expect(performed).toEqual(['openModelPicker', 'showDefaultModel', 'openExport', 'openMotion', 'openExport']);
  });

  it('the report folder lists the lecture\'s key tools and performs them', () => {
    const { registry, performed } = appRegistry();
    expect(HOMEWORK_MENU_ACTIONS.map((id) => menuEntryName(registry, id, english))).toEqual(['Keys at t = 1, 2, …, n', 'Type a key’s numbers…', 'Keys for the C++ program…', 'Inside UpdateModelMat (U)', 'Check your report (Y)']);
    for (const id of HOMEWORK_MENU_ACTIONS) registry.perform(id);
    expect(performed).toEqual(['lectureTimes', 'toggleFields', 'openCppExport', 'toggleInspector', 'toggleHomework']);
  });
});
