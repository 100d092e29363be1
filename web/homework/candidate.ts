import type { DiagnosisCode } from './homeworkTypes';

/** One way to compute a pose's position or orientation: the document's own methods (code null) or an explanation's. */
export interface Candidate {
  readonly code: DiagnosisCode | null;
  /** Writes the value at `time`: a position (x, y, z) or a rotation matrix (3x3, column-major). */
  write(out: Float64Array, time: number): void;
}
