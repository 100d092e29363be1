import type { HomeworkReport } from '../homework/homeworkTypes';
import type { BesidePath } from '../scene/BesidePath';
import type { CompareGhosts } from '../scene/CompareGhosts';
import type { CompareTrajectories } from '../scene/CompareTrajectories';
import type { ConstructionOverlay } from '../scene/ConstructionOverlay';
import type { PresetId } from '../state/presetIds';
import type { PlotId, TeachFields } from '../state/TeachState';

// What the test hook reads of the views loaded on first use: plain data, written here so that web/app imports
// nothing of web/ui (the views return these shapes).

/** A badge at a key saying what jumps there ('C0', 'G1', 'C1', 'step'); `kind` picks its colour. */
export interface PlotMark {
  readonly time: number;
  readonly kind: 'C0' | 'G1' | 'C1' | 'step';
  /** What jumps, in words ("velocity jumps (C0)"). */
  readonly text: string;
  /** The badge where the words would run into the badge before: the class alone. */
  readonly short: string;
}

/** One motion plot as drawn: each line's name and figures, the badges, the key numbers over it. */
export interface PlotSnapshot {
  shown: boolean;
  numbered: boolean;
  series: { label: string; count: number; min: number; max: number; sum: number }[];
  marks: PlotMark[];
  badges: string[];
  keyNumbers: string[];
}

/** The basis plot: how many functions it draws and the weights shown. */
export interface BasisSnapshot {
  functions: number;
  weights: string[];
}

/** What the teaching views show. */
export interface TeachingSnapshot {
  readonly fields: TeachFields;
  readonly mainTrajectoryVisible: boolean;
  readonly animatedObjectVisible: boolean;
  /** The path's orientation triads (hidden while comparing or showing the construction). */
  readonly orientationTicksVisible: boolean;
  readonly trajectories: ReturnType<CompareTrajectories['describe']>;
  /** The Hermite path with the example's other tangents (fields.besideTangents). */
  readonly beside: ReturnType<BesidePath['describe']>;
  readonly ghosts: ReturnType<CompareGhosts['describe']>;
  readonly plots: { readonly visible: boolean } & Record<PlotId, PlotSnapshot> & { naiveNote: string | null };
  readonly construction: {
    readonly visible: boolean;
    readonly segment: number; readonly s: number; readonly u: number; readonly weights: number[];
  } & ReturnType<ConstructionOverlay['describe']> & { readonly basis: BasisSnapshot };
  readonly presets: readonly PresetId[];
  /** The example whose caption is shown, or null. */
  readonly caption: PresetId | null;
}

/** The report check of a program's output: its report's figures (the diagnosis codes best first), and what is drawn. */
export type HomeworkSnapshot = Pick<HomeworkReport, 'lines' | 'maxPositionError' | 'maxAngleErrorDeg' | 'firstDeviationTime' | 'diagnosis' | 'wrongSegments'> & {
  /** The student's path and ghost in the 3D view. */
  readonly student: { readonly visible: boolean; readonly pathPoints: number; readonly ghostMatrix: number[] };
};

/** What the UpdateModelMat inspector shows at the playhead (the trace of web/homework/updateModelMatTrace.ts). */
export interface InspectorSnapshot {
  readonly visible: boolean;
  readonly time: number;
  readonly segNo: number;
  readonly s: number;
  readonly bezierSegNo: number;
  readonly bezierS: number;
  readonly pointIndex: number[];
  readonly weights: number[];
  readonly p: number[];
  readonly q: number[];
  readonly dot: number;
  readonly theta: number;
  readonly mat: number[];
  /** What its Copy button puts on the clipboard. */
  readonly copyText: string;
}
