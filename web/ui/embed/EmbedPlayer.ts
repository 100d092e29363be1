import type { Core } from '../../core/Core';
import { createDocumentModel } from '../../app/DocumentModel';
import { PlayerRuntime } from '../../app/PlayerRuntime';
import type { documentUrl } from '../../state/persistence/AddressBar';
import type { LinkResult } from '../../state/persistence/linkPayload';
import { readLink } from '../../state/persistence/linkReader';
import { fromSavedDocument, sceneOf, toSavedDocument } from '../../state/persistence/documentIo';
import { DEFAULT_EDITOR_FIELDS } from '../../state/EditorState';
import { defaultDocument } from '../../state/document/StudioDocument';
import { createBuiltinModel } from '../../scene/builtinModels';
import { element, keyLabelText } from '../dom';
import type { documentErrorText } from '../documentMessages';
import type { MethodChoice, PlayerState } from './EmbedApi';
import type { EmbedMethodMenu } from './EmbedMethodMenu';
import { MethodBadge } from '../editor/MethodBadge';
import { describeStage } from '../methodWords';
import type { EmbedOptions } from './embedOptions';
import { readCamera, writeCamera } from '../../scene/stageCamera';
import { detectLanguage, Localizer } from '../strings';
import type { installTestHook } from '../../app/TestHook';
import type { DocumentModel } from '../../app/DocumentModel';
import type { StudioScene } from '../../scene/StudioScene';
import type { Playback } from '../../state/Playback';
import { resolvedMethods } from '../../core/types';
import { Timeline } from '../Timeline';
import './embed.css';

export interface EmbedPlayerParts {
  readonly core: Core;
  readonly app: HTMLElement;
  readonly viewport: HTMLElement;
  readonly overlay: HTMLElement;
  readonly options: EmbedOptions;
  readonly hook: ReturnType<typeof installTestHook>;
}

const noop = (): void => {};
/** Space between the top bar and the framed path, CSS pixels. */
const TOP_GAP = 4;

/**
 * The player for an iframe on a course page (`index.html?embed#d=…`): the animation with play,
 * pause and the timeline, the path framed tightly, its keys numbered and the methods in a badge; no
 * editing (no gizmo, no toolbar, no keys added by a click), no storage. With `?embed=menu` viewers may
 * switch the methods. A host page drives it through EmbedApi.
 */
export class EmbedPlayer {
  private readonly runtime: PlayerRuntime;
  private readonly timeline: Timeline;
  private readonly menu: EmbedMethodMenu | null = null;
  private readonly badge: MethodBadge | null = null;
  private readonly localizer: Localizer;

  /**
   * The player of the link in the address. The words for a refused link and the method menu (`?embed=menu`) are
   * fetched first, beside the link's reading: a plain player's first load holds neither.
   */
  static async open(p: EmbedPlayerParts): Promise<EmbedPlayer> {
    const menu = p.options.menu ? import('./EmbedMethodMenu') : null;
    const link = await readLink(location.hash);
    const refusalText = link.ok || link.empty ? null : (await import('../documentMessages')).documentErrorText;
    return new EmbedPlayer(p, link, refusalText, (await menu)?.EmbedMethodMenu ?? null);
  }

  private constructor(
    private readonly p: EmbedPlayerParts,
    link: LinkResult,
    refusalText: typeof documentErrorText | null,
    Menu: typeof EmbedMethodMenu | null,
  ) {
    p.app.classList.add('embed');
    const localizer = new Localizer(p.options.language ?? detectLanguage(navigator.language));
    this.localizer = localizer;
    document.documentElement.lang = localizer.language;
    this.runtime = new PlayerRuntime({
      viewport: p.viewport,
      store: createDocumentModel(p.core, link.ok ? fromSavedDocument(link.document) : defaultDocument()),
      labeler: (i, t) => (p.options.times ? keyLabelText(localizer, i, t) : String(i + 1)),
    });
    this.scene.setModel(createBuiltinModel(link.ok ? link.document.model?.name ?? 'airplane' : 'airplane') ?? createBuiltinModel('airplane')!);
    // The wheel scrolls the course page, not the camera.
    this.scene.stage.orbit.enableZoom = false;
    if (link.ok) {
      const camera = sceneOf(link.document).camera;
      if (camera) writeCamera(this.scene.stage, camera);
    }

    this.timeline = new Timeline(p.app, localizer, {
      seek: (time) => this.seek(time),
      selectKey: noop, dragKeyTime: noop, releaseKeyTime: noop,
      playPause: () => this.runtime.playPause(),
      toStart: () => this.seek(this.runtime.startTime),
      toEnd: () => this.seek(this.runtime.endTime),
    });
    const top = element('div', 'embed-top');
    p.overlay.append(top);
    if (Menu) this.menu = new Menu(top, localizer, (choice) => this.setMethods(choice));
    if (p.options.badge) this.badge = new MethodBadge(top, localizer);
    // The path fills the view below the menu and badge, seen from the document's direction (framed again when the
    // frame or the bar changes size, until the viewer orbits).
    const fit = (): void => this.fitBelow(top);
    const sizes = new ResizeObserver(fit);
    sizes.observe(top);
    sizes.observe(p.viewport);
    fit();
    this.scene.frameAll(this.store.document.track.keys);
    const encodeEditorLink = this.addEditorLink(localizer);
    if (!link.ok) this.addNotice(link.empty ? localizer.t('embed.missing') : localizer.t('embed.refused', { reason: refusalText!(localizer, link.error) }));

    this.runtime.onPose(() => this.timeline.setTime(this.playback.time, this.playback.playing));
    this.runtime.onFrame((time) => this.timeline.setTime(time, this.playback.playing));
    this.store.subscribe(() => this.show());
    this.listenKeys();
    this.show();
    const linkError = link.ok ? undefined : link.empty ? 'noDocument' : link.error.reason;
    this.runtime.run(() => {
      this.p.hook.firstFrame();
      this.connectHook();
      encodeEditorLink();
      // The host page's API comes after the first frame (most course pages never script a player); 'ready' says
      // that it listens, and the app is ready for a test once it does.
      import('./EmbedApi').then(({ EmbedApi }) => {
        const api = new EmbedApi({
          play: () => this.play(), pause: () => this.pause(), seek: (t) => this.seek(t),
          setMethods: (choice) => this.setMethods(choice), state: () => this.state(),
        }, linkError);
        this.playback.onPlayingChanged(() => api.announceState());
        api.announceReady();
      }, (error: unknown) => console.warn('Keyframe Studio: the host page\'s API could not be loaded; the player plays on without it', error))
        .finally(() => this.p.hook.resolve());
    });
  }

