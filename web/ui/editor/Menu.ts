import GUI, { type Controller } from 'lil-gui';
import { EASES, EASE_SCOPES, EULER_ORDERS, KEYS_TIMING, ORIENTATION_METHODS, POSITION_METHODS, resolvedMethods, TANGENT_MODES, TIMING_MODES } from '../../core/types';
import type { Edit } from '../../state/document/Edit';
import { MAX_PLAYBACK_SPEED, MIN_PLAYBACK_SPEED, type StudioDocument } from '../../state/document/StudioDocument';
import type { ActionRegistry } from './ActionRegistry';
import type { ActionId } from './actionTable';
import { LANGUAGE_NAMES, LANGUAGES, type Language, type Localizer, type StringId } from '../strings';

export interface MenuHandlers {
  edit(edit: Edit): void;
  /** One moment of a continuous edit (the speed slider while it moves); `commit` ends it, as one undo step. */
  preview(edit: Edit): void;
  commit(): void;
  setLanguage(language: Language): void;
  /** Adds more folders (the teaching views'), on every rebuild, before the language choice. */
  extend?(gui: GUI): void;
}

/** The actions the "Model" folder lists as buttons (named by their `menuLabel`). */
export const MENU_ACTIONS: readonly ActionId[] = ['loadModel', 'defaultModel', 'exportGltf', 'openGltfMotion', 'exportVideo'];
/** The actions the "Report" folder lists (the lecture's homework). */
export const HOMEWORK_MENU_ACTIONS: readonly ActionId[] = ['lectureTimes', 'toggleKeyFields', 'exportCpp', 'toggleInspector', 'toggleHomework'];

/** A menu entry's name: the action's `menuLabel`. */
export function menuEntryName(registry: ActionRegistry, id: ActionId, l: Localizer): string {
  const name = registry.get(id).menuLabel;
  if (!name) throw new Error(`action ${id} has no menu label`);
  return l.t(name);
}

/** Options as lil-gui wants them: { shown label: value }. */
function choices<T extends string>(values: readonly T[], label: (v: T) => string): Record<string, T> {
  return Object.fromEntries(values.map((v) => [label(v), v]));
}

/** The settings panel (lil-gui): methods, view, playback, model and language. Rebuilt on a language change. */
export class Menu {
  private gui: GUI | null = null;
  private readonly params = {
    position: 'hermite' as StudioDocument['track']['position'],
    tangents: 'catmull-rom' as NonNullable<StudioDocument['track']['tangents']>,
    orientation: 'slerp' as StudioDocument['track']['orientation'],
    eulerOrder: 'XYZ' as NonNullable<StudioDocument['track']['eulerOrder']>,
    ...KEYS_TIMING,
    showTrajectory: true,
    showKeys: true,
    showLabels: true,
    playbackSpeed: 1,
    loop: true,
    language: 'en' as Language,
  };
  private readonly buttons = Object.fromEntries([...MENU_ACTIONS, ...HOMEWORK_MENU_ACTIONS].map((id) => [id, () => this.registry.perform(id)]));
  private tangentsControl: Controller | null = null;
  private eulerControl: Controller | null = null;
  private easeScopeControl: Controller | null = null;
  private closedFolders = new Set<number>();
  /** Whether the whole panel is folded (kept across rebuilds); on a small screen it starts folded, leaving the scene visible. */
  private panelClosed = window.matchMedia('(max-width: 900px)').matches;

  constructor(
    private readonly container: HTMLElement,
    private readonly localizer: Localizer,
    private readonly registry: ActionRegistry,
    private readonly handlers: MenuHandlers,
  ) {
    localizer.bind(() => this.build());
  }

  /** Whether the panel is unfolded. */
  get isOpen(): boolean {
    return !this.panelClosed;
  }

  /** Folds the panel to its title bar (out of the way of a panel or a presentation). */
  fold(): void {
    this.gui?.close();
    this.panelClosed = true;
  }

  /** Shows the document's settings (without sending them back as edits). */
  setDocument(doc: StudioDocument): void {
    const p = this.params;
    Object.assign(p, resolvedMethods(doc.track), doc.track.timing ?? KEYS_TIMING, {
      showTrajectory: doc.view.showTrajectory, showKeys: doc.view.showKeys, showLabels: doc.view.showLabels,
      playbackSpeed: doc.view.playbackSpeed, loop: doc.view.loop,
    });
    this.refresh();
  }

  private refresh(): void {
    if (!this.gui) return;
    for (const c of this.gui.controllersRecursive()) c.updateDisplay();
    this.tangentsControl?.enable(this.params.position === 'hermite');
    this.eulerControl?.enable(this.params.orientation === 'euler');
    this.easeScopeControl?.enable(this.params.ease !== 'none');
  }

