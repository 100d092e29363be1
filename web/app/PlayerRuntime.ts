import type { KeyLabeler } from '../scene/KeyMarkers';
import { readCamera } from '../scene/stageCamera';
import { StudioScene } from '../scene/StudioScene';
import { copyDocument } from '../state/document/StudioDocument';
import { Emitter } from '../state/Emitter';
import { Playback } from '../state/Playback';
import type { DocumentModel } from './DocumentModel';
import type { HookReaders } from './TestHook';

export interface PlayerRuntimeParts {
  readonly viewport: HTMLElement;
  readonly store: DocumentModel;
  readonly labeler: KeyLabeler;
  /** The playhead, when the page made it before its scene (the editor's panels are built while three.js loads). */
  readonly playback?: Playback;
}

/** The hook readers that depend on the page's own widgets. */
export type PageReaders = Pick<HookReaders,
  'savedDocument' | 'selectedKey' | 'language' | 'gizmoHandleScreenPosition' | 'playheadScreenPosition'
  | 'timelineTimeToScreenX' | 'timelineKeyScreenPosition' | 'teaching' | 'teachingLoading' | 'homework' | 'inspector' | 'homeworkLoading'>;

/**
 * What the editor and the embedded player share: the store, the playhead, the 3D scene posed from the
 * store's compiled track, the frame loop and the test hook's readers of them.
 */
export class PlayerRuntime {
  readonly store: DocumentModel;
  readonly playback: Playback;
  readonly scene: StudioScene;
  private readonly poses = new Emitter<void>();
  private readonly frames = new Emitter<number>();
  private shownTime = NaN;
  private shownTrack: unknown = null;
  private held = false;

  constructor(p: PlayerRuntimeParts) {
    this.store = p.store;
    this.playback = p.playback ?? new Playback(p.store.document.track.keys[0].time);
    this.scene = new StudioScene(p.viewport, p.labeler);
    this.playback.onSeeked(() => this.pose());
  }

  get startTime(): number {
    return this.store.compiled.startTime;
  }

  get endTime(): number {
    return this.store.compiled.endTime;
  }

  play(): void {
    this.playback.play(this.startTime, this.endTime);
  }

  /** Plays, unless the system asks for less motion: then the viewer starts it. */
  playUnlessStill(): void {
    if (!window.matchMedia('(prefers-reduced-motion: reduce)').matches) this.play();
  }

  playPause(): void {
    if (this.playback.playing) this.playback.pause();
    else this.play();
  }

  /** Poses the object at the playhead if time or track changed, at once (not a frame later), so what a reader sees is current. */
  pose(): void {
    const track = this.store.document.track;
    if (this.playback.time === this.shownTime && track === this.shownTrack) return;
    this.scene.showTime(this.playback.time);
    this.shownTime = this.playback.time;
    this.shownTrack = track;
    this.poses.emit();
  }

  /** Pauses and shows `time` as the frame loop would (the pose, then every frame listener) without drawing: a video's frame. */
  showFrame(time: number): void {
    this.playback.pause();
    this.playback.seek(time);
    this.pose();
    this.frames.emit(time);
  }

  /** Stops or resumes the frame loop (a video export draws its frames itself meanwhile: no second drawing of each). */
  hold(held: boolean): void {
    this.held = held;
    this.scene.stage.invalidate();
  }

  /** Listens to every new pose (a timeline follows the playhead here). */
  onPose(listener: () => void): void {
    this.poses.on(listener);
  }

  /** Listens to every frame, after the pose and before drawing, with the playhead time. */
  onFrame(listener: (time: number) => void): void {
    this.frames.on(listener);
  }

  /**
   * Starts playing (unless the system asks for less motion) and the frame loop: advance the playhead, pose
   * the object, draw if anything changed. `ready` runs once, after the first drawn frame.
   */
  run(ready: () => void): void {
    this.playUnlessStill();
    let last = performance.now();
    let first = true;
    this.scene.stage.renderer.setAnimationLoop((now: number) => {
      if (this.held) return;
      const dt = Math.min(0.25, Math.max(0, (now - last) / 1000)); // no leap after a hidden tab
      last = now;
      const view = this.store.document.view;
      this.playback.advance(dt, this.startTime, this.endTime, view.playbackSpeed, view.loop);
      this.pose();
      this.frames.emit(this.playback.time);
      if (this.scene.render() && first) {
        first = false;
        ready();
      }
    });
  }

  /** The test hook's readers: these of the document, playhead and scene, and the page's own. */
  readers(page: PageReaders): HookReaders {
    const stage = this.scene.stage;
    const screen = (x: number, y: number, z: number) => stage.worldToScreen(x, y, z, { x: 0, y: 0 });
    return {
      document: () => copyDocument(this.store.document),
      camera: () => readCamera(stage) ?? null,
      time: () => this.playback.time,
      playing: () => this.playback.playing,
      animatedMatrix: () => Array.from(this.scene.animated.matrix.elements),
      sampleCore: (time) => Array.from(this.store.compiled.sample(time, new Float64Array(16))),
      keyScreenPosition: (i) => {
        const key = this.store.document.track.keys[i];
        return key ? screen(...key.position) : null;
      },
      worldToScreen: ([x, y, z]) => screen(x, y, z),
      groundToScreen: (x, z) => screen(x, 0, z),
      ...page,
    };
  }
}
