import { EULER_ORDERS, ORIENTATION_METHODS, POSITION_METHODS } from '../../core/types';
import type { DocumentStore } from '../../state/document/DocumentStore';
import type { EditorState } from '../../state/EditorState';
import type { KeyCommands } from '../../state/document/KeyCommands';
import type { Playback } from '../../state/Playback';
import type { ViewOptions } from '../../state/document/StudioDocument';
import type { ActionTable } from './actions';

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
  readonly frameAll: () => void;
  /** Tells the user that snapping was turned on or off. */
  readonly snapChanged: (on: boolean) => void;
  /** The teaching views' switches (web/ui/teaching/TeachingViews.ts). */
  readonly teaching: { toggleCompare(): void; togglePlots(): void; toggleConstruction(): void };
}

/** What every action does: the one table shared by the shortcuts, the toolbar and the help. */
export function createActions(d: ActionDeps): ActionTable {
  const { store, editor, keys, playback } = d;
  const track = () => store.document.track;
  const toggleView = (option: keyof Pick<ViewOptions, 'showTrajectory' | 'showKeys' | 'showLabels'>) => () =>
    store.apply({ type: 'setView', options: { [option]: !store.document.view[option] } });
  const seek = (time: number) => {
    const { start, end } = d.span();
    playback.pause();
    playback.seek(Math.min(end, Math.max(Math.min(0, start), time)));
  };

  return {
    ...perValue('position', POSITION_METHODS, (method) => store.apply({ type: 'setPositionMethod', method })),
    ...perValue('orientation', ORIENTATION_METHODS, (method) => store.apply({ type: 'setOrientationMethod', method })),
    toggleTangents: () => store.apply({ type: 'setTangentMode', mode: track().tangents === 'forward-axis' ? 'catmull-rom' : 'forward-axis' }),
    cycleEulerOrder: () => {
      const i = EULER_ORDERS.indexOf(track().eulerOrder ?? 'XYZ');
      store.apply({ type: 'setEulerOrder', order: EULER_ORDERS[(i + 1) % EULER_ORDERS.length] });
    },
    playPause: () => {
      const { start, end } = d.span();
      if (playback.playing) playback.pause();
      else playback.play(start, end);
    },
    toStart: () => seek(d.span().start),
    toEnd: () => seek(d.span().end),
    stepBack: () => seek(playback.time - TIME_STEP_KEY),
    stepForward: () => seek(playback.time + TIME_STEP_KEY),
    addKey: () => keys.addNearby(),
    duplicateKey: () => keys.duplicateSelected(),
    deleteKey: () => keys.deleteSelected(),
    previousKey: () => keys.selectRelative(-1),
    nextKey: () => keys.selectRelative(1),
    escape: () => (d.help.isOpen ? d.help.close() : keys.select(null)),
    translate: () => editor.set({ gizmoMode: 'translate' }),
    rotate: () => editor.set({ gizmoMode: 'rotate' }),
    toggleSpace: () => editor.set({ gizmoSpace: editor.value.gizmoSpace === 'local' ? 'world' : 'local' }),
    toggleSnap: () => {
      editor.set({ snap: !editor.value.snap });
      d.snapChanged(editor.value.snap);
    },
    toggleTrajectory: toggleView('showTrajectory'),
    toggleKeys: toggleView('showKeys'),
    toggleLabels: toggleView('showLabels'),
    toggleCompare: () => d.teaching.toggleCompare(),
    togglePlots: () => d.teaching.togglePlots(),
    toggleConstruction: () => d.teaching.toggleConstruction(),
    frameAll: d.frameAll,
    loadModel: d.openModelPicker,
    help: () => d.help.toggle(),
  };
}

/** One action `prefix:value` per value (the method keys). */
function perValue<P extends string, V extends string>(prefix: P, values: readonly V[], run: (value: V) => void): Record<`${P}:${V}`, () => void> {
  const actions = {} as Record<`${P}:${V}`, () => void>;
  for (const value of values) actions[`${prefix}:${value}`] = () => run(value);
  return actions;
}
