import type { CameraView, SavedDocument } from '../state/persistence/savedDocument';
import type { StudioDocument } from '../state/document/StudioDocument';
import type { HomeworkSnapshot, InspectorSnapshot, TeachingSnapshot } from './hookSnapshots';

export interface ScreenPoint {
  readonly x: number;
  readonly y: number;
}

/**
 * `window.__keyframeStudio`: a read-only view of the running app for browser tests. Tests drive
 * the app with real mouse and keyboard input and use this only to read state and to find where
 * to click. Every position is in viewport CSS pixels (as `page.mouse` uses).
 *
 * - `ready`: true once the core is loaded and the first frame is drawn; `whenReady` resolves then (and
 *   rejects if the app cannot start); `isReady()` is `ready` as a function.
 * - `document()`: a deep copy of the current document `{ track, view }`.
 * - `savedDocument()`: the document as a link or file saves it (`{ v, track, view, camera?, model? }`).
 * - `camera()`: where the camera is and what it looks at, or null when that cannot be saved.
 * - `time()`: the playhead time in seconds; `playing()`: whether it runs.
 * - `selectedKey()`: index of the selected key or null; `language()`: 'ja' | 'en'.
 * - `animatedMatrix()`: the 16 numbers (column-major) of the shown object's matrix.
 * - `sampleCore(time)`: the core's pose of the current track at `time` (16 numbers).
 * - `keyScreenPosition(i)`: where key i's copy is on screen (click it to select), or null.
 * - `worldToScreen([x, y, z])`, `groundToScreen(x, z)`: a world or floor point on screen.
 * - `gizmoHandleScreenPosition('X' | 'Y' | 'Z')`: the translate arrow head of that axis, or null
 *   when no key is selected or the gizmo is rotating.
 * - `playheadScreenPosition()`: the playhead's handle on the timeline.
 * - `timelineTimeToScreenX(t)`: the x of time t on the timeline (its y: `playheadScreenPosition().y`).
 * - `timelineKeyScreenPosition(i)`: key i's marker on the timeline, or null.
 * - `teaching()`: what the teaching views show (compare paths and ghosts, plot series and continuity
 *   badges, the construction and basis weights); see TeachingSnapshot in ./hookSnapshots.ts. Null
 *   until the views are first opened (their code loads then) and on the pages without them.
 * - `teachingLoading()`: true while the teaching views' code is being fetched (wait for false, then read).
 * - `homework()`: the check of a program's output (HomeworkSnapshot), or null before an output was read.
 * - `inspector()`: what the UpdateModelMat inspector shows (InspectorSnapshot), or null before it was first opened.
 * - `homeworkLoading()`: true while the report tools' code is being fetched.
 */
export interface KeyframeStudioHook {
  readonly ready: boolean;
  readonly whenReady: Promise<void>;
  isReady(): boolean;
  document(): StudioDocument;
  savedDocument(): SavedDocument;
  camera(): CameraView | null;
  time(): number;
  playing(): boolean;
  selectedKey(): number | null;
  language(): string;
  animatedMatrix(): number[];
  sampleCore(time: number): number[];
  keyScreenPosition(index: number): ScreenPoint | null;
  worldToScreen(point: readonly [number, number, number]): ScreenPoint;
  groundToScreen(x: number, z: number): ScreenPoint;
  gizmoHandleScreenPosition(axis: 'X' | 'Y' | 'Z'): ScreenPoint | null;
  playheadScreenPosition(): ScreenPoint;
  timelineTimeToScreenX(time: number): number;
  timelineKeyScreenPosition(index: number): ScreenPoint | null;
  /** Null where the teaching views do not run (the embedded player) or were not opened yet. */
  teaching(): TeachingSnapshot | null;
  teachingLoading(): boolean;
  homework(): HomeworkSnapshot | null;
  inspector(): InspectorSnapshot | null;
  homeworkLoading(): boolean;
}

/** The name of the performance mark set when the first frame is drawn (time since navigation start). */
export const FIRST_FRAME_MARK = 'keyframe-studio:first-frame';

/** The readers behind the hook, given by the app once it runs. */
export type HookReaders = Omit<KeyframeStudioHook, 'ready' | 'whenReady' | 'isReady' | 'teaching' | 'teachingLoading' | 'homework' | 'inspector' | 'homeworkLoading'> & {
  teaching?: () => TeachingSnapshot | null;
  teachingLoading?: () => boolean;
  homework?: () => HomeworkSnapshot | null;
  inspector?: () => InspectorSnapshot | null;
  homeworkLoading?: () => boolean;
};

declare global {
  interface Window {
    readonly __keyframeStudio?: KeyframeStudioHook;
  }
}

/**
 * Installs the hook at once (so a test can wait for `ready` from the first moment); its readers
 * work after `connect`. Returns the functions that connect the readers and settle `ready`.
 */
export function installTestHook(): { connect(readers: HookReaders): void; firstFrame(): void; resolve(): void; reject(error: unknown): void } {
  let readers: HookReaders | null = null;
  let ready = false;
  let drawn = false;
  // In the page's performance timeline, so a benchmark (or DevTools) sees when the first frame came.
  const firstFrame = () => {
    if (!drawn) performance.mark(FIRST_FRAME_MARK);
    drawn = true;
  };
  let settle!: { resolve: () => void; reject: (e: unknown) => void };
  const promise = new Promise<void>((resolve, reject) => (settle = { resolve, reject }));
  promise.catch(() => {}); // a page that cannot start still shows its message; no unhandled rejection
  const read = <K extends keyof HookReaders>(name: K): HookReaders[K] =>
    ((...args: unknown[]) => {
      if (!readers) throw new Error('Keyframe Studio is not ready yet: wait for __keyframeStudio.ready');
      return (readers[name] as (...a: unknown[]) => unknown)(...args);
    }) as HookReaders[K];
  const hook: KeyframeStudioHook = Object.freeze({
    get ready() {
      return ready;
    },
    whenReady: promise,
    isReady: () => ready,
    document: read('document'),
    savedDocument: read('savedDocument'),
    camera: read('camera'),
    time: read('time'),
    playing: read('playing'),
    selectedKey: read('selectedKey'),
    language: read('language'),
    animatedMatrix: read('animatedMatrix'),
    sampleCore: read('sampleCore'),
    keyScreenPosition: read('keyScreenPosition'),
    worldToScreen: read('worldToScreen'),
    groundToScreen: read('groundToScreen'),
    gizmoHandleScreenPosition: read('gizmoHandleScreenPosition'),
    playheadScreenPosition: read('playheadScreenPosition'),
    timelineTimeToScreenX: read('timelineTimeToScreenX'),
    timelineKeyScreenPosition: read('timelineKeyScreenPosition'),
    teaching: () => {
      if (!readers) throw new Error('Keyframe Studio is not ready yet: wait for __keyframeStudio.ready');
      return readers.teaching?.() ?? null;
    },
    teachingLoading: () => readers?.teachingLoading?.() ?? false,
    homework: () => readers?.homework?.() ?? null,
    inspector: () => readers?.inspector?.() ?? null,
    homeworkLoading: () => readers?.homeworkLoading?.() ?? false,
  });
  Object.defineProperty(window, '__keyframeStudio', { value: hook, writable: false, enumerable: false, configurable: false });
  return {
    connect: (r) => (readers = r),
    firstFrame,
    resolve: () => {
      firstFrame(); // a page ready at its first frame; the editor and the player mark it before the code they fetch after it
      ready = true;
      settle.resolve();
    },
    reject: (e) => settle.reject(e),
  };
}
