import type { Core } from '../../core/Core';
import { ObjModelLoader } from '../../scene/ObjModelLoader';
import { StudioScene } from '../../scene/StudioScene';
import { TrackSampler } from '../../app/TrackSampler';
import { fromSavedDocument } from '../../state/persistence/documentIo';
import { DocumentStore } from '../../state/document/DocumentStore';
import { EditorState } from '../../state/EditorState';
import { KeyCommands } from '../../state/document/KeyCommands';
import { Playback } from '../../state/Playback';
import { checkSavable } from '../../state/persistence/savableDocument';
import { SlotStorage } from '../../state/persistence/SlotStorage';
import { TabMemory } from '../../state/persistence/TabMemory';
import { readStartDocument } from '../../state/persistence/startDocument';
import { copyDocument, defaultDocument } from '../../state/document/StudioDocument';
import { UndoHistory } from '../../state/document/UndoHistory';
import { createBuiltinModel } from '../../scene/builtinModels';
import { formatSeconds } from '../dom';
import { editRefusalMessage } from '../documentMessages';
import { DEFAULT_MODEL } from '../document/DocumentSession';
import { DocumentUi } from '../document/DocumentUi';
import { ActionRegistry } from './ActionRegistry';
import { editorActions } from './EditorActions';
import { HelpOverlay } from './HelpOverlay';
import { Menu } from './Menu';
import { MethodBadge } from './MethodBadge';
import { modelErrorMessage } from '../messages';
import { ModelFileInput } from './ModelFileInput';
import { KeyboardShortcuts } from './KeyboardShortcuts';
import type { Localizer } from '../strings';
import { TeachingMenu } from '../teaching/TeachingMenu';
import { TeachingViews } from '../teaching/TeachingViews';
import { Timeline } from '../Timeline';
import { Toast } from '../Toast';
import { Toolbar } from './Toolbar';
import { readCamera } from '../../scene/stageCamera';
import type { installTestHook } from '../../app/TestHook';

export interface EditorAppParts {
  readonly core: Core;
  readonly app: HTMLElement;
  readonly viewport: HTMLElement;
  readonly overlay: HTMLElement;
  readonly hook: ReturnType<typeof installTestHook>;
  readonly localizer: Localizer;
  /** `?crowd=` with a count the crowd page cannot show: the editor opens with a message. */
  readonly crowdInvalid: boolean;
}