  /** Keeps the view (where framing fits the keys) to the canvas below the top bar. */
  private fitBelow(top: HTMLElement): void {
    const stage = this.scene.stage;
    const canvas = stage.renderer.domElement.getBoundingClientRect();
    const below = top.childElementCount ? Math.min(canvas.height / 2, Math.max(0, top.getBoundingClientRect().bottom - canvas.top + TOP_GAP)) : 0;
    stage.setFreeArea({ x: 0, y: below, width: stage.width, height: stage.height - below });
  }

  private get store(): DocumentModel {
    return this.runtime.store;
  }

  private get playback(): Playback {
    return this.runtime.playback;
  }

  private get scene(): StudioScene {
    return this.runtime.scene;
  }

  private play(): void {
    this.runtime.play();
  }

  private pause(): void {
    this.playback.pause();
  }

  /** Keeps playing (a host page's seek is not a pause). */
  private seek(time: number): void {
    this.playback.seek(Math.min(this.runtime.endTime, Math.max(this.runtime.startTime, time)));
  }

  private setMethods(choice: MethodChoice): void {
    const edits = [
      choice.position && ({ type: 'setPositionMethod', method: choice.position } as const),
      choice.orientation && ({ type: 'setOrientationMethod', method: choice.orientation } as const),
      choice.tangents && ({ type: 'setTangentMode', mode: choice.tangents } as const),
      choice.eulerOrder && ({ type: 'setEulerOrder', order: choice.eulerOrder } as const),
    ];
    for (const edit of edits) if (edit) this.store.apply(edit);
  }

  private state(): PlayerState {
    const track = this.store.document.track;
    return {
      time: this.playback.time, playing: this.playback.playing,
      start: this.runtime.startTime, end: this.runtime.endTime, loop: this.store.document.view.loop,
      ...resolvedMethods(track),
    };
  }

  private show(): void {
    const doc = this.store.document;
    this.scene.show(doc, this.store.compiled, DEFAULT_EDITOR_FIELDS);
    this.timeline.setKeys(doc.track.keys, null);
    this.menu?.setTrack(doc.track);
    this.badge?.setTrack(doc.track);
    describeStage(this.scene.stage.renderer.domElement, this.localizer, doc.track);
    this.runtime.pose();
  }

  /** Space plays and pauses, Home and End jump, while the frame has the focus. */
  private listenKeys(): void {
    window.addEventListener('keydown', (e) => {
      if (e.ctrlKey || e.metaKey || e.altKey || e.target instanceof HTMLSelectElement) return;
      const action = { ' ': () => this.runtime.playPause(), Home: () => this.seek(this.runtime.startTime), End: () => this.seek(this.runtime.endTime) }[e.key];
      if (!action) return;
      e.preventDefault();
      action();
    });
  }

  /**
   * "Open in Keyframe Studio": the editor with this document as shown (methods, camera), in a new tab. Its encoder
   * (fflate's deflate) is no part of the first load: until it has come, after the first frame (call the result), the
   * link is the editor with the address the player was given.
   */
  private addEditorLink(localizer: Localizer): () => void {
    const link = element('a', 'embed-open');
    link.target = '_blank';
    link.rel = 'noopener';
    localizer.bind(() => (link.textContent = localizer.t('embed.openEditor')));
    const given = new URL(location.href);
    given.search = '';
    link.href = given.href;
    let encode: typeof documentUrl | null = null;
    const update = (): void => {
      if (encode) link.href = encode(location.href, toSavedDocument(this.store.document, { camera: readCamera(this.scene.stage) }), '');
    };
    link.addEventListener('pointerdown', update);
    link.addEventListener('focus', update);
    this.p.overlay.append(link);
    return () => void import('../../state/persistence/AddressBar').then((m) => {
      encode = m.documentUrl;
      update();
    }, (error: unknown) => console.warn('Keyframe Studio: the editor link keeps the address it was given', error));
  }

  private addNotice(text: string): void {
    const notice = element('div', 'embed-notice', text);
    notice.setAttribute('role', 'alert');
    this.p.overlay.append(notice);
  }

  private connectHook(): void {
    const stage = this.scene.stage;
    this.p.hook.connect(this.runtime.readers({
      savedDocument: () => toSavedDocument(this.store.document, { camera: readCamera(stage) }),
      selectedKey: () => null,
      language: () => document.documentElement.lang,
      gizmoHandleScreenPosition: () => null,
      playheadScreenPosition: () => this.timeline.playheadScreenPosition(),
      timelineTimeToScreenX: (t) => this.timeline.timeToScreenX(t),
      timelineKeyScreenPosition: (i) => this.timeline.keyScreenPosition(i),
    }));
  }
}
