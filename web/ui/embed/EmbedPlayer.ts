import type { Core } from '../../core/Core';
import { StudioScene } from '../../scene/StudioScene';
import { TrackSampler } from '../../app/TrackSampler';
import { documentUrl } from '../../state/persistence/AddressBar';
import { decodeHash } from '../../state/persistence/DocumentCodec';
import { fromSavedDocument, sceneOf, toSavedDocument } from '../../state/persistence/documentIo';
import { DocumentStore } from '../../state/document/DocumentStore';
import { DEFAULT_EDITOR_FIELDS } from '../../state/EditorState';
import { Playback } from '../../state/Playback';
import { copyDocument, defaultDocument } from '../../state/document/StudioDocument';
import { createBuiltinModel } from '../../scene/builtinModels';
import { element, formatSeconds } from '../dom';
import { documentErrorText } from '../documentMessages';
import { EmbedApi, type MethodChoice, type PlayerState } from './EmbedApi';
import { EmbedMethodMenu } from './EmbedMethodMenu';
import type { EmbedOptions } from './embedOptions';
import { readCamera, writeCamera } from '../../scene/stageCamera';
import { detectLanguage, Localizer } from '../strings';
import type { installTestHook } from '../../app/TestHook';
import { Timeline } from '../Timeline';
import '../document/share.css';

export interface EmbedPlayerParts {
  readonly core: Core;
  readonly app: HTMLElement;
  readonly viewport: HTMLElement;
  readonly overlay: HTMLElement;
  readonly options: EmbedOptions;
  readonly hook: ReturnType<typeof installTestHook>;
}

const noop = (): void => {};

/**
 * The player for an iframe on a course page (`index.html?embed#d=…`): the animation with play,
 * pause and the timeline, fitted to the frame; no editing (no gizmo, no toolbar, no keys added by
 * a click), no storage. With `?embed=menu` viewers may switch the methods. A host page drives it
 * through EmbedApi.
 */
export class EmbedPlayer {
  private readonly sampler: TrackSampler;
  private readonly store: DocumentStore;
  private readonly playback: Playback;
  private readonly scene: StudioScene;
  private readonly timeline: Timeline;
  private readonly api: EmbedApi;
  private readonly menu: EmbedMethodMenu | null = null;

  constructor(private readonly p: EmbedPlayerParts) {
    p.app.classList.add('embed');
    const localizer = new Localizer(p.options.language ?? detectLanguage(navigator.language));
    document.documentElement.lang = localizer.language;
    const link = decodeHash(location.hash);
    this.sampler = new TrackSampler(p.core);
    this.store = new DocumentStore(link.ok ? fromSavedDocument(link.document) : defaultDocument(), (doc) => this.sampler.use(doc.track));
    this.playback = new Playback(this.store.document.track.keys[0].time);

    this.scene = new StudioScene(p.viewport, this.sampler, (i, t) => localizer.t('key.label', { n: i + 1, t: formatSeconds(t) }), {
      onMove: noop, onRotate: noop, onRelease: noop, onKey: noop, onGround: noop, onNothing: noop,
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
      selectKey: noop, dragKeyTime: noop, releaseKeyTime: noop, typeKeyTime: noop,
      playPause: () => (this.playback.playing ? this.pause() : this.play()),
      toStart: () => this.seek(this.sampler.startTime),
      toEnd: () => this.seek(this.sampler.endTime),
    });
    if (p.options.menu) this.menu = new EmbedMethodMenu(p.overlay, localizer, (choice) => this.setMethods(choice));
    this.addEditorLink(localizer);
    if (!link.ok) this.addNotice(link.empty ? localizer.t('embed.missing') : localizer.t('embed.refused', { reason: documentErrorText(localizer, link.error) }));

    this.api = new EmbedApi({
      play: () => this.play(), pause: () => this.pause(), seek: (t) => this.seek(t),
      setMethods: (choice) => this.setMethods(choice), state: () => this.state(),
    }, link.ok ? undefined : link.empty ? 'noDocument' : link.error.reason);
    this.playback.onPlayingChanged(() => this.api.announceState());
    this.store.subscribe(() => this.show());
    this.listenKeys();
    this.show();
    if (!window.matchMedia('(prefers-reduced-motion: reduce)').matches) this.play();
    this.run();
  }

  private play(): void {
    this.playback.play(this.sampler.startTime, this.sampler.endTime);
  }