  private build(): void {
    const t = (id: StringId): string => this.localizer.t(id);
    const p = this.params;
    p.language = this.localizer.language;
    this.gui?.folders.forEach((f, i) => (f._closed ? this.closedFolders.add(i) : this.closedFolders.delete(i)));
    this.gui?.destroy();
    const gui = new GUI({ container: this.container, title: t('menu.title'), width: 280 });
    gui.domElement.classList.add('menu');
    this.gui = gui;
    const blurAfter = (c: Controller): Controller => c.onFinishChange(() => (document.activeElement as HTMLElement | null)?.blur?.());

    const methods = gui.addFolder(t('menu.interpolation'));
    blurAfter(methods.add(p, 'position', choices(POSITION_METHODS, (m) => t(`position.${m}`))).name(t('menu.positionMethod'))
      .onChange((method: typeof p.position) => this.handlers.edit({ type: 'setPositionMethod', method })));
    this.tangentsControl = blurAfter(methods.add(p, 'tangents', choices(TANGENT_MODES, (m) => t(`tangents.${m}`))).name(t('menu.tangents'))
      .onChange((mode: typeof p.tangents) => this.handlers.edit({ type: 'setTangentMode', mode })));
    blurAfter(methods.add(p, 'orientation', choices(ORIENTATION_METHODS, (m) => t(`orientation.${m}`))).name(t('menu.orientationMethod'))
      .onChange((method: typeof p.orientation) => this.handlers.edit({ type: 'setOrientationMethod', method })));
    this.eulerControl = blurAfter(methods.add(p, 'eulerOrder', EULER_ORDERS).name(t('menu.eulerOrder'))
      .onChange((order: typeof p.eulerOrder) => this.handlers.edit({ type: 'setEulerOrder', order })));

    const timing = gui.addFolder(t('menu.timing'));
    blurAfter(timing.add(p, 'mode', choices(TIMING_MODES, (m) => t(`timing.${m}`))).name(t('menu.timingMode'))
      .onChange((mode: typeof p.mode) => this.handlers.edit({ type: 'setTiming', timing: { mode } })));
    blurAfter(timing.add(p, 'ease', choices(EASES, (e) => t(`ease.${e}`))).name(t('menu.ease'))
      .onChange((ease: typeof p.ease) => this.handlers.edit({ type: 'setTiming', timing: { ease } })));
    this.easeScopeControl = blurAfter(timing.add(p, 'easeScope', choices(EASE_SCOPES, (e) => t(`easeScope.${e}`))).name(t('menu.easeScope'))
      .onChange((easeScope: typeof p.easeScope) => this.handlers.edit({ type: 'setTiming', timing: { easeScope } })));

    const view = gui.addFolder(t('menu.view'));
    for (const [prop, label] of [['showTrajectory', 'menu.showTrajectory'], ['showKeys', 'menu.showKeys'], ['showLabels', 'menu.showLabels']] as const) {
      blurAfter(view.add(p, prop).name(t(label)).onChange((v: boolean) => this.handlers.edit({ type: 'setView', options: { [prop]: v } })));
    }

    const playback = gui.addFolder(t('menu.playback'));
    playback.add(p, 'playbackSpeed', MIN_PLAYBACK_SPEED, MAX_PLAYBACK_SPEED, 0.05).name(t('menu.speed'))
      .onChange((playbackSpeed: number) => this.handlers.preview({ type: 'setView', options: { playbackSpeed } }))
      .onFinishChange(() => this.handlers.commit());
    blurAfter(playback.add(p, 'loop').name(t('menu.loop')).onChange((loop: boolean) => this.handlers.edit({ type: 'setView', options: { loop } })));

    const model = gui.addFolder(t('menu.model'));
    for (const id of MENU_ACTIONS) model.add(this.buttons, id).name(menuEntryName(this.registry, id, this.localizer));

    const homework = gui.addFolder(t('menu.homework'));
    // Blurred after a click: lil-gui keeps every key from the app while one of its controls has the focus (Ctrl+Z after a retime).
    for (const id of HOMEWORK_MENU_ACTIONS) {
      homework.add(this.buttons, id).name(menuEntryName(this.registry, id, this.localizer)).onChange(() => (document.activeElement as HTMLElement | null)?.blur?.());
    }

    this.handlers.extend?.(gui);

    blurAfter(gui.add(p, 'language', choices(LANGUAGES, (l) => LANGUAGE_NAMES[l])).name(t('menu.language'))
      .onChange((language: Language) => queueMicrotask(() => this.handlers.setLanguage(language))));

    gui.folders.forEach((f, i) => this.closedFolders.has(i) && f.close());
    if (this.panelClosed) gui.close();
    gui.onOpenClose((g) => {
      if (g === gui) this.panelClosed = g._closed;
    });
    this.refresh();
  }
}
