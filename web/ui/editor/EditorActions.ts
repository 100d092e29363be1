import { EASES, EULER_ORDERS, KEYS_TIMING, ORIENTATION_METHODS, POSITION_METHODS, TANGENT_MODES, TIMING_MODES, resolvedMethods } from '../../core/types';
import type { DocumentStore } from '../../state/document/DocumentStore';
import type { EditorState } from '../../state/EditorState';
import type { KeyCommands } from '../../state/document/KeyCommands';
import type { Playback } from '../../state/Playback';
import type { ViewOptions } from '../../state/document/StudioDocument';
import type { Action, Actions } from './ActionRegistry';
import { perValue, type EditorActionId } from './actionTable';
import type { IconName } from '../icons';
import type { Localizer, StringId } from '../strings';

/** How far the arrow keys step the playhead (seconds). */
const TIME_STEP_KEY = 0.1;

export interface ActionDeps {
  readonly store: DocumentStore;
  readonly editor: EditorState;
  readonly keys: KeyCommands;
  readonly playback: Playback;
  /** The animated time span (first to last key). */
  readonly span: () => { start: number; end: number };
  readonly help: { readonly isOpen: boolean; toggle(): void; close(): void };
  readonly openModelPicker: () => void;
  /** Shows the built-in airplane again. */
  readonly showDefaultModel: () => void;
  readonly frameAll: () => void;
  /** Tells the user that snapping was turned on or off. */
  readonly snapChanged: (on: boolean) => void;
  /** The teaching views' switches (web/ui/teaching/TeachingLoader.ts: they work before the views' code has arrived). */
  /** The report tools' panels (web/ui/homework/HomeworkLoader.ts): the UpdateModelMat inspector, the check of a program's output. */
  readonly homework: { toggleInspector(): void; toggleHomework(): void; readonly inspectorOpen: boolean; readonly homeworkOpen: boolean };
  readonly teaching: { toggleCompare(): void; togglePlots(): void; toggleConstruction(): void; stepPreset(step: 1 | -1): void };
  /** Opens the examples' list under its toolbar button. */
  readonly openExamples: () => void;
  /** Presentation mode (web/ui/editor/PresentationMode.ts). */
  readonly presentation: { toggle(): void; readonly active: boolean };
  /** The lecture's key tools: keys at t = 1 … n, the selected key's number fields, the keys for the C++ program. */
  readonly keyTools: { lectureTimes(): void; toggleFields(): void; readonly fieldsOpen: boolean; openCppExport(): void };
  /** The video and GIF export (its dialog loads on first use). */
  readonly video: { openExport(): Promise<void> };
}

/** The actions with a help text of their own, `action.<id>` in the strings. */
type Described = { [K in EditorActionId]: `action.${K}` extends StringId ? K : never }[EditorActionId];

/** An action the help describes as `action.<id>`, with a shorter toolbar label when it has a button. */
function act(id: Described, perform: () => void, tool?: { icon: IconName; label: StringId | ((l: Localizer) => string) }): Action {
  const description = (l: Localizer) => l.t(`action.${id}`);
  if (!tool) return { perform, label: description };
  const label = tool.label;
  return { perform, description, icon: tool.icon, label: typeof label === 'string' ? (l) => l.t(label) : label };
}