  private pause(): void {
    this.playback.pause();
  }

  private seek(time: number): void {
    this.playback.seek(Math.min(this.sampler.endTime, Math.max(this.sampler.startTime, time)));
    this.pose();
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
      start: this.sampler.startTime, end: this.sampler.endTime, loop: this.store.document.view.loop,
      position: track.position, orientation: track.orientation,
      tangents: track.tangents ?? 'catmull-rom', eulerOrder: track.eulerOrder ?? 'XYZ',
    };
  }

  private show(): void {
    const doc = this.store.document;
    this.scene.show(doc, DEFAULT_EDITOR_FIELDS);
    this.timeline.setKeys(doc.track.keys, null);
    this.menu?.setTrack(doc.track);
    this.pose();
  }

  private pose(): void {
    this.scene.showTime(this.playback.time);
    this.timeline.setTime(this.playback.time, this.playback.playing);
  }

  /** Space plays and pauses, Home and End jump, while the frame has the focus. */
  private listenKeys(): void {
    window.addEventListener('keydown', (e) => {
      if (e.ctrlKey || e.metaKey || e.altKey || e.target instanceof HTMLSelectElement) return;
      const action = { ' ': () => (this.playback.playing ? this.pause() : this.play()), Home: () => this.seek(this.sampler.startTime), End: () => this.seek(this.sampler.endTime) }[e.key];
      if (!action) return;
      e.preventDefault();
      action();
    });
  }

  /** "Open in Keyframe Studio": the editor with this document, in a new tab. */
  private addEditorLink(localizer: Localizer): void {
    const link = element('a', 'embed-open');
    link.target = '_blank';
    link.rel = 'noopener';
    localizer.bind(() => (link.textContent = localizer.t('embed.openEditor')));
    const update = (): void => {
      link.href = documentUrl(location.href, toSavedDocument(this.store.document, { camera: readCamera(this.scene.stage) }), '');
    };
    link.addEventListener('pointerdown', update);
    link.addEventListener('focus', update);
    update();
    this.p.overlay.append(link);
  }

  private addNotice(text: string): void {
    const notice = element('div', 'embed-notice', text);
    notice.setAttribute('role', 'alert');
    this.p.overlay.append(notice);
  }

  /** Every frame: advance, pose, draw; ready (to the test hook and the host) after the first frame. */
  private run(): void {
    let last = performance.now();
    let first = true;
    this.scene.stage.renderer.setAnimationLoop((now: number) => {
      const dt = Math.min(0.25, Math.max(0, (now - last) / 1000));
      last = now;
      const view = this.store.document.view;
      const before = this.playback.time;
      this.playback.advance(dt, this.sampler.startTime, this.sampler.endTime, view.playbackSpeed, view.loop);
      if (this.playback.time !== before) this.pose();
      this.timeline.setTime(this.playback.time, this.playback.playing);
      if (this.scene.render() && first) {
        first = false;
        this.connectHook();
        this.p.hook.resolve();
        this.api.announceReady();
      }
    });
  }

  private connectHook(): void {
    const stage = this.scene.stage;
    const screen = (x: number, y: number, z: number) => stage.worldToScreen(x, y, z, { x: 0, y: 0 });
    this.p.hook.connect({
      document: () => copyDocument(this.store.document),
      savedDocument: () => toSavedDocument(this.store.document, { camera: readCamera(stage) }),
      camera: () => readCamera(stage) ?? null,
      time: () => this.playback.time,
      playing: () => this.playback.playing,
      selectedKey: () => null,
      language: () => document.documentElement.lang,
      animatedMatrix: () => Array.from(this.scene.animated.matrix.elements),
      sampleCore: (time) => Array.from(this.sampler.sample(time, new Float64Array(16))),
      keyScreenPosition: (i) => {
        const key = this.store.document.track.keys[i];
        return key ? screen(...key.position) : null;
      },
      worldToScreen: ([x, y, z]) => screen(x, y, z),
      groundToScreen: (x, z) => screen(x, 0, z),
      gizmoHandleScreenPosition: () => null,
      playheadScreenPosition: () => this.timeline.playheadScreenPosition(),
      timelineTimeToScreenX: (t) => this.timeline.timeToScreenX(t),
      timelineKeyScreenPosition: (i) => this.timeline.keyScreenPosition(i),
    });
  }
}
