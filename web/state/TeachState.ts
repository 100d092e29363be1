import type { OrientationMethod, PositionMethod, TangentMode } from '../core/types';
import { Emitter } from './Emitter';

/** The motion plots: position x, y, z; speed; acceleration; angular speed. */
export type PlotId = 'position' | 'speed' | 'acceleration' | 'angular';

/** What the teaching views show, beside the document (not saved, not undone): a lecturer's switches. */
export interface TeachFields {
  /** Every method at once over the same keys: a path and a ghost per position method, a ghost per orientation method. */
  readonly compare: boolean;
  /** The motion plots: x, y, z, speed, acceleration, angular speed against time. */
  readonly plots: boolean;
  /** How the current curve is built: the construction in the 3D view, the basis plot, the formula. */
  readonly construction: boolean;
  /** Methods left out of the comparison (legend toggles). */
  readonly hiddenPositions: readonly PositionMethod[];
  readonly hiddenOrientations: readonly OrientationMethod[];
  /** The plots shown (an example shows only the ones it is about); null for all. */
  readonly shownPlots: readonly PlotId[] | null;
  /** Naive slerp (no check of the dot product's sign) beside slerp, in the line-up and the angular plot. */
  readonly naiveSlerp: boolean;
  /**
   * The same keys' Hermite path with these tangents beside the track (a dashed path, and its coordinates on the
   * position plot where they differ), e.g. Catmull-Rom beside tension 0.8; null for none.
   */
  readonly besideTangents: TangentMode | null;
}

export const DEFAULT_TEACH_FIELDS: TeachFields = {
  compare: false, plots: false, construction: false, hiddenPositions: [], hiddenOrientations: [], shownPlots: null, naiveSlerp: false, besideTangents: null,
};

/** The teaching views' switches, with change notification. */
export class TeachState {
  private fields: TeachFields = DEFAULT_TEACH_FIELDS;
  private readonly changes = new Emitter<TeachFields>();

  get value(): TeachFields {
    return this.fields;
  }

  set(patch: Partial<TeachFields>): void {
    const next = { ...this.fields, ...patch };
    const changed = (Object.keys(next) as (keyof TeachFields)[]).some((k) => next[k] !== this.fields[k]);
    if (!changed) return;
    this.fields = next;
    this.changes.emit(next);
  }

  /** Flips one of the three views on or off. */
  toggle(view: 'compare' | 'plots' | 'construction'): void {
    this.set({ [view]: !this.fields[view] });
  }

  /** Hides a shown method from the comparison, or shows a hidden one. */
  toggleHidden(kind: 'position', method: PositionMethod): void;
  toggleHidden(kind: 'orientation', method: OrientationMethod): void;
  toggleHidden(kind: 'position' | 'orientation', method: string): void {
    const field = kind === 'position' ? 'hiddenPositions' : 'hiddenOrientations';
    const hidden = this.fields[field] as readonly string[];
    const next = hidden.includes(method) ? hidden.filter((m) => m !== method) : [...hidden, method];
    this.set({ [field]: next });
  }

  subscribe(listener: (fields: TeachFields) => void): () => void {
    return this.changes.on(listener);
  }
}