/** The editor: wires the document store, the 3D scene and the UI together. */
export class EditorApp {
  constructor(parts: EditorAppParts) {
    const { core, app, viewport, overlay, hook, localizer } = parts;
    const crowd: 'invalid' | null = parts.crowdInvalid ? 'invalid' : null;
    // State: the document (every edit through the store, checked by compiling it), the editor, the playhead.
    const sampler = new TrackSampler(core);
    // The start document: a shared link, else the autosaved work (web/state/persistence/startDocument.ts). Every document
    // the store holds passes the format's validator too, so it can always be autosaved and opened again.
    const storage = new SlotStorage();
    const tab = new TabMemory();
    const start = readStartDocument(location.hash, storage, tab);
    const store = new DocumentStore(start.document ? fromSavedDocument(start.document) : defaultDocument(), (doc) => {
      checkSavable(doc);
      sampler.use(doc.track);
    });
    const history = new UndoHistory(store);
    const editor = new EditorState();
    const playback = new Playback(store.document.track.keys[0].time);
    const keys = new KeyCommands(store, editor);
    // Messages have a row of the layout to themselves, between the overlay's panels and the timeline.
    const toast = new Toast(app, localizer);
    store.onRefused(({ error }) => toast.show(editRefusalMessage(localizer, error), 'error'));
    if (crowd === 'invalid') toast.show(localizer.t('crowd.invalid'), 'error'); // and the editor opens as usual

    // The 3D scene.
    const scene = new StudioScene(viewport, sampler, (i, t) => localizer.t('key.label', { n: i + 1, t: formatSeconds(t) }), {
      onMove: (index, position) => store.preview({ type: 'moveKey', index, position }),
      onRotate: (index, rotation) => store.preview({ type: 'rotateKey', index, rotation }),
      onRelease: () => store.commit(),
      onKey: (index) => keys.select(index),
      onGround: (x, z) => keys.addAt(x, z, scene.restingHeight()),
      onNothing: () => {},
    });
    const defaultModel = () => createBuiltinModel(DEFAULT_MODEL)!;
    scene.setModel(defaultModel());

    // Models from files.
    const loader = new ObjModelLoader();
    const importModel = async (files: File[]): Promise<void> => {
      try {
        const loaded = await loader.load(files);
        scene.setModel(loaded.model);
        documents.session.modelShown(null);
        toast.show(localizer.t('model.loaded', { name: loaded.name }), 'info');
        if (loaded.brokenMaterialFile) toast.show(localizer.t('model.mtlBroken', { name: loaded.brokenMaterialFile }), 'error');
      } catch (error) {
        toast.show(modelErrorMessage(localizer, error), 'error');
      }
    };
    // Dropped files: a .json document opens, model files load (web/ui/document/DocumentFileIo.ts sorts them).
    const fileInput = new ModelFileInput(app, localizer, (files) => void documents.session.openFiles(files, (models) => void importModel(models)));

    // The UI: one registry of actions, which the keys, the toolbar, the menu and the help read.
    const registry = new ActionRegistry();
    const help = new HelpOverlay(app, localizer, registry);
    // The teaching views: compare every method, plot the motion, show how the curve is built; the examples.
    const teaching = new TeachingViews({
      core, store, scene, overlay, localizer,
      seek: (time) => {
        playback.pause();
        playback.seek(time);
      },
      presetOpened: () => {
        keys.select(null);
        scene.frameAll(store.document.track.keys);
        playback.seek(sampler.startTime);
        playback.play(sampler.startTime, sampler.endTime);
      },
    });
    const teachingMenu = new TeachingMenu(localizer, { set: (patch) => teaching.state.set(patch), openPreset: (id) => teaching.openPreset(id) });
    teaching.state.subscribe((fields) => teachingMenu.setState(fields));
    // Undo/redo, save/open, share, embed, autosave and the way back to the user's own work.
    const documents = new DocumentUi({
      app, overlay, store, history, playback, stage: scene.stage, toast, localizer, storage, tab, start,
      showModel: (model) => scene.setModel(model), startTime: () => sampler.startTime,
    });
    registry.register(documents.actions);
    registry.register(editorActions({
      store, editor, keys, playback, help, teaching,
      span: () => ({ start: sampler.startTime, end: sampler.endTime }),
      openModelPicker: () => fileInput.open(),
      frameAll: () => scene.frameAll(store.document.track.keys),
      snapChanged: (on) => toast.show(localizer.t('notice.snap', { state: localizer.t(on ? 'state.on' : 'state.off') }), 'info'),
      showDefaultModel: () => {
        scene.setModel(defaultModel());
        documents.session.modelShown(DEFAULT_MODEL);
        toast.show(localizer.t('model.default'), 'info');
      },
    }));
    new KeyboardShortcuts(registry, () => (help.isOpen ? 'help' : documents.dialogOpen ? 'dialog' : null));
    const toolbar = new Toolbar(overlay, localizer, registry);
    history.subscribe(() => toolbar.refresh());
    const badge = new MethodBadge(overlay, localizer);
    const menu = new Menu(overlay, localizer, registry, {
      edit: (edit) => store.apply(edit),
      preview: (edit) => store.preview(edit),
      commit: () => store.commit(),
      setLanguage: (language) => (localizer.language = language),
      extend: (gui) => teachingMenu.build(gui),
    });
    const timeline = new Timeline(app, localizer, {
      seek: (time) => {
        playback.pause();
        playback.seek(time);
      },
      selectKey: (index) => keys.select(index),
      dragKeyTime: (index, time) => store.preview({ type: 'retimeKey', index, time, clamp: true }),
      releaseKeyTime: () => store.commit(),
      typeKeyTime: (index, time) => store.apply({ type: 'retimeKey', index, time, clamp: false }),
      playPause: () => registry.perform('playPause'),
      toStart: () => registry.perform('toStart'),
      toEnd: () => registry.perform('toEnd'),
    });

    // The shown pose follows the time and the track at once (not a frame later), so what a reader sees is current.
    let shownTime = NaN;
    let shownTrack: unknown = null;
    const pose = (): void => {
      const track = store.document.track;
      if (playback.time === shownTime && track === shownTrack) return;
      scene.showTime(playback.time);
      timeline.setTime(playback.time, playback.playing);
      shownTime = playback.time;
      shownTrack = track;
    };
    playback.onSeeked(pose);

    const show = (): void => {
      keys.keepSelectionValid();
      const doc = store.document;
      scene.show(doc, editor.value);
      pose();
      timeline.setKeys(doc.track.keys, editor.selected);
      timeline.setSnap(editor.value.snap);
      menu.setDocument(doc);
      toolbar.refresh();
      badge.setTrack(doc.track);
    };
    store.subscribe(show);
    editor.subscribe(show);
    localizer.bind(() => scene.markers.relabel());
    show();
    // A newcomer sees motion at once (unless the system asks for less motion).
    if (!window.matchMedia('(prefers-reduced-motion: reduce)').matches) playback.play(sampler.startTime, sampler.endTime);

    // Every frame: advance the playhead, pose the object from the core, draw if anything changed.
    let last = performance.now();
    let firstFrame = true;
    scene.stage.renderer.setAnimationLoop((now: number) => {
      const dt = Math.min(0.25, Math.max(0, (now - last) / 1000)); // no leap after a hidden tab
      last = now;
      const view = store.document.view;
      playback.advance(dt, sampler.startTime, sampler.endTime, view.playbackSpeed, view.loop);
      pose();
      timeline.setTime(playback.time, playback.playing);
      teaching.frame(playback.time);
      if (scene.render() && firstFrame) {
        firstFrame = false;
        toast.firstFrameDrawn(); // info messages shown while loading start their time now
        hook.resolve();
      }
    });

    const stage = scene.stage;
    const screen = (x: number, y: number, z: number) => stage.worldToScreen(x, y, z, { x: 0, y: 0 });
    hook.connect({
      document: () => copyDocument(store.document),
      savedDocument: () => documents.session.current,
      camera: () => readCamera(stage) ?? null,
      time: () => playback.time,
      playing: () => playback.playing,
      selectedKey: () => editor.selected,
      language: () => localizer.language,
      animatedMatrix: () => Array.from(scene.animated.matrix.elements),
      sampleCore: (time) => Array.from(sampler.sample(time, new Float64Array(16))),
      keyScreenPosition: (i) => {
        const key = store.document.track.keys[i];
        return key ? screen(...key.position) : null;
      },
      worldToScreen: ([x, y, z]) => screen(x, y, z),
      groundToScreen: (x, z) => screen(x, 0, z),
      gizmoHandleScreenPosition: (axis) => scene.gizmo.translateHandleScreenPosition(axis),
      playheadScreenPosition: () => timeline.playheadScreenPosition(),
      timelineTimeToScreenX: (t) => timeline.timeToScreenX(t),
      timelineKeyScreenPosition: (i) => timeline.keyScreenPosition(i),
      teaching: () => teaching.snapshot(),
    });
  }
}
