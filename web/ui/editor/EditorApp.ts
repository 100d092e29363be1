import 'virtual:strings/editor'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import type { Core } from '../../core/Core';
import { fromSavedDocument } from '../../state/persistence/documentIo';
import { EditorState } from '../../state/EditorState';
import { KeyCommands } from '../../state/document/KeyCommands';
import { SlotStorage } from '../../state/persistence/SlotStorage';
import { TabMemory } from '../../state/persistence/TabMemory';
import { readStartDocument } from '../../state/persistence/startDocument';
import { defaultDocument } from '../../state/document/StudioDocument';
import { UndoHistory } from '../../state/document/UndoHistory';
import type { ScreenArea } from '../../scene/Stage';
import type { StudioScene } from '../../scene/StudioScene';
import { Playback } from '../../state/Playback';
import { element, keyLabelText } from '../dom';
import { describeStage } from '../methodWords';
import { editRefusalMessage } from '../documentMessages';
import { DEFAULT_MODEL } from '../document/DocumentSession';
import { DocumentUi } from '../document/DocumentUi';
import { ActionRegistry } from './ActionRegistry';
import { editorActions } from './EditorActions';
import { HelpOverlay } from './HelpOverlay';
import { KeyTimeField } from './KeyTimeField';
import { Menu } from './Menu';
import { MethodBadge } from './MethodBadge';
import { TimingBadge } from './TimingBadge';
import { TimelinePassMarks } from './TimelinePassMarks';
import { ModelFileInput } from './ModelFileInput';
import { ModelImport } from './ModelImport';
import { KeyboardShortcuts } from './KeyboardShortcuts';
import { LectureKeyTools } from './LectureKeyTools';
import type { Localizer } from '../strings';
import { TeachingMenu } from '../teaching/TeachingMenu';
import { TeachingLoader } from '../teaching/TeachingLoader';
import { HomeworkLoader } from '../homework/HomeworkLoader';
import { Timeline } from '../Timeline';
import { Toast } from '../Toast';
import { Toolbar } from './Toolbar';
import { PanelDock } from '../PanelDock';
import { Preferences } from '../../state/Preferences';
import { PresentationMode } from './PresentationMode';
import { FirstUseHint } from './FirstUseHint';
import { ExamplesMenu } from './ExamplesMenu';
import { DisplayMenu } from './DisplayMenu';
import { createDocumentModel } from '../../app/DocumentModel';
import type { EditorScene } from './EditorScene';
import { VideoTools } from '../export/VideoTools';
import type { installTestHook } from '../../app/TestHook';
import { errorDetail } from '../../core/errorDetail';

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

/** The editor's 3D side's code (its chunk holds three.js). */
export type EditorSceneCode = typeof import('./EditorScene');

/**
 * The editor: wires the document store, the 3D scene and the UI together. The panels are built first, while
 * three.js (the last code of a start to arrive) is on its way; the 3D view follows when its code has come,
 * and only then does the page take input (the panels are inert until that).
 */
export class EditorApp {
  /** Settles when the 3D view is built and its frame loop runs (rejects if its code could not be fetched). */
  readonly started: Promise<void>;

