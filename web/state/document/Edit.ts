import type { EulerOrder, OrientationMethod, PositionMethod, Quat, TangentMode, Timing, Vec3 } from '../../core/types';
import type { StudioDocument, ViewOptions } from './StudioDocument';

/**
 * Every change to the document, as a small plain object; applied only by DocumentStore (applyEdit).
 * Undo, sharing and autosave keep whole documents, not edits.
 */
export type Edit =
  /** A new key one time step after key `after` (or after the last key); later keys shift when needed. */
  | { readonly type: 'addKey'; readonly position: Vec3; readonly rotation: Quat; readonly after?: number }
  | { readonly type: 'deleteKey'; readonly index: number }
  | { readonly type: 'moveKey'; readonly index: number; readonly position: Vec3 }
  | { readonly type: 'rotateKey'; readonly index: number; readonly rotation: Quat }
  /** `clamp`: keep the key between its neighbours (dragging); otherwise a colliding time is refused (typing). */
  | { readonly type: 'retimeKey'; readonly index: number; readonly time: number; readonly clamp: boolean }
  /** Every key's time at once (`times[i]` for key i, one per key); times that do not increase are refused. */
  | { readonly type: 'setKeyTimes'; readonly times: readonly number[] }
  | { readonly type: 'setPositionMethod'; readonly method: PositionMethod }
  | { readonly type: 'setOrientationMethod'; readonly method: OrientationMethod }
  | { readonly type: 'setTangentMode'; readonly mode: TangentMode }
  /** Key `index`'s tension, continuity, bias, each clamped to [−1, 1]; all 0 removes them (the default). */
  | { readonly type: 'setKeyTcb'; readonly index: number; readonly tcb: Vec3 }
  | { readonly type: 'setEulerOrder'; readonly order: EulerOrder }
  /** The timing's members in `timing`, the others kept; the keys' own timing with no ease removes the field. */
  | { readonly type: 'setTiming'; readonly timing: Partial<Timing> }
  | { readonly type: 'setView'; readonly options: Partial<ViewOptions> }
  | { readonly type: 'replaceDocument'; readonly document: StudioDocument };

export type EditType = Edit['type'];