/** What the editor's own actions do, with their words and icons (their keys: actionTable.ts). */
export function editorActions(d: ActionDeps): Actions<EditorActionId> {
  const { store, editor, keys, playback } = d;
  const track = () => store.document.track;
  const toggleView = (option: keyof Pick<ViewOptions, 'showTrajectory' | 'showKeys' | 'showLabels'>) => () =>
    store.apply({ type: 'setView', options: { [option]: !store.document.view[option] } });
  const seek = (time: number) => {
    const { start, end } = d.span();
    playback.pause();
    playback.seek(Math.min(end, Math.max(Math.min(0, start), time)));
  };
  const noSelection = () => editor.selected === null;

  return {
    ...perValue('position', POSITION_METHODS, (method): Action => {
      const label = (l: Localizer) => l.t('action.position', { method: l.t(`position.${method}`) });
      return { perform: () => store.apply({ type: 'setPositionMethod', method }), label };
    }),
    ...perValue('orientation', ORIENTATION_METHODS, (method): Action => {
      const label = (l: Localizer) => l.t('action.orientation', { method: l.t(`orientation.${method}`) });
      return { perform: () => store.apply({ type: 'setOrientationMethod', method }), label };
    }),
    toggleTangents: act('toggleTangents', () =>
      store.apply({ type: 'setTangentMode', mode: nextInCycle(TANGENT_MODES, resolvedMethods(track()).tangents) })),
    cycleEulerOrder: act('cycleEulerOrder', () =>
      store.apply({ type: 'setEulerOrder', order: nextInCycle(EULER_ORDERS, resolvedMethods(track()).eulerOrder) })),
    cycleTiming: act('cycleTiming', () =>
      store.apply({ type: 'setTiming', timing: { mode: nextInCycle(TIMING_MODES, (track().timing ?? KEYS_TIMING).mode) } })),
    cycleEase: act('cycleEase', () =>
      store.apply({ type: 'setTiming', timing: { ease: nextInCycle(EASES, (track().timing ?? KEYS_TIMING).ease) } })),
    playPause: act('playPause', () => {
      const { start, end } = d.span();
      if (playback.playing) playback.pause();
      else playback.play(start, end);
    }),
    toStart: act('toStart', () => seek(d.span().start)),
    toEnd: act('toEnd', () => seek(d.span().end)),
    stepBack: act('stepBack', () => seek(playback.time - TIME_STEP_KEY)),
    stepForward: act('stepForward', () => seek(playback.time + TIME_STEP_KEY)),
    addKey: act('addKey', () => keys.addNearby(), { icon: 'add', label: 'tool.addKey' }),
    duplicateKey: { ...act('duplicateKey', () => keys.duplicateSelected(), { icon: 'duplicate', label: 'tool.duplicate' }), enabled: () => !noSelection() },
    deleteKey: {
      ...act('deleteKey', () => keys.deleteSelected(), { icon: 'delete', label: 'tool.delete' }),
      enabled: () => !noSelection() && track().keys.length > 1,
    },
    previousKey: act('previousKey', () => keys.selectRelative(-1)),
    nextKey: act('nextKey', () => keys.selectRelative(1)),
    escape: { ...act('escape', () => (d.help.isOpen ? d.help.close() : keys.select(null))), inHelp: true },
    translate: { ...act('translate', () => editor.set({ gizmoMode: 'translate' }), { icon: 'move', label: 'tool.translate' }), active: () => editor.value.gizmoMode === 'translate' },
    rotate: { ...act('rotate', () => editor.set({ gizmoMode: 'rotate' }), { icon: 'rotate', label: 'tool.rotate' }), active: () => editor.value.gizmoMode === 'rotate' },
    toggleSpace: act('toggleSpace', () => editor.set({ gizmoSpace: editor.value.gizmoSpace === 'local' ? 'world' : 'local' }), {
      icon: 'axes',
      label: (l) => l.t(editor.value.gizmoSpace === 'local' ? 'tool.local' : 'tool.world'),
    }),
    toggleSnap: {
      ...act('toggleSnap', () => {
        editor.set({ snap: !editor.value.snap });
        d.snapChanged(editor.value.snap);
      }, { icon: 'snap', label: 'tool.snap' }),
      active: () => editor.value.snap,
    },
    toggleTrajectory: act('toggleTrajectory', toggleView('showTrajectory')),
    toggleKeys: act('toggleKeys', toggleView('showKeys')),
    toggleLabels: act('toggleLabels', toggleView('showLabels')),
    toggleCompare: act('toggleCompare', () => d.teaching.toggleCompare()),
    togglePlots: act('togglePlots', () => d.teaching.togglePlots()),
    toggleConstruction: act('toggleConstruction', () => d.teaching.toggleConstruction()),
    toggleInspector: { ...act('toggleInspector', () => d.homework.toggleInspector()), menuLabel: 'menu.inspector', active: () => d.homework.inspectorOpen },
    toggleHomework: { ...act('toggleHomework', () => d.homework.toggleHomework()), menuLabel: 'menu.checkOutput', active: () => d.homework.homeworkOpen },
    lectureTimes: { ...act('lectureTimes', () => d.keyTools.lectureTimes()), menuLabel: 'menu.lectureTimes' },
    toggleKeyFields: { ...act('toggleKeyFields', () => d.keyTools.toggleFields()), menuLabel: 'menu.keyFields', active: () => d.keyTools.fieldsOpen },
    exportCpp: { ...act('exportCpp', () => d.keyTools.openCppExport()), menuLabel: 'menu.exportCpp' },
    exportVideo: { ...act('exportVideo', () => void d.video.openExport()), menuLabel: 'menu.exportVideo' },
    frameAll: act('frameAll', d.frameAll, { icon: 'frame', label: 'tool.frameAll' }),
    examples: act('examples', d.openExamples, { icon: 'examples', label: 'tool.examples' }),
    nextExample: act('nextExample', () => d.teaching.stepPreset(1)),
    previousExample: act('previousExample', () => d.teaching.stepPreset(-1)),
    present: { ...act('present', () => d.presentation.toggle(), { icon: 'present', label: 'tool.present' }), active: () => d.presentation.active },
    loadModel: { ...act('loadModel', d.openModelPicker, { icon: 'upload', label: 'tool.loadModel' }), menuLabel: 'menu.loadModel' },
    defaultModel: { perform: d.showDefaultModel, label: (l) => l.t('menu.defaultModel'), menuLabel: 'menu.defaultModel' },
    help: { ...act('help', () => d.help.toggle(), { icon: 'help', label: 'tool.help' }), inHelp: true },
  };
}

/** The value after `current` in `values`, wrapping around. */
function nextInCycle<T>(values: readonly T[], current: T): T {
  return values[(values.indexOf(current) + 1) % values.length];
}
