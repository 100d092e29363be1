// The homework check's shapes: a student's UpdateModelMat output, why a text is not one, and the report on it.
import type { EulerOrder, OrientationMethod, PositionMethod, TangentMode } from '../core/types';

/** A student's output: one line `t m0 … m15` per sample; matrices column-major as glMultMatrixf takes them. */
export interface HomeworkOutput {
  /** Samples read. */
  readonly lines: number;
  /** One time per sample, strictly increasing. */
  readonly times: Float64Array;
  /** 16 numbers per sample, as written (m0 … m15). */
  readonly matrices: Float64Array;
  /** The 1-based line number in the file of each sample. */
  readonly sourceLines: Int32Array;
}

/** The most samples an output may hold. */
export const MAX_OUTPUT_LINES = 200_000;
/** The most characters a text may have to be read as an output (200,000 long lines and then some). */
export const MAX_OUTPUT_CHARS = 64 * 1024 * 1024;
/** Numbers on a sample line: the time and the 16 matrix entries. */
export const OUTPUT_COLUMNS = 17;

export type HomeworkParseErrorCode =
  | 'empty' | 'binary' | 'tooManyLines' | 'columns' | 'notANumber' | 'notFinite' | 'timesNotIncreasing' | 'tooLarge';

export const HOMEWORK_PARSE_ERROR_CODES: readonly HomeworkParseErrorCode[] = [
  'empty', 'binary', 'tooManyLines', 'columns', 'notANumber', 'notFinite', 'timesNotIncreasing', 'tooLarge',
];

/** Why a text is not an output: a stable code and the 1-based line it is about (0: the whole file). */
export class HomeworkParseError extends Error {
  readonly code: HomeworkParseErrorCode;
  readonly line: number;
  /** What was found, for the message: the column count, the field that is not a number, … */
  readonly detail?: string;

  constructor(code: HomeworkParseErrorCode, line: number, detail?: string) {
    super(line > 0 ? `line ${line}: ${code}${detail === undefined ? '' : ` (${detail})`}` : code);
    this.name = 'HomeworkParseError';
    this.code = code;
    this.line = line;
    if (detail !== undefined) this.detail = detail;
  }
}

/** An explanation of an output, as a stable code; the parametrised ones name the method, mode or order. */
export type DiagnosisCode =
  | 'match'
  | 'matrix-transposed'
  | 'rotation-inverted'
  | 'bezier-slides-basis'
  | 'bezier-segment-time'
  | 'bspline-slides-basis'
  | 'bspline-index-shift'
  | 'bspline-clamped-ends'
  | `hermite-tangents:${TangentMode}`
  | 'slerp-long-arc'
  | 'slerp-nlerp'
  | `euler-order:${EulerOrder}`
  | `position-method:${PositionMethod}`
  | `orientation-method:${OrientationMethod}`
  | 'unknown';

/** How far an output may be from an explanation and still fit it: float programs must pass. */
export const POSITION_TOLERANCE = 1e-4; // of the scene size
export const ANGLE_TOLERANCE_DEG = 0.01;

/** One explanation that fits: one code, or a matrix-layout code and a method code; its errors against the output. */
export interface Explanation {
  readonly codes: readonly DiagnosisCode[];
  /** Relative to the scene size. */
  readonly maxPositionError: number;
  readonly maxAngleErrorDeg: number;
}

export interface HomeworkReport {
  readonly lines: number;
  /** The diagonal of the keys' bounding box, at least 1. */
  readonly sceneSize: number;
  /** Relative to sceneSize, against the current methods. */
  readonly maxPositionError: number;
  readonly maxAngleErrorDeg: number;
  /** The first sample time beyond tolerance against the current methods; null when it matches. */
  readonly firstDeviationTime: number | null;
  /** 0-based segment numbers (seg_no) with an error beyond tolerance against the current methods. */
  readonly wrongSegments: readonly number[];
  /** Best first; a pair is two codes, the matrix-layout one first. */
  readonly diagnosis: readonly DiagnosisCode[];
  /** The same, grouped: every explanation that fits, best first ([{ codes: ['unknown'] }] when none does). */
  readonly explanations: readonly Explanation[];
  /** Per line, relative to sceneSize, against the current methods (at least how far the projective row is from 0 0 0 1). */
  readonly positionError: Float64Array;
  /** Per line, in degrees, against the current methods (at least how far the 3x3 is from a rotation, read as radians). */
  readonly angleErrorDeg: Float64Array;
}