  constructor(parts: EditorAppParts, sceneCode: Promise<EditorSceneCode>) {
    const { core, app, viewport, overlay, hook, localizer } = parts;
    const crowd: 'invalid' | null = parts.crowdInvalid ? 'invalid' : null;
    // State: the document (every edit through the store, which checks it and compiles its track), the editor.
    // The start document: a shared link, else the autosaved work (web/state/persistence/startDocument.ts).
    const storage = new SlotStorage();
    const tab = new TabMemory();
    const start = readStartDocument(location.hash, storage, tab);
    const store = createDocumentModel(core, start.document ? fromSavedDocument(start.document) : defaultDocument());
    const history = new UndoHistory(store);
    const editor = new EditorState();
    const keys = new KeyCommands(store, editor);
    const playback = new Playback(store.document.track.keys[0].time);
    // Messages have a row of the layout to themselves, between the overlay's panels and the timeline.
    const toast = new Toast(app, localizer);
    store.onRefused(({ error }) => toast.show(editRefusalMessage(localizer, error), 'error'));
    if (crowd === 'invalid') toast.show(localizer.t('crowd.invalid'), 'error'); // and the editor opens as usual

    // The 3D view, once its code has come. The panels reach it only from what the user does, which waits for it.
    let view: EditorScene | null = null;
    const sceneNow = (): StudioScene => {
      if (!view) throw new Error('the 3D view is not built yet');
      return view.scene;
    };

    // The panels dock beside the 3D view (or in a bottom sheet), and the camera frames the scene in what is left.
    let freeArea = null as ScreenArea | null; // the dock's callback writes it
    const placeFreeArea = (): void => {
      if (!view || !freeArea) return;
      const c = view.scene.stage.renderer.domElement.getBoundingClientRect();
      view.scene.stage.setFreeArea({ x: freeArea.x - c.left, y: freeArea.y - c.top, width: freeArea.width, height: freeArea.height });
    };
    const dock = new PanelDock(overlay, (area) => {
      freeArea = area;
      placeFreeArea();
    }, () => app.querySelector('.toasts'));
    const prefs = new Preferences();
    const presentation = new PresentationMode(prefs, dock);
    const hint = new FirstUseHint(dock.info, localizer, prefs);

    // The UI: one registry of actions, which the keys, the toolbar, the menu and the help read.
    const registry = new ActionRegistry();
    const help = new HelpOverlay(app, localizer, registry, (error) => toast.show(localizer.t('help.loadFailed', { detail: errorDetail(error) }), 'error'));
    // The teaching views: compare every method, plot the motion, show how the curve is built; the examples.
    // Their code comes on first use (TeachingLoader).
    const teaching = new TeachingLoader({
      core, store, dock, localizer,
      get scene() {
        return sceneNow();
      },
      loadFailed: (error, what) => toast.show(localizer.t(what === 'plots' ? 'teach.plotsLoadFailed' : 'teach.loadFailed', { detail: errorDetail(error) }), 'error'),
      seek: (time) => {
        playback.pause();
        playback.seek(time);
      },
      presetOpened: () => {
        keys.select(null);
        sceneNow().frameAll(store.document.track.keys);
        playback.seek(store.compiled.startTime);
        view?.runtime.playUnlessStill();
      },
    });
    const teachingMenu = new TeachingMenu(localizer, { set: (patch) => teaching.state.set(patch), openPreset: (id) => teaching.openPreset(id) });
    teaching.state.subscribe((fields) => teachingMenu.setState(fields));
    // Undo/redo, save/open, share, embed, autosave and the way back to the user's own work.
    const documents = new DocumentUi({
      app, overlay: dock.info, store, history, playback, toast, localizer, storage, tab, start,
      currentModel: () => sceneNow().currentModel, startTime: () => store.compiled.startTime,
      pose: (time, out) => store.compiled.sample(time, out),
    });
    registry.register(documents.actions);

    // Models from files (OBJ, glTF); their readers come on first use.
    const models = new ModelImport({
      localizer, toast,
      show: (model) => {
        sceneNow().setModel(model);
        documents.session.modelShown(null);
      },
    });
    const importModel = (files: File[]) => models.open(files);
    // Dropped files: a .json document opens, model files load (web/ui/document/DocumentFileIo.ts sorts them).
    // The report tools (the UpdateModelMat inspector, the check of a program's output), their code on first use;
    // a program's output among dropped or picked files goes to the check before the document and model readers.
    const homework = new HomeworkLoader({
      exportKeys: () => registry.perform('exportCpp'),
      store, localizer, place: (column) => dock.add({ element: column }), notify: (text, kind) => toast.show(text, kind),
      get scene() {
        return sceneNow();
      },
      seek: (time) => {
        playback.pause();
        playback.seek(time);
      },
    });
    // The model's picker asked for a model: only a drop can be a program's output.
    const openFiles = async (files: File[], via: 'picker' | 'drop'): Promise<void> => {
      const rest = via === 'drop' ? await homework.claimOutputs(files) : files;
      if (rest.length > 0) await documents.session.openFiles(rest, (models) => void importModel(models));
    };
    let fileInput: ModelFileInput | null = null;

    // The lecture's key tools: the keys at t = 1 … n, the selected key's numbers, the keys for the C++ program.
    const lecture = new LectureKeyTools({
      store, keys, localizer, app, place: (panel) => dock.add({ element: panel }), selected: () => editor.selected,
      notify: (text, kind) => toast.show(text, kind),
    });
    // The video and GIF export films the view as shown, frame by frame; its code comes on first use.
    const video = new VideoTools({
      parent: app, localizer, toast,
      source: () => {
        const { runtime, scene } = view!;
        const { time, playing } = playback;
        return {
          stage: scene.stage, start: runtime.startTime, end: runtime.endTime, track: store.document.track,
          showFrame: (t) => {
            runtime.hold(true);
            runtime.showFrame(t);
          },
          restore: () => {
            runtime.hold(false);
            runtime.showFrame(time);
            if (playing) runtime.play();
          },
        };
      },
    });
    registry.register(editorActions({
      store, editor, keys, playback, help, teaching, homework, keyTools: lecture, video,
      span: () => ({ start: store.compiled.startTime, end: store.compiled.endTime }),
      openModelPicker: () => fileInput?.open(),
      openExamples: () => examples.toggle(toolbar.anchorFor('examples')),
      presentation,
      frameAll: () => {
        sceneNow().frameAll(store.document.track.keys);
        documents.session.viewChanged();
      },
      snapChanged: (on) => toast.show(localizer.t('notice.snap', { state: localizer.t(on ? 'state.on' : 'state.off') }), 'info'),
      showDefaultModel: () => {
        view?.showBuiltinModel(DEFAULT_MODEL);
        documents.session.modelShown(DEFAULT_MODEL);
        toast.show(localizer.t('model.default'), 'info');
      },
    }));
    const toolbar = new Toolbar(overlay, localizer, registry);
    overlay.prepend(toolbar.root); // first in the keyboard's order
    history.subscribe(() => toolbar.refresh());
    const examples = new ExamplesMenu(overlay, localizer, (id) => teaching.openPreset(id));
    const badge = new MethodBadge(dock.info, localizer);
    const timingBadge = new TimingBadge(badge.root, localizer);
    const display = new DisplayMenu(localizer, prefs, presentation);
    presentation.onChange(() => {
      toolbar.refresh();
      display.refresh();
    });
    const settings = element('div', 'dock-settings');
    const menu = new Menu(settings, localizer, registry, {
      edit: (edit) => store.apply(edit),
      preview: (edit) => store.preview(edit),
      commit: () => store.commit(),
      setLanguage: (language) => (localizer.language = language),
      extend: (gui) => {
        teachingMenu.build(gui);
        display.build(gui);
      },
    });
    dock.add({ element: settings, isOpen: () => menu.isOpen, fold: () => menu.fold() });
    const timeline = new Timeline(app, localizer, {
      seek: (time) => {
        playback.pause();
        playback.seek(time);
      },
      selectKey: (index) => keys.select(index),
      dragKeyTime: (index, time) => store.preview({ type: 'retimeKey', index, time, clamp: true }),
      releaseKeyTime: () => store.commit(),
      playPause: () => registry.perform('playPause'),
      toStart: () => registry.perform('toStart'),
      toEnd: () => registry.perform('toEnd'),
    });
    const keyTime = new KeyTimeField(localizer, (index, time) => store.apply({ type: 'retimeKey', index, time, clamp: false }));
    timeline.root.append(keyTime.root);
    const passMarks = new TimelinePassMarks(timeline);

    const show = (): void => {
      keys.keepSelectionValid();
      const doc = store.document;
      if (view) {
        view.scene.show(doc, store.compiled, editor.value);
        view.tools.show(doc.track, editor.value);
      }
      lecture.show(doc.track, editor.selected);
      view?.runtime.pose();
      timeline.setKeys(doc.track.keys, editor.selected);
      keyTime.show(doc.track.keys, editor.selected);
      passMarks.set(doc.track);
      timeline.setSnap(editor.value.snap);
      menu.setDocument(doc);
      toolbar.refresh();
      badge.setTrack(doc.track);
      timingBadge.setTrack(doc.track);
      if (view) describeStage(view.scene.stage.renderer.domElement, localizer, doc.track);
    };
    store.subscribe(show);
    editor.subscribe(show);
    show();
    // The page's one forced layout at start, once the panels are built (the toolbar fitted itself to its row when
    // it was made, on a smaller page): the free area the first frame is framed in.
    dock.layout();
    const waiting = [overlay, timeline.root];
    for (const part of waiting) part.inert = true;
    const sceneLoading = element('p', 'stage-loading', localizer.t('app.sceneLoading'));
    sceneLoading.setAttribute('role', 'status');
    if (freeArea) {
      // In the middle of what the panels leave free, where the view will be framed (the viewport is the page's).
      sceneLoading.style.left = `${freeArea.x + freeArea.width / 2}px`;
      sceneLoading.style.top = `${freeArea.y + freeArea.height / 2}px`;
    }
    viewport.append(sceneLoading);

    this.started = sceneCode.then(({ EditorScene }) => {
      sceneLoading.remove();
      const built = new EditorScene({
        viewport, store, editor, playback, model: DEFAULT_MODEL,
        labeler: (i, t) => keyLabelText(localizer, i, t),
        handlers: {
          onMove: (index, position) => store.preview({ type: 'moveKey', index, position }),
          onRotate: (index, rotation) => store.preview({ type: 'rotateKey', index, rotation }),
          onRelease: () => store.commit(),
          onKey: (index) => keys.select(index),
          onGround: (x, z, restingHeight) => {
            keys.addAt(x, z, restingHeight);
            hint.done();
          },
          onNothing: () => keys.select(null),
        },
        gizmoLoadFailed: (error) => toast.show(localizer.t('keyTools.gizmoLoadFailed', { detail: errorDetail(error) }), 'error'),
      });
      view = built;
      const { runtime, scene, tools } = built;
      built.followLook(presentation);
      documents.attach({ stage: scene.stage, showBuiltinModel: (name) => built.showBuiltinModel(name) });
      placeFreeArea();
      runtime.onPose(() => timeline.setTime(playback.time, playback.playing));
      runtime.onFrame((time) => {
        timeline.setTime(time, playback.playing);
        teaching.frame(time);
        homework.frame(time);
      });
      fileInput = new ModelFileInput(app, localizer, (files, via) => void openFiles(files, via));
      new KeyboardShortcuts(registry, () => (help.isOpen ? 'help' : documents.dialogOpen || lecture.dialogOpen || video.dialogOpen ? 'dialog' : null));
      localizer.bind(() => {
        scene.markers.relabel();
        describeStage(scene.stage.renderer.domElement, localizer, store.document.track);
      });
      show();
      // A document without a camera of its own opens framed in the free area (a phone's portrait view too).
      if (!start.document?.camera) scene.frameAll(store.document.track.keys);
      if (new URLSearchParams(location.search).has('present')) presentation.set(true);
      hook.connect(runtime.readers({
        savedDocument: () => documents.session.current,
        selectedKey: () => editor.selected,
        language: () => localizer.language,
        gizmoHandleScreenPosition: (axis) => tools.translateHandleScreenPosition(axis),
        playheadScreenPosition: () => timeline.playheadScreenPosition(),
        timelineTimeToScreenX: (t) => timeline.timeToScreenX(t),
        timelineKeyScreenPosition: (i) => timeline.keyScreenPosition(i),
        teaching: () => teaching.snapshot(),
        teachingLoading: () => teaching.loading,
        homework: () => homework.homeworkSnapshot(),
        inspector: () => homework.inspectorSnapshot(),
        homeworkLoading: () => homework.loading,
      }));
      for (const part of waiting) part.inert = false;
      // A newcomer sees motion at once; info messages shown while loading start their time with the first frame.
      runtime.run(() => {
        hook.firstFrame();
        toast.firstFrameDrawn();
        // The gizmo's code comes after the first frame; the app is ready for a test once it can drag.
        void tools.load().then(() => hook.resolve());
      });
    });
  }
}
